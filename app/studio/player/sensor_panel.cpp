// The sensor panel: the virtual sensors and the action of the step on show.
#include "app/studio/player/sensor_panel.h"

#include <QHeaderView>

#include "core/rules/attributes.h"

namespace samuel::app {

SensorPanel::SensorPanel(QWidget* parent) : QTableWidget(int(core::kAttrCount) + 2, 2, parent) {
    setHorizontalHeaderLabels({"Virtual sensor", "Value"});
    verticalHeader()->hide();
    horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    verticalHeader()->setDefaultSectionSize(20);
    setEditTriggers(QAbstractItemView::NoEditTriggers);
    setFocusPolicy(Qt::NoFocus);
    const auto& attrs = core::defaultAttributes();
    auto text = [](std::string_view s) { return QString::fromUtf8(s.data(), int(s.size())); };
    for (std::size_t a = 0; a < core::kAttrCount; ++a)
        setItem(int(a), 0,
                new QTableWidgetItem(
                    QString("%1 (%2)").arg(text(attrs.attrs[a].name), text(attrs.attrs[a].unit))));
    setItem(int(core::kAttrCount), 0, new QTableWidgetItem("→ speed (in/s)"));
    setItem(int(core::kAttrCount) + 1, 0, new QTableWidgetItem("→ turn (°/s)"));
    for (int r = 0; r < rowCount(); ++r) setItem(r, 1, new QTableWidgetItem("–"));
    setMinimumWidth(230);
    // Whole when there is room; on a small screen it scrolls instead of pushing the window
    // taller than the screen.
    setMaximumHeight(horizontalHeader()->sizeHint().height() + 20 * rowCount() + 4);
    setMinimumHeight(horizontalHeader()->sizeHint().height() + 20 * 5);
}

void SensorPanel::showStep(const core::SensorState& sensors, const core::Action& action) {
    for (std::size_t a = 0; a < core::kAttrCount; ++a)
        item(int(a), 1)->setText(
            QString::number(sensors[a], 'f', a == std::size_t(core::Attr::Time) ? 0 : 1));
    // One decimal: baselines command continuous rates, rules grid values.
    item(int(core::kAttrCount), 1)->setText(QString::number(action.speed, 'f', 1));
    item(int(core::kAttrCount) + 1, 1)->setText(QString::number(action.turn + 0.0, 'f', 1));
}

}  // namespace samuel::app
