// The seed composer: the experiment's seeds, measured, weighted, reordered; generation 0.
#include "app/studio/edit/seed_composer.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "core/learn/ga/learner.h"
#include "core/learn/ga/population.h"
#include "core/resources.h"
#include "core/rules/rule_text.h"

namespace samuel::app {

SeedComposer::SeedComposer(QWidget* parent) : QWidget(parent) {
    table_ = new QTableWidget(0, ColumnCount);
    table_->setObjectName("seedTable");
    table_->setHorizontalHeaderLabels(
        {"Seed rule set", "Rules", "Success (test)", "Weight", "Variants", "Problems"});
    table_->horizontalHeaderItem(Success)->setToolTip(
        "Success on the experiment's test trials (the layouts of its Figure-2 points)");
    table_->horizontalHeaderItem(Weight)->setToolTip(
        "The seed's share of generation 0's automatically made variants (double-click to edit)");
    table_->horizontalHeaderItem(Variants)->setToolTip(
        "Variants of this seed in generation 0 (a few random mutations and creeps each)");
    table_->verticalHeader()->hide();
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setStretchLastSection(true);
    preview_ = new QListWidget;
    preview_->setObjectName("generationZero");
    previewTitle_ = new QLabel;

    add_ = new QPushButton("Add…");
    new_ = new QPushButton("New…");
    remove_ = new QPushButton("Remove");
    up_ = new QPushButton("Up");
    down_ = new QPushButton("Down");
    open_ = new QPushButton("Open in editor");
    add_->setToolTip("Add seed rule sets from files");
    new_->setToolTip("Write a new seed in the editor; its File menu adds it here");
    auto* buttons = new QHBoxLayout;
    for (QPushButton* b : {add_, new_, remove_, up_, down_, open_}) buttons->addWidget(b);
    buttons->addStretch(1);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addLayout(buttons);
    layout->addWidget(table_, 3);
    layout->addWidget(previewTitle_);
    layout->addWidget(preview_, 1);

    const auto row = [this] { return table_->currentRow(); };
    connect(add_, &QPushButton::clicked, this, [this] {
        const QStringList files = QFileDialog::getOpenFileNames(
            this, "Add seed rule sets",
            QString::fromStdString(core::resourcePath("seeds").string()), "Rule sets (*.rules)");
        if (!files.isEmpty()) addFiles(files);
    });
    connect(new_, &QPushButton::clicked, this, &SeedComposer::newSeedRequested);
    connect(remove_, &QPushButton::clicked, this, [this, row] { removeRow(row()); });
    connect(up_, &QPushButton::clicked, this, [this, row] { moveRow(row(), row() - 1); });
    connect(down_, &QPushButton::clicked, this, [this, row] { moveRow(row(), row() + 1); });
    connect(open_, &QPushButton::clicked, this, [this, row] {
        if (row() >= 0)
            emit openInEditor(QString::fromStdString(experiment_.seedFiles[std::size_t(row())]));
    });
    connect(table_, &QTableWidget::cellDoubleClicked, this, [this](int r, int c) {
        if (c != Weight && r >= 0)
            emit openInEditor(QString::fromStdString(experiment_.seedFiles[std::size_t(r)]));
    });
    connect(table_, &QTableWidget::currentCellChanged, this, &SeedComposer::updateButtons);
    connect(table_, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
        if (filling_ || item->column() != Weight) return;
        bool ok = false;
        const double w = item->text().toDouble(&ok);
        if (!ok || !(w >= 0 && w <= 1e6)) {
            rebuild();  // not a weight: back to what it was
            return;
        }
        setWeight(item->row(), w);
    });
}

SeedComposer::~SeedComposer() = default;

void SeedComposer::setExperiment(const core::Experiment& e) {
    worker_.stop();
    experiment_ = e;
    success_.assign(e.seedFiles.size(), -1);
    rebuild();
    // Each seed on the test trials, one after another, off the GUI thread.
    const int token = ++measuring_;
    worker_.start([self = this, token, e](const std::atomic<bool>& cancel) {
        for (std::size_t i = 0; i < e.seedFiles.size() && !cancel; ++i) {
            const core::ParseResult p = core::parseRuleFile(e.seedFiles[i]);
            const double rate = p.ok()
                                    ? core::testOnTrials(e, p.ruleSet, core::Stream::TestLayout200,
                                                         e.protocol.finalTrials, 1, &cancel)
                                          .successRate()
                                    : -2;  // not measurable
            if (cancel) return;
            QMetaObject::invokeMethod(
                self, [self, token, i, rate] { self->onMeasured(token, int(i), rate); },
                Qt::QueuedConnection);
        }
    });
}

void SeedComposer::onMeasured(int token, int row, double rate) {
    if (token != measuring_ || row >= int(success_.size())) return;
    success_[std::size_t(row)] = rate;
    if (QTableWidgetItem* item = table_->item(row, Success)) {
        const QSignalBlocker quiet(table_);
        item->setText(rate < -1 ? "—" : QString("%1 %").arg(100 * rate, 0, 'f', 1));
    }
    bool all = true;
    for (double s : success_) all = all && s != -1;
    if (all) emit measured();
}

double SeedComposer::successOf(int row) const {
    return row >= 0 && row < int(success_.size()) ? success_[std::size_t(row)] : -1;
}

