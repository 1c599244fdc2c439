#pragma once
/// The seed composer: the experiment's seed rule sets, always listed with their rules, their
/// success on the experiment's test trials (measured in the background), their problems, and
/// how many of generation 0's variants each contributes (set by weight); add, make new, remove,
/// reorder, open in the editor; and a preview of generation 0.

#include <QStringList>
#include <QWidget>
#include <vector>

#include "app/studio/common/background_thread.h"
#include "core/learn/run/experiment.h"

class QLabel;
class QListWidget;
class QPushButton;
class QTableWidget;

namespace samuel::app {

/// The Seeds tab. GUI thread only; measurements run on a thread of its own.
class SeedComposer : public QWidget {
    Q_OBJECT
public:
    enum Column { File, Rules, Success, Weight, Variants, Problems, ColumnCount };

    explicit SeedComposer(QWidget* parent = nullptr);
    ~SeedComposer() override;

    /// Shows the experiment's seeds and starts measuring them.
    void setExperiment(const core::Experiment& e);
    /// Off while a run goes on: the seeds of a running experiment stay as they are.
    void setEditable(bool on);

    QTableWidget* table() const { return table_; }
    QListWidget* preview() const { return preview_; }
    /// Success rate of seed `row` on the test trials, or -1 until it is measured.
    double successOf(int row) const;
    /// Adds rule files at the end (those already there are skipped).
    void addFiles(const QStringList& files);
    void removeRow(int row);
    void moveRow(int from, int to);
    /// Sets seed `row`'s weight (its share of generation 0's variants).
    void setWeight(int row, double weight);

signals:
    /// The user changed the list: the files in order and their weights (empty: equal).
    void seedsEdited(const QStringList& files, const std::vector<double>& weights);
    void openInEditor(const QString& path);
    /// "New…": the owner opens an editor on a new rule set.
    void newSeedRequested();
    /// Every seed's success is known.
    void measured();

private:
    void rebuild();
    void updateButtons();
    void emitEdited(QStringList files, std::vector<double> weights);
    void onMeasured(int generation, int row, double rate);

    core::Experiment experiment_;
    std::vector<double> success_;
    bool editable_ = true;
    bool filling_ = false;  // rebuild() in progress: cell changes are not edits
    int measuring_ = 0;     // numbers measurements, so stale results are dropped
    BackgroundThread worker_;

    QTableWidget* table_;
    QListWidget* preview_;
    QLabel* previewTitle_;
    QPushButton *add_, *new_, *remove_, *up_, *down_, *open_;
};

}  // namespace samuel::app
