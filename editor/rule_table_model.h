#pragma once
/// The table view's model of a rule-set document: one row per rule, a column per sensor (its
/// interval, empty when the rule ignores it), one per action, and the statistics read-only.
/// Every edit is a text replacement on the document, so it shares the text view's undo stack.

#include <QAbstractTableModel>

#include "core/rules/attributes.h"

namespace samuel::core {
struct Condition;
struct Rule;
}  // namespace samuel::core

namespace samuel::editor {

class RuleSetDocument;

/// Editable model over a RuleSetDocument. GUI thread only.
class RuleTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    /// Columns: 0 the rule's number, then the sensors in attribute order, the actions, and the
    /// read-only statistics.
    static constexpr int kFirstAttr = 1;
    static constexpr int kFirstAct = kFirstAttr + int(core::kAttrCount);
    static constexpr int kStrength = kFirstAct + int(core::kActCount);
    static constexpr int kFires = kStrength + 1;
    static constexpr int kOrigin = kFires + 1;
    static constexpr int kColumnCount = kOrigin + 1;
    /// Edit role values of a sensor cell: a QVariantMap with "any" (bool), "lo", "hi" (numbers
    /// on the attribute's grid) and "loOpen", "hiOpen" (bool). An action cell: a number, or
    /// an invalid QVariant when the rule does not set it.
    static constexpr int kIntervalRole = Qt::UserRole + 1;

    explicit RuleTableModel(RuleSetDocument* doc, QObject* parent = nullptr);

    /// The attribute table whose ranges and grids the cells use (core's, one source).
    const core::AttributeTable& table() const;
    /// The attribute of a sensor column, or -1.
    static int attrOfColumn(int column);

    /// Row operations, each one undoable step on the document. Return the new row, or -1.
    int addRule(int row);
    int duplicateRule(int row);
    bool deleteRule(int row);
    bool moveRule(int from, int to);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role) override;
    QVariant headerData(int section, Qt::Orientation o, int role) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    Qt::DropActions supportedDropActions() const override;
    QStringList mimeTypes() const override;
    QMimeData* mimeData(const QModelIndexList& indexes) const override;
    bool dropMimeData(const QMimeData* data, Qt::DropAction action, int row, int column,
                      const QModelIndex& parent) override;

    /// The condition a sensor cell's edit value describes, snapped to the grid; false (with the
    /// reason) when it is not a condition. `any` comes back true for "matches anything".
    static bool conditionFromValue(const QVariant& v, core::Attr attr,
                                   const core::AttributeTable& t, core::Condition& out, bool& any,
                                   QString* why = nullptr);

private:
    void onReparsed();

    RuleSetDocument* doc_;
    int rows_ = 0;
};

}  // namespace samuel::editor
