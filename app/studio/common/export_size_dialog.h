#pragma once
/// Asks the size and resolution of an exported chart image.

#include <QDialog>
#include <QSize>

class QComboBox;
class QLabel;
class QSpinBox;

namespace samuel::app {

/// Width and height in layout pixels, and a resolution factor for bitmaps (1× to 4×).
class ExportSizeDialog : public QDialog {
    Q_OBJECT
public:
    ExportSizeDialog(QSize initial, double scale, bool bitmap, QWidget* parent = nullptr);
    QSize size() const;
    double scale() const;

private:
    void updateNote();
    QSpinBox* width_;
    QSpinBox* height_;
    QComboBox* scale_;
    QLabel* note_;
};

}  // namespace samuel::app
