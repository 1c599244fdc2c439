// The rule-set table model: rules as rows, with highlight and edits.
#include "editor/rule_set_model.h"

#include <QBrush>
#include <QColor>
#include <QFont>

#include "core/rules/rule_text.h"

namespace samuel::editor {

RuleSetModel::RuleSetModel(QObject* parent) : QAbstractTableModel(parent) {}

void RuleSetModel::setRuleSet(const core::RuleSet& rs) {
    beginResetModel();
    rs_ = rs;
    texts_.clear();
    for (const auto& r : rs_.rules)
        texts_ << QString::fromStdString(core::printRule(r, core::defaultAttributes(), false));
    highlight_ = -1;
    endResetModel();
}

void RuleSetModel::setHighlight(int row, bool partial) {
    if (row == highlight_ && partial == partial_) return;
    const int old = highlight_;
    highlight_ = row;
    partial_ = partial;
    for (int r : {old, row})
        if (r >= 0 && r < rowCount()) emit dataChanged(index(r, 0), index(r, ColumnCount - 1));
}

int RuleSetModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(rs_.rules.size());
}

int RuleSetModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant RuleSetModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rowCount()) return {};
    const core::Rule& r = rs_.rules[static_cast<std::size_t>(index.row())];
    if (role == Qt::DisplayRole) {
        switch (index.column()) {
            case Index:
                return index.row() + 1;  // people count rules from 1, as the editor does
            case Text:
                return texts_[index.row()];
            case Strength:
                return QString::number(r.meanStrength(), 'f', 3);
            case Fires:
                return r.fires;
            case Origin:
                return QString::fromStdString(r.op);
        }
    }
    if (role == Qt::ToolTipRole && index.column() == Text) return texts_[index.row()];
    if (role == Qt::BackgroundRole && index.row() == highlight_)
        return QBrush(partial_ ? QColor(255, 226, 160) : QColor(180, 215, 255));
    if (role == Qt::FontRole && index.row() == highlight_) {
        QFont f;
        f.setBold(true);
        return f;
    }
    if (role == Qt::TextAlignmentRole && index.column() != Text && index.column() != Origin)
        return int(Qt::AlignRight | Qt::AlignVCenter);
    return {};
}

QVariant RuleSetModel::headerData(int section, Qt::Orientation o, int role) const {
    if (o != Qt::Horizontal || role != Qt::DisplayRole) return {};
    static const char* names[] = {"#", "Rule", "Strength", "Fired", "Made by"};
    return names[section];
}

}  // namespace samuel::editor
