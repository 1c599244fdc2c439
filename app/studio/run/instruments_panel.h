#pragma once
/// The learner's instruments in the window: what each rule operator did over the run, the
/// champion's lineage, and whether strengths follow payoffs (core/learn/ga/ledger.h).

#include <QWidget>
#include <vector>

#include "app/studio/run/generation_update.h"

class QLabel;
class QTableWidget;

namespace samuel::app {

/// Two tables and a line of text, refreshed from each generation's update.
class InstrumentsPanel : public QWidget {
    Q_OBJECT
public:
    explicit InstrumentsPanel(QWidget* parent = nullptr);

    /// Shows the instruments of an update (values only).
    void setUpdate(const GenerationUpdate& u);
    /// Empties the panel (a new experiment).
    void clear();

    /// The operator table (tests read it).
    QTableWidget* operatorTable() const { return operators_; }
    /// The lineage table (tests read it).
    QTableWidget* lineageTable() const { return lineage_; }
    /// The strength line's text.
    QString strengthText() const;

private:
    QTableWidget* operators_;
    QTableWidget* lineage_;
    QLabel* strength_;
};

}  // namespace samuel::app
