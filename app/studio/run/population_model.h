#pragma once
/// The population as a table: rank, fitness, successes, rules, origin and the age of its rules.

#include <QAbstractTableModel>
#include <vector>

#include "core/learn/ga/learner.h"

namespace samuel::app {

/// Table model of the last evaluated population (values copied from a GenerationUpdate).
class PopulationModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { Rank, Name, Fitness, Successes, Rules, Origin, Age, ColumnCount };
    explicit PopulationModel(QObject* parent = nullptr);

    /// Replaces the rows; `generation` is the generation they were evaluated in.
    void setPopulation(const std::vector<core::MemberSummary>& members, int generation);
    const core::MemberSummary* member(int row) const;

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation o, int role) const override;

private:
    std::vector<core::MemberSummary> members_;
    int generation_ = 0;
};

}  // namespace samuel::app
