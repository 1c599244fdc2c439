// The instruments panel: operator ledger totals, champion lineage, strength check.
#include "app/studio/run/instruments_panel.h"

#include <QHeaderView>
#include <QLabel>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

namespace samuel::app {

namespace {

QTableWidget* makeTable(const QStringList& headers) {
    auto* t = new QTableWidget(0, int(headers.size()));
    t->setHorizontalHeaderLabels(headers);
    t->verticalHeader()->hide();
    t->verticalHeader()->setDefaultSectionSize(22);
    t->setEditTriggers(QAbstractItemView::NoEditTriggers);
    t->setSelectionBehavior(QAbstractItemView::SelectRows);
    t->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    t->horizontalHeader()->setStretchLastSection(true);
    return t;
}

QTableWidgetItem* cell(const QString& text, bool number = true) {
    auto* i = new QTableWidgetItem(text);
    if (number) i->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
    return i;
}

QString fraction(int part, int whole) {
    if (part < 0 || whole <= 0) return "—";
    return QString("%1 (%2 %)").arg(part).arg(100.0 * part / whole, 0, 'f', 0);
}

QString signedPoints(double rate) {
    return QString("%1%2").arg(rate >= 0 ? "+" : "").arg(100 * rate, 0, 'f', 1);
}

}  // namespace

InstrumentsPanel::InstrumentsPanel(QWidget* parent) : QWidget(parent) {
    operators_ = makeTable({"Operator", "Children", "Rules", "Ever fired", "Alive 5 gen. on",
                            "Paired", "Success gain (points)", "Payoff gain"});
    operators_->setToolTip(
        "What each operator did over the run. Gains compare a member with its parent on the "
        "member's own fitness trials (ga.paired_parents); every operator that touched a member "
        "shares its gain.");
    lineage_ = makeTable({"Gen.", "Rule set", "Parent", "Operators", "Deleted", "Fitness",
                          "Successes", "Success gain (points)"});
    lineage_->setToolTip(
        "The champion's ancestors, oldest first: how each was made and what "
        "the change did on paired trials.");
    strength_ = new QLabel;
    strength_->setWordWrap(true);
    strength_->setToolTip(
        "Within each rule set, the correlation between a rule's strength and the mean payoff "
        "of the episodes it was active in, averaged over the population: near 1, conflict "
        "resolution prefers the rules that do better.");

    auto* opsBox = new QWidget;
    auto* opsLayout = new QVBoxLayout(opsBox);
    opsLayout->setContentsMargins(0, 0, 0, 0);
    opsLayout->addWidget(new QLabel("<b>Operator ledger</b> — the whole run so far"));
    opsLayout->addWidget(operators_);
    auto* lineBox = new QWidget;
    auto* lineLayout = new QVBoxLayout(lineBox);
    lineLayout->setContentsMargins(0, 0, 0, 0);
    lineLayout->addWidget(new QLabel("<b>Champion's lineage</b>"));
    lineLayout->addWidget(lineage_);
    auto* split = new QSplitter(Qt::Vertical);
    split->addWidget(opsBox);
    split->addWidget(lineBox);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(split, 1);
    layout->addWidget(strength_);
    clear();
}

void InstrumentsPanel::clear() {
    operators_->setRowCount(0);
    lineage_->setRowCount(0);
    strength_->setText("Strength check: no generation evaluated yet.");
}

QString InstrumentsPanel::strengthText() const {
    return strength_->text();
}

void InstrumentsPanel::setUpdate(const GenerationUpdate& u) {
    operators_->setRowCount(int(u.operatorTotals.size()));
    for (int i = 0; i < int(u.operatorTotals.size()); ++i) {
        const core::LedgerRow& r = u.operatorTotals[std::size_t(i)];
        const bool ruleOp = r.fired >= 0;
        operators_->setItem(i, 0, cell(QString::fromStdString(r.op), false));
        operators_->setItem(i, 1, cell(QString::number(r.children)));
        operators_->setItem(i, 2, cell(r.rules ? QString::number(r.rules) : "—"));
        operators_->setItem(i, 3, cell(ruleOp ? fraction(r.fired, r.rules) : "—"));
        operators_->setItem(i, 4, cell(ruleOp ? fraction(r.survived, r.rules) : "—"));
        operators_->setItem(i, 5, cell(QString::number(r.paired)));
        operators_->setItem(i, 6, cell(r.paired ? signedPoints(r.successGain) : "—"));
        operators_->setItem(i, 7, cell(r.paired ? QString::number(r.payoffGain, 'f', 3) : "—"));
    }
    lineage_->setRowCount(int(u.lineage.size()));
    for (int i = 0; i < int(u.lineage.size()); ++i) {
        const core::LineageEntry& e = u.lineage[std::size_t(i)];
        lineage_->setItem(i, 0, cell(QString::number(e.generation)));
        lineage_->setItem(i, 1, cell(QString::fromStdString(e.name), false));
        lineage_->setItem(i, 2, cell(QString::fromStdString(e.parent), false));
        lineage_->setItem(i, 3, cell(QString::fromStdString(e.ops.empty() ? "—" : e.ops), false));
        lineage_->setItem(i, 4, cell(QString::number(e.deleted)));
        lineage_->setItem(i, 5, cell(QString::number(e.fitness, 'f', 3)));
        lineage_->setItem(i, 6, cell(QString("%1 / %2").arg(e.successes).arg(e.trials)));
        lineage_->setItem(i, 7, cell(e.paired ? signedPoints(e.successGain) : "—"));
    }
    if (u.strengths.empty()) return;
    const core::StrengthRow& s = u.strengths.back();
    strength_->setText(
        s.members ? QString("Strength check, generation %1: strength and payoff-when-active "
                            "correlate at %2 within a rule set (mean of %3); strengths spread "
                            "%4, their payoffs %5.")
                        .arg(s.generation)
                        .arg(s.correlation, 0, 'f', 2)
                        .arg(s.members)
                        .arg(s.strengthSpread, 0, 'f', 3)
                        .arg(s.payoffSpread, 0, 'f', 3)
                  : QString("Strength check, generation %1: no rule set has three active rules.")
                        .arg(s.generation));
}

}  // namespace samuel::app
