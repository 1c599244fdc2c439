#pragma once
/// The table view of a rule set: one row per rule, interval editors on the sensors' grids,
/// the actions, the statistics read-only; add, duplicate, delete, move (buttons, keys, drag).
/// While the text has errors the table is read-only and says so.

#include <QWidget>

class QLabel;
class QTableView;
class QAction;

namespace samuel::editor {

class RuleSetDocument;
class RuleTableModel;

/// A rule table over a RuleSetDocument. GUI thread only.
class RuleTableView : public QWidget {
    Q_OBJECT
public:
    explicit RuleTableView(RuleSetDocument* doc, QWidget* parent = nullptr);

    QTableView* tableView() const { return table_; }
    RuleTableModel* model() const { return model_; }
    /// The selected rule's row, or -1.
    int currentRow() const;
    void selectRow(int row);

    /// The row actions, for menus (Add, Duplicate, Delete, Move up, Move down).
    QList<QAction*> rowActions() const;

private:
    void updateState();
    void runAndSelect(int row);

    RuleSetDocument* doc_;
    RuleTableModel* model_;
    QTableView* table_;
    QLabel* banner_;
    QAction *add_, *duplicate_, *delete_, *up_, *down_;
};

}  // namespace samuel::editor
