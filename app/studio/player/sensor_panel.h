#pragma once
/// The virtual sensors and the action of one decision step, as a two-column table.

#include <QTableWidget>

#include "core/sim/episode.h"

namespace samuel::app {

/// Shows what the rules saw (every virtual sensor with its unit) and what was commanded.
class SensorPanel : public QTableWidget {
    Q_OBJECT
public:
    explicit SensorPanel(QWidget* parent = nullptr);
    /// The readings and the action of one step.
    void showStep(const core::SensorState& sensors, const core::Action& action);
    /// The height that shows every row.
    int wholeHeight() const { return maximumHeight(); }
};

}  // namespace samuel::app
