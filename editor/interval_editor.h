#pragma once
/// An interval on one attribute's grid: "any value", or a lower and an upper bound with each
/// end open or closed. The attribute table gives the range and the step; a cyclic attribute
/// (bearing) may wrap, lower above upper.

#include <QVariantMap>
#include <QWidget>

#include "core/rules/attributes.h"

class QCheckBox;
class QDoubleSpinBox;
class QToolButton;

namespace samuel::editor {

/// The table view's editor of a sensor cell. GUI thread only.
class IntervalEditor : public QWidget {
    Q_OBJECT
public:
    IntervalEditor(core::Attr attr, const core::AttributeTable& table, QWidget* parent = nullptr);

    /// The value in RuleTableModel's edit-role form ("any", "lo", "hi", "loOpen", "hiOpen").
    void setValue(const QVariantMap& v);
    QVariantMap value() const;

private:
    void updateEnabled();

    core::Attr attr_;
    const core::AttributeTable& table_;
    QCheckBox* any_;
    QToolButton* loBracket_;
    QDoubleSpinBox* lo_;
    QDoubleSpinBox* hi_;
    QToolButton* hiBracket_;
};

}  // namespace samuel::editor
