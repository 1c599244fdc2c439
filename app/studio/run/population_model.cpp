// The population table model: the last evaluated generation, best first.
#include "app/studio/run/population_model.h"

namespace samuel::app {

PopulationModel::PopulationModel(QObject* parent) : QAbstractTableModel(parent) {}

void PopulationModel::setPopulation(const std::vector<core::MemberSummary>& members,
                                    int generation) {
    beginResetModel();
    members_ = members;
    generation_ = generation;
    endResetModel();
}

const core::MemberSummary* PopulationModel::member(int row) const {
    return row >= 0 && row < rowCount() ? &members_[std::size_t(row)] : nullptr;
}

int PopulationModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : static_cast<int>(members_.size());
}

int PopulationModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant PopulationModel::data(const QModelIndex& index, int role) const {
    const core::MemberSummary* m = member(index.row());
    if (!m) return {};
    if (role == Qt::DisplayRole) {
        switch (index.column()) {
            case Rank:
                return index.row() + 1;
            case Name:
                return QString::fromStdString(m->name);
            case Fitness:
                return QString::number(m->fitness, 'f', 3);
            case Successes:
                return QString("%1 / %2").arg(m->successes).arg(m->trials);
            case Rules:
                return m->rules;
            case Origin:
                return QString::fromStdString(m->origin);
            case Age:
                return QString::number(m->meanRuleAge, 'f', 1);
        }
    }
    if (role == Qt::ToolTipRole && index.column() == Origin)
        return QString::fromStdString(m->origin);
    if (role == Qt::ToolTipRole && index.column() == Age)
        return QString(
            "Mean age of its rules, in generations (rule sets are bred anew each generation)");
    if (role == Qt::TextAlignmentRole && index.column() != Name && index.column() != Origin)
        return int(Qt::AlignRight | Qt::AlignVCenter);
    return {};
}

QVariant PopulationModel::headerData(int section, Qt::Orientation o, int role) const {
    if (o != Qt::Horizontal || role != Qt::DisplayRole) return {};
    static const char* names[] = {"Rank",  "Rule set", "Fitness", "Successes",
                                  "Rules", "Origin",   "Rule age"};
    return names[section];
}

}  // namespace samuel::app