void SeedComposer::rebuild() {
    filling_ = true;
    const int keep = table_->currentRow();
    const auto& files = experiment_.seedFiles;
    const std::vector<int> variants =
        core::variantsPerSeed(files.size(), experiment_.ga.populationSize, experiment_.seedWeights);
    table_->setRowCount(int(files.size()));
    for (std::size_t i = 0; i < files.size(); ++i) {
        const core::ParseResult p = core::parseRuleFile(files[i]);
        QStringList problems;
        for (const core::Diagnostic& d : p.diagnostics)
            if (!d.warning)
                problems << QString::fromStdString(
                    d.format(QFileInfo(QString::fromStdString(files[i])).fileName().toStdString()));
        const double weight = experiment_.seedWeights.empty() ? 1.0 : experiment_.seedWeights[i];
        const double rate = success_[i];
        const QStringList cells{QFileInfo(QString::fromStdString(files[i])).fileName(),
                                p.ok() ? QString::number(p.ruleSet.rules.size()) : "—",
                                rate == -1  ? "measuring…"
                                : rate < -1 ? "—"
                                            : QString("%1 %").arg(100 * rate, 0, 'f', 1),
                                QString::number(weight),
                                QString::number(variants[i]),
                                problems.isEmpty() ? "none" : problems.join("; ")};
        for (int c = 0; c < ColumnCount; ++c) {
            auto* item = new QTableWidgetItem(cells[c]);
            Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
            if (c == Weight && editable_) f |= Qt::ItemIsEditable;
            item->setFlags(f);
            if (c == File) item->setToolTip(QString::fromStdString(files[i]));
            if (c == Problems && !problems.isEmpty()) {
                item->setForeground(QColor(0xb0, 0x10, 0x10));
                item->setToolTip(problems.join("\n"));
            }
            if (c != File && c != Problems)
                item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            table_->setItem(int(i), c, item);
        }
    }
    if (keep >= 0 && keep < table_->rowCount()) table_->setCurrentCell(keep, 0);
    // Generation 0 as the learner will make it (seeds, variants and all; no evaluation).
    preview_->clear();
    try {
        const core::Learner l(experiment_, {}, 1);
        for (const core::Member& m : l.population())
            preview_->addItem(QString("%1 · %2 · %3 rules")
                                  .arg(QString::fromStdString(m.rules.name),
                                       QString::fromStdString(m.rules.origin))
                                  .arg(m.rules.rules.size()));
        previewTitle_->setText(QString("Generation 0 (master seed %1): %2 members")
                                   .arg(experiment_.masterSeed)
                                   .arg(l.population().size()));
    } catch (const std::exception& ex) {
        previewTitle_->setText("Generation 0 cannot be made: " + QString::fromUtf8(ex.what()));
    }
    filling_ = false;
    updateButtons();
}

void SeedComposer::setEditable(bool on) {
    editable_ = on;
    rebuild();
}

void SeedComposer::updateButtons() {
    const int r = table_->currentRow();
    const int n = table_->rowCount();
    add_->setEnabled(editable_);
    new_->setEnabled(editable_);
    remove_->setEnabled(editable_ && r >= 0 && n > 1);
    up_->setEnabled(editable_ && r > 0);
    down_->setEnabled(editable_ && r >= 0 && r + 1 < n);
    open_->setEnabled(r >= 0);
}

void SeedComposer::emitEdited(QStringList files, std::vector<double> weights) {
    // Equal weights are the default; the experiment file then needs none.
    bool equal = true;
    for (double w : weights) equal = equal && w == weights.front();
    if (equal) weights.clear();
    emit seedsEdited(files, weights);
}

namespace {
QStringList toList(const std::vector<std::string>& v) {
    QStringList out;
    for (const auto& s : v) out << QString::fromStdString(s);
    return out;
}
std::vector<double> weightsOf(const core::Experiment& e) {
    return e.seedWeights.empty() ? std::vector<double>(e.seedFiles.size(), 1.0) : e.seedWeights;
}
}  // namespace

void SeedComposer::addFiles(const QStringList& files) {
    if (!editable_) return;
    QStringList list = toList(experiment_.seedFiles);
    std::vector<double> weights = weightsOf(experiment_);
    for (const QString& f : files) {
        const QString abs = QFileInfo(f).absoluteFilePath();
        if (list.contains(abs)) continue;
        list << abs;
        weights.push_back(1.0);
    }
    emitEdited(list, weights);
}

void SeedComposer::removeRow(int row) {
    if (!editable_ || row < 0 || row >= int(experiment_.seedFiles.size()) ||
        experiment_.seedFiles.size() < 2)
        return;
    QStringList list = toList(experiment_.seedFiles);
    std::vector<double> weights = weightsOf(experiment_);
    list.removeAt(row);
    weights.erase(weights.begin() + row);
    emitEdited(list, weights);
}

void SeedComposer::moveRow(int from, int to) {
    const int n = int(experiment_.seedFiles.size());
    if (!editable_ || from < 0 || from >= n || to < 0 || to >= n || from == to) return;
    QStringList list = toList(experiment_.seedFiles);
    std::vector<double> weights = weightsOf(experiment_);
    list.move(from, to);
    const double w = weights[std::size_t(from)];
    weights.erase(weights.begin() + from);
    weights.insert(weights.begin() + to, w);
    emitEdited(list, weights);
    table_->setCurrentCell(to, 0);
}

void SeedComposer::setWeight(int row, double weight) {
    if (!editable_ || row < 0 || row >= int(experiment_.seedFiles.size())) return;
    std::vector<double> weights = weightsOf(experiment_);
    weights[std::size_t(row)] = weight;
    double sum = 0;
    for (double w : weights) sum += w;
    if (!(sum > 0)) {
        rebuild();  // at least one seed must make variants
        return;
    }
    emitEdited(toList(experiment_.seedFiles), weights);
}

}  // namespace samuel::app
