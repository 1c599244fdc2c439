// The experiment panel: a form over an experiment's common keys, validated by the core reader.
#include "app/studio/edit/experiment_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QRegularExpressionValidator>
#include <QSpinBox>
#include <QVBoxLayout>
#include <nlohmann/json.hpp>

#include "core/resources.h"

namespace samuel::app {
namespace {

QSpinBox* spin(int lo, int hi, int value, const QString& tip) {
    auto* s = new QSpinBox;
    s->setRange(lo, hi);
    s->setValue(value);
    s->setToolTip(tip);
    return s;
}

/// A number with a unit; `scale` shows a fraction as a percentage (100) or a length as is (1).
QDoubleSpinBox* dspin(double lo, double hi, double value, double scale, const QString& suffix,
                      const QString& name, const QString& tip) {
    auto* s = new QDoubleSpinBox;
    s->setRange(lo * scale, hi * scale);
    s->setDecimals(1);
    s->setSuffix(suffix);
    s->setValue(value * scale);
    s->setProperty("shown", s->value());  // as rounded for display
    s->setObjectName(name);
    s->setToolTip(tip);
    return s;
}

/// Writes a dspin's value to `key` only when it was edited, so that display rounding never
/// changes a value the user did not touch.
void putIfEdited(nlohmann::json& j, const char* key, const QDoubleSpinBox* s, double scale) {
    if (s->value() != s->property("shown").toDouble()) j[key] = s->value() / scale;
}

/// The shipped profiles (resources/profiles/*.json) and the experiment's own.
QComboBox* profileBox(const std::string& current) {
    auto* c = new QComboBox;
    c->setEditable(true);  // a profile file of one's own may be typed in
    for (const std::string& name : core::shippedProfileNames())
        c->addItem(QString::fromStdString(name));
    if (c->findText(QString::fromStdString(current)) < 0)
        c->addItem(QString::fromStdString(current));
    c->setCurrentText(QString::fromStdString(current));
    c->setToolTip("Simulation profile: a shipped name (paper, reality) or a profile file");
    return c;
}

}  // namespace

ExperimentDialog::ExperimentDialog(const core::Experiment& e, std::filesystem::path baseDir,
                                   QWidget* parent)
    : QDialog(parent), original_(e), edited_(e), baseDir_(std::move(baseDir)) {
    setWindowTitle("Experiment settings");
    makeFields(e);
    layOut();
}

// One field per setting, each holding e's value.
void ExperimentDialog::makeFields(const core::Experiment& e) {
    name_ = new QLineEdit(QString::fromStdString(e.name));
    seed_ = new QLineEdit(QString::number(e.masterSeed));
    seed_->setValidator(new QRegularExpressionValidator(QRegularExpression("[0-9]{1,19}"), seed_));
    seed_->setToolTip(
        "Same master seed, same results: for any number of threads, and after a "
        "resume");
    population_ = spin(2, 100000, e.ga.populationSize, "Rule sets in the population (paper: 50)");
    trials_ = spin(1, 100000, e.ga.trialsPerEvaluation,
                   "Training trials that give each rule set its fitness (paper: 20)");
    generations_ = spin(0, 100000, e.ga.generations, "Generations (paper: 50)");
    elitism_ = spin(0, 1000, e.ga.elitism,
                    "Best rule sets copied unchanged into the next generation (SAMUEL: 0)");
    common_ = new QCheckBox("All rule sets of a generation train on the same layouts");
    common_->setChecked(e.ga.commonLayouts);
    training_ = profileBox(e.trainingProfileName);
    test_ = profileBox(e.testProfileName);
    training_->setObjectName("trainingProfile");
    test_->setObjectName("testProfile");
    maxSteps_ = spin(1, 10000, e.task.maxSteps, "Decision steps before a trial times out");
    goalRadius_ = new QDoubleSpinBox;
    goalRadius_->setRange(1, 1000);
    goalRadius_->setSuffix(" in");
    goalRadius_->setValue(e.task.goalRadius);
    minBoxes_ =
        spin(0, 10, e.task.obstacles.minPerRegion, "Fewest boxes in each of the five regions");
    maxBoxes_ =
        spin(0, 10, e.task.obstacles.maxPerRegion, "Most boxes in each of the five regions");
    // The room's choices of spec section 4, which docs/results.md measures the learner against.
    const core::ObstacleSpec& o = e.task.obstacles;
    centre_ = dspin(0.05, 1, o.centreFraction, 100, " %", "centreFraction",
                    "The centre region's share of the room's length and width (spec: 40 %)");
    overlap_ = dspin(0, 0.5, o.quarterOverlap, 100, " %", "quarterOverlap",
                     "How far the four quarter regions reach past the middle lines, as a share "
                     "of the room's side (spec: 5 %)");
    clearance_ = dspin(0, 1000, o.clearance, 1, " in", "clearance",
                       "Free space kept around the start and the goal (spec: one robot diameter)");
    every_ = spin(1, 100000, e.protocol.every, "A Figure-2 point every this many generations");
    every_->setSuffix(" generations");
    finalTrials_ = spin(1, 1000000, e.protocol.finalTrials,
                        "Test trials behind each Figure-2 point (paper: 200)");
}

void ExperimentDialog::layOut() {
    auto group = [](const QString& title,
                    std::initializer_list<std::pair<QString, QWidget*>> rows) {
        auto* g = new QGroupBox(title);
        auto* f = new QFormLayout(g);
        for (const auto& [label, w] : rows) f->addRow(label, w);
        return g;
    };
    // Two columns, so the dialog fits a 1024×700 screen with its buttons.
    auto* layout = new QVBoxLayout(this);
    auto* columns = new QHBoxLayout;
    auto* left = new QVBoxLayout;
    columns->addLayout(left);
    layout->addLayout(columns);
    left->addWidget(group("Experiment", {{"Name", name_}, {"Master seed", seed_}}));
    left->addWidget(group("Genetic algorithm", {{"Population", population_},
                                                {"Trials per rule set", trials_},
                                                {"Generations", generations_},
                                                {"Elitism", elitism_},
                                                {"", common_}}));
    left->addWidget(group("Figure 2", {{"Point every", every_}, {"Test trials", finalTrials_}}));
    left->addStretch(1);
    columns->addWidget(group("Simulation", {{"Training profile", training_},
                                            {"Test profile", test_},
                                            {"Decision steps", maxSteps_},
                                            {"Goal radius", goalRadius_},
                                            {"Boxes per region, from", minBoxes_},
                                            {"to", maxBoxes_},
                                            {"Centre region", centre_},
                                            {"Quarters overlap", overlap_},
                                            {"Clearance at start and goal", clearance_}}));
    errors_ = new QLabel;
    errors_->setObjectName("experimentErrors");
    errors_->setStyleSheet("color: #b01010");
    errors_->setWordWrap(true);
    errors_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(errors_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
    layout->setSizeConstraint(QLayout::SetFixedSize);
}

bool ExperimentDialog::apply() {
    // Through the file format, so the reader's ranges and cross-checks are the only rules.
    nlohmann::json j = core::experimentToJson(original_);
    j["name"] = name_->text().toStdString();
    j["master_seed"] = seed_->text().toULongLong();
    j["ga"]["population_size"] = population_->value();
    j["ga"]["trials_per_evaluation"] = trials_->value();
    j["ga"]["generations"] = generations_->value();
    j["ga"]["elitism"] = elitism_->value();
    j["ga"]["common_layouts"] = common_->isChecked();
    // An unchanged profile stays inline (it may be the experiment's own); a new one by name.
    if (training_->currentText().toStdString() != original_.trainingProfileName)
        j["training_profile"] = training_->currentText().toStdString();
    if (test_->currentText().toStdString() != original_.testProfileName)
        j["test_profile"] = test_->currentText().toStdString();
    j["task"]["max_steps"] = maxSteps_->value();
    j["task"]["goal_radius_in"] = goalRadius_->value();
    j["task"]["obstacles"]["min_per_region"] = minBoxes_->value();
    j["task"]["obstacles"]["max_per_region"] = maxBoxes_->value();
    putIfEdited(j["task"]["obstacles"], "centre_fraction", centre_, 100);
    putIfEdited(j["task"]["obstacles"], "quarter_overlap", overlap_, 100);
    putIfEdited(j["task"]["obstacles"], "clearance_in", clearance_, 1);
    j["protocol"]["every"] = every_->value();
    j["protocol"]["final_trials"] = finalTrials_->value();
    core::ConfigErrors errors;
    core::Experiment e = core::experimentFromJson(j, baseDir_, errors);
    QStringList lines;
    for (const auto& m : errors.messages) lines << QString::fromStdString(m);
    if (seed_->text().isEmpty()) lines << "key 'master_seed': give a number";
    errors_->setText(lines.join("\n"));
    if (!lines.isEmpty()) return false;
    edited_ = std::move(e);
    return true;
}

QString ExperimentDialog::errors() const {
    return errors_->text();
}

void ExperimentDialog::accept() {
    if (apply()) QDialog::accept();
}

}  // namespace samuel::app
