// Cell editors of the rule table.
#include "editor/rule_table_delegate.h"

#include <QDoubleSpinBox>

#include "editor/interval_editor.h"
#include "editor/rule_table_model.h"

namespace samuel::editor {

namespace {

const core::AttributeInfo* actionInfo(const QModelIndex& index) {
    const int a = index.column() - RuleTableModel::kFirstAct;
    if (a < 0 || a >= int(core::kActCount)) return nullptr;
    return &core::defaultAttributes().acts[std::size_t(a)];
}

}  // namespace

QWidget* RuleTableDelegate::createEditor(QWidget* parent, const QStyleOptionViewItem& option,
                                         const QModelIndex& index) const {
    if (const int a = RuleTableModel::attrOfColumn(index.column()); a >= 0)
        return new IntervalEditor(core::Attr(a), core::defaultAttributes(), parent);
    if (const core::AttributeInfo* info = actionInfo(index)) {
        auto* box = new QDoubleSpinBox(parent);
        // One step below the range stands for "not set".
        box->setRange(info->min - info->step, info->max);
        box->setSingleStep(info->step);
        box->setDecimals(0);
        box->setSpecialValueText("not set");
        box->setSuffix(" " + QString::fromUtf8(info->unit.data(), qsizetype(info->unit.size())));
        return box;
    }
    return QStyledItemDelegate::createEditor(parent, option, index);
}

void RuleTableDelegate::setEditorData(QWidget* editor, const QModelIndex& index) const {
    if (auto* iv = qobject_cast<IntervalEditor*>(editor)) {
        // An "any" cell opens on its full range, ready to be narrowed; left whole, it stays any.
        QVariantMap v = index.data(Qt::EditRole).toMap();
        v["any"] = false;
        iv->setValue(v);
    } else if (auto* box = qobject_cast<QDoubleSpinBox*>(editor); box && actionInfo(index)) {
        const QVariant v = index.data(Qt::EditRole);
        box->setValue(v.isValid() ? v.toDouble() : box->minimum());
    } else {
        QStyledItemDelegate::setEditorData(editor, index);
    }
}

void RuleTableDelegate::setModelData(QWidget* editor, QAbstractItemModel* model,
                                     const QModelIndex& index) const {
    if (auto* iv = qobject_cast<IntervalEditor*>(editor)) {
        model->setData(index, iv->value(), Qt::EditRole);
    } else if (auto* box = qobject_cast<QDoubleSpinBox*>(editor); box && actionInfo(index)) {
        box->interpretText();
        model->setData(index,
                       box->value() < box->minimum() + 0.5 * box->singleStep()
                           ? QVariant()
                           : QVariant(box->value()),
                       Qt::EditRole);
    } else {
        QStyledItemDelegate::setModelData(editor, model, index);
    }
}

void RuleTableDelegate::updateEditorGeometry(QWidget* editor, const QStyleOptionViewItem& option,
                                             const QModelIndex& index) const {
    (void)index;
    // The interval editor needs more room than its cell: it opens wider, over the neighbours.
    QRect r = option.rect;
    r.setWidth(std::max(r.width(), editor->sizeHint().width()));
    editor->setGeometry(r);
}

}  // namespace samuel::editor
