// The export-size dialog: layout size and resolution of a chart image.
#include "app/studio/common/export_size_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QSpinBox>

namespace samuel::app {

ExportSizeDialog::ExportSizeDialog(QSize initial, double scale, bool bitmap, QWidget* parent)
    : QDialog(parent) {
    setWindowTitle("Image size");
    auto spin = [](int v) {
        auto* s = new QSpinBox;
        s->setRange(200, 8000);
        s->setSuffix(" px");
        s->setValue(v);
        return s;
    };
    width_ = spin(initial.width());
    height_ = spin(initial.height());
    scale_ = new QComboBox;
    for (int k = 1; k <= 4; ++k) scale_->addItem(QString("%1×").arg(k), k);
    scale_->setCurrentIndex(std::clamp(int(scale) - 1, 0, 3));
    scale_->setEnabled(bitmap);  // an SVG has no resolution
    scale_->setToolTip("The same layout with this many times the pixels (2× for print)");
    note_ = new QLabel;
    auto* form = new QFormLayout(this);
    form->addRow("Width", width_);
    form->addRow("Height", height_);
    form->addRow("Resolution", scale_);
    form->addRow(note_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    form->addRow(buttons);
    for (QSpinBox* s : {width_, height_})
        connect(s, &QSpinBox::valueChanged, this, &ExportSizeDialog::updateNote);
    connect(scale_, &QComboBox::currentIndexChanged, this, &ExportSizeDialog::updateNote);
    updateNote();
}

QSize ExportSizeDialog::size() const {
    return {width_->value(), height_->value()};
}

double ExportSizeDialog::scale() const {
    return scale_->currentData().toDouble();
}

void ExportSizeDialog::updateNote() {
    const QSize px = size() * scale();
    note_->setText(scale_->isEnabled()
                       ? QString("The image: %1 × %2 pixels").arg(px.width()).arg(px.height())
                       : QString("Vector graphic; the size sets the layout"));
}

}  // namespace samuel::app
