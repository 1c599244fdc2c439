#pragma once
/// A table model over one rule set: a row per rule with its text and statistics, and one
/// highlighted row (the rule that fired at the step being watched).

#include <QAbstractTableModel>

#include "core/rules/rule_set.h"

namespace samuel::editor {

/// Read-only view model of a core::RuleSet. GUI thread only.
class RuleSetModel : public QAbstractTableModel {
    Q_OBJECT
public:
    /// Columns; Index shows the rule's number counted from 1, as the editor's table does.
    enum Column { Index, Text, Strength, Fires, Origin, ColumnCount };

    explicit RuleSetModel(QObject* parent = nullptr);

    /// Replaces the rule set shown.
    void setRuleSet(const core::RuleSet& rs);
    const core::RuleSet& ruleSet() const { return rs_; }
    /// Highlights rule `row` (-1 for none); `partial` marks a partial match.
    void setHighlight(int row, bool partial = false);
    int highlight() const { return highlight_; }

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation o, int role) const override;

private:
    core::RuleSet rs_;
    QStringList texts_;
    int highlight_ = -1;
    bool partial_ = false;
};

}  // namespace samuel::editor
