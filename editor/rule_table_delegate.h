#pragma once
/// Cell editors of the rule table: an interval editor on a sensor's grid, a spin box on an
/// action's grid (its lowest entry, "not set", leaves the action to other rules).

#include <QStyledItemDelegate>

namespace samuel::editor {

/// Delegate of RuleTableModel cells. GUI thread only.
class RuleTableDelegate : public QStyledItemDelegate {
    Q_OBJECT
public:
    using QStyledItemDelegate::QStyledItemDelegate;

    QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem& option,
                          const QModelIndex& index) const override;
    void setEditorData(QWidget* editor, const QModelIndex& index) const override;
    void setModelData(QWidget* editor, QAbstractItemModel* model,
                      const QModelIndex& index) const override;
    void updateEditorGeometry(QWidget* editor, const QStyleOptionViewItem& option,
                              const QModelIndex& index) const override;
};

}  // namespace samuel::editor
