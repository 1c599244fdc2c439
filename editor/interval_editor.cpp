// The interval editor of a sensor cell: any, or bounds on the attribute's grid.
#include "editor/interval_editor.h"

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QToolButton>
#include <cmath>

namespace samuel::editor {

namespace {

QDoubleSpinBox* boundBox(const core::AttributeInfo& info, const core::AttributeTable& t,
                         core::Attr attr) {
    auto* box = new QDoubleSpinBox;
    box->setRange(info.min, info.max);
    box->setSingleStep(info.step);
    box->setDecimals(info.step == std::floor(info.step) ? 0 : 2);
    box->setSuffix(" " + QString::fromUtf8(info.unit.data(), qsizetype(info.unit.size())));
    box->setWrapping(info.cyclic);
    box->setKeyboardTracking(false);
    // Values stay on the grid: the operators and the parser snap the same way.
    QObject::connect(box, &QDoubleSpinBox::editingFinished, box,
                     [box, &t, attr] { box->setValue(t.snap(attr, box->value())); });
    return box;
}

QToolButton* bracketButton(const QString& closed, const QString& open) {
    auto* b = new QToolButton;
    b->setCheckable(true);  // checked: the end is open (excluded)
    b->setText(closed);
    b->setToolTip("Closed end (the bound itself matches); click for an open end");
    QObject::connect(b, &QToolButton::toggled, b, [b, closed, open](bool on) {
        b->setText(on ? open : closed);
        b->setToolTip(on ? "Open end (the bound itself does not match); click to close it"
                         : "Closed end (the bound itself matches); click for an open end");
    });
    return b;
}

}  // namespace

IntervalEditor::IntervalEditor(core::Attr attr, const core::AttributeTable& table, QWidget* parent)
    : QWidget(parent), attr_(attr), table_(table) {
    const auto& info = table[attr];
    setAutoFillBackground(true);
    any_ = new QCheckBox("any");
    any_->setToolTip("The rule ignores this sensor (matches any value)");
    loBracket_ = bracketButton("[", "(");
    hiBracket_ = bracketButton("]", ")");
    lo_ = boundBox(info, table, attr);
    hi_ = boundBox(info, table, attr);
    lo_->setObjectName("lo");
    hi_->setObjectName("hi");
    auto* row = new QHBoxLayout(this);
    row->setContentsMargins(1, 0, 1, 0);
    row->setSpacing(2);
    row->addWidget(any_);
    row->addWidget(loBracket_);
    row->addWidget(lo_, 1);
    row->addWidget(hi_, 1);
    row->addWidget(hiBracket_);
    connect(any_, &QCheckBox::toggled, this, &IntervalEditor::updateEnabled);
    setFocusProxy(lo_);
    updateEnabled();
}

void IntervalEditor::setValue(const QVariantMap& v) {
    any_->setChecked(v.value("any").toBool());
    lo_->setValue(v.value("lo").toDouble());
    hi_->setValue(v.value("hi").toDouble());
    loBracket_->setChecked(v.value("loOpen").toBool());
    hiBracket_->setChecked(v.value("hiOpen").toBool());
    updateEnabled();
}

QVariantMap IntervalEditor::value() const {
    return {{"any", any_->isChecked()},
            {"lo", table_.snap(attr_, lo_->value())},
            {"hi", table_.snap(attr_, hi_->value())},
            {"loOpen", loBracket_->isChecked()},
            {"hiOpen", hiBracket_->isChecked()}};
}

void IntervalEditor::updateEnabled() {
    const bool on = !any_->isChecked();
    for (QWidget* w : {static_cast<QWidget*>(lo_), static_cast<QWidget*>(hi_),
                       static_cast<QWidget*>(loBracket_), static_cast<QWidget*>(hiBracket_)})
        w->setEnabled(on);
}

}  // namespace samuel::editor
