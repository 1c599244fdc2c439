#pragma once
/// Windows sized to the screen they open on: the size a window prefers, never more than the
/// screen offers (a 1024×700 laptop included), its title bar counted.

#include <QSize>

class QWidget;

namespace samuel::app {

/// Height a window manager's title bar and frame take, allowed for on every screen.
inline constexpr int kFrameAllowance = 32;

/// Resizes w to `preferred`, bounded by `available` (the screen's available size when empty)
/// less the frame allowance.
void fitToScreen(QWidget* w, QSize preferred, QSize available = {});

}  // namespace samuel::app
