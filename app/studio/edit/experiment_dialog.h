#pragma once
/// Edits an experiment's common parameters (population, trials, generations, master seed,
/// profiles, task, protocol) with the experiment reader's own validation.

#include <QDialog>
#include <filesystem>

#include "core/learn/run/experiment.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace samuel::app {

/// The experiment panel: a form over the keys people change most. OK checks the result with
/// core::experimentFromJson, so every error reads as it would from a file (with its key).
class ExperimentDialog : public QDialog {
    Q_OBJECT
public:
    /// `baseDir`: the folder relative paths in the experiment resolve against.
    ExperimentDialog(const core::Experiment& e, std::filesystem::path baseDir,
                     QWidget* parent = nullptr);

    /// The experiment as edited (valid once accepted).
    const core::Experiment& experiment() const { return edited_; }
    /// Applies the form; false (and the errors shown in the dialog) when the reader refuses.
    bool apply();
    /// The errors of the last apply(), one per line.
    QString errors() const;

    QSpinBox* populationBox() const { return population_; }
    QSpinBox* elitismBox() const { return elitism_; }
    QSpinBox* generationsBox() const { return generations_; }

    void accept() override;

private:
    void makeFields(const core::Experiment& e);
    void layOut();
    core::Experiment original_, edited_;
    std::filesystem::path baseDir_;
    QLineEdit* name_;
    QLineEdit* seed_;
    QSpinBox* population_;
    QSpinBox* trials_;
    QSpinBox* generations_;
    QSpinBox* elitism_;
    QCheckBox* common_;
    QComboBox* training_;
    QComboBox* test_;
    QSpinBox* maxSteps_;
    QDoubleSpinBox* goalRadius_;
    QSpinBox* minBoxes_;
    QSpinBox* maxBoxes_;
    QDoubleSpinBox* centre_;
    QDoubleSpinBox* overlap_;
    QDoubleSpinBox* clearance_;
    QSpinBox* every_;
    QSpinBox* finalTrials_;
    QLabel* errors_;
};

}  // namespace samuel::app
