// The rule table: rules as rows, sensor intervals and actions as editable cells.
#include "editor/rule_table_model.h"

#include <QColor>
#include <QIODevice>
#include <QMimeData>
#include <cmath>

#include "core/rules/rule_text.h"
#include "editor/rule_set_document.h"

namespace samuel::editor {

namespace {

constexpr const char* kRowMime = "application/x-samuel-rule-row";

QString qs(std::string_view s) {
    return QString::fromUtf8(s.data(), qsizetype(s.size()));
}

/// "< 24", "in [10, 24)", "= 0": the condition as the rules write it, without the sensor.
QString compact(const core::Condition& c, const core::AttributeTable& t) {
    const std::string full = core::printCondition(c, t);
    return QString::fromStdString(full.substr(t[c.attr].name.size() + 1));
}

}  // namespace

RuleTableModel::RuleTableModel(RuleSetDocument* doc, QObject* parent)
    : QAbstractTableModel(parent), doc_(doc), rows_(doc->ruleCount()) {
    connect(doc_, &RuleSetDocument::reparsed, this, &RuleTableModel::onReparsed);
}

const core::AttributeTable& RuleTableModel::table() const {
    return core::defaultAttributes();
}

int RuleTableModel::attrOfColumn(int column) {
    return column >= kFirstAttr && column < kFirstAct ? column - kFirstAttr : -1;
}

void RuleTableModel::onReparsed() {
    // The text is the truth: same number of rules, the cells changed; otherwise the rows did.
    if (doc_->ruleCount() == rows_) {
        if (rows_ > 0) emit dataChanged(index(0, 0), index(rows_ - 1, kColumnCount - 1));
        emit headerDataChanged(Qt::Vertical, 0, std::max(0, rows_ - 1));
        return;
    }
    beginResetModel();
    rows_ = doc_->ruleCount();
    endResetModel();
}

int RuleTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : rows_;
}

int RuleTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : kColumnCount;
}

QVariant RuleTableModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= rows_) return {};
    const core::Rule& r = doc_->ruleSet().rules[std::size_t(index.row())];
    const int col = index.column();
    const core::AttributeTable& t = table();
    if (const int a = attrOfColumn(col); a >= 0) {
        const core::Condition* c = r.find(core::Attr(a));
        if (role == Qt::DisplayRole) return c ? compact(*c, t) : QString();
        if (role == Qt::EditRole || role == kIntervalRole) {
            const auto& info = t.attrs[std::size_t(a)];
            QVariantMap m{{"any", c == nullptr},
                          {"lo", c ? c->lo : info.min},
                          {"hi", c ? c->hi : info.max},
                          {"loOpen", c && c->loOpen},
                          {"hiOpen", c && c->hiOpen}};
            return m;
        }
        if (role == Qt::ToolTipRole)
            return c ? QString::fromStdString(core::printCondition(*c, t))
                     : QString("%1: any value").arg(qs(t.attrs[std::size_t(a)].name));
        return {};
    }
    if (col >= kFirstAct && col < kStrength) {
        const auto act = core::Act(col - kFirstAct);
        if (role == Qt::DisplayRole)
            return r.setsAction(act)
                       ? QString::fromStdString(core::formatNumber(r.actionValue(act)))
                       : QString();
        if (role == Qt::EditRole)
            return r.setsAction(act) ? QVariant(r.actionValue(act)) : QVariant();
        return {};
    }
    if (role == Qt::ForegroundRole && col >= kStrength) return QColor(0x55, 0x55, 0x55);
    if (role == Qt::TextAlignmentRole && col != kOrigin)
        return int(Qt::AlignRight | Qt::AlignVCenter);
    if (role != Qt::DisplayRole) return {};
    switch (col) {
        case 0:
            return index.row() + 1;
        case kStrength:
            return QString::number(r.meanStrength(), 'f', 3);
        case kFires:
            return r.fires;
        case kOrigin: {
            // The protection word the text writes before IF, so the table shows it too.
            const QString word = QString::fromLatin1(core::fixedWord(r.fixed));
            return QString("%1, gen. %2%3")
                .arg(QString::fromStdString(r.op))
                .arg(r.born)
                .arg(word.isEmpty() ? QString() : " · " + word);
        }
        default:
            return {};
    }
}

bool RuleTableModel::conditionFromValue(const QVariant& v, core::Attr attr,
                                        const core::AttributeTable& t, core::Condition& out,
                                        bool& any, QString* why) {
    const QVariantMap m = v.toMap();
    if (!m.contains("lo") || !m.contains("hi")) {
        if (why) *why = "not an interval";
        return false;
    }
    any = m.value("any").toBool();
    const auto& info = t[attr];
    out.attr = attr;
    out.lo = t.snap(attr, m.value("lo").toDouble());
    out.hi = t.snap(attr, m.value("hi").toDouble());
    out.loOpen = m.value("loOpen").toBool();
    out.hiOpen = m.value("hiOpen").toBool();
    if (!std::isfinite(out.lo) || !std::isfinite(out.hi)) {
        if (why) *why = "a bound is not a number";
        return false;
    }
    if (out.lo > out.hi && !info.cyclic) {
        if (why) *why = QString("%1: the lower bound is above the upper").arg(qs(info.name));
        return false;
    }
    if (out.lo == out.hi && (out.loOpen || out.hiOpen)) {
        if (why) *why = QString("%1: the interval is empty").arg(qs(info.name));
        return false;
    }
    if (out.isFull(t)) any = true;
    return true;
}

bool RuleTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    if (!index.isValid() || role != Qt::EditRole || !(flags(index) & Qt::ItemIsEditable))
        return false;
    core::Rule r = doc_->ruleSet().rules[std::size_t(index.row())];
    const int col = index.column();
    const QString rowName = QString("rule %1").arg(index.row() + 1);
    if (const int a = attrOfColumn(col); a >= 0) {
        core::Condition c;
        bool any = false;
        if (!conditionFromValue(value, core::Attr(a), table(), c, any)) return false;
        if (any)
            r.removeCondition(core::Attr(a));
        else
            r.setCondition(c);
        if (r == doc_->ruleSet().rules[std::size_t(index.row())]) return true;
        return doc_->replaceRule(
            index.row(), r,
            tr("Edit %1 of %2").arg(qs(table().attrs[std::size_t(a)].name), rowName));
    }
    const auto act = std::size_t(col - kFirstAct);
    const bool unset = !value.isValid() || value.toString().trimmed().isEmpty();
    if (unset) {
        // A rule must set at least one action.
        if (!r.sets[1 - act]) return false;
        r.sets[act] = false;
        r.value[act] = 0;
    } else {
        bool ok = false;
        const double v = value.toDouble(&ok);
        if (!ok || !std::isfinite(v)) return false;
        r.sets[act] = true;
        r.value[act] = table().snap(core::Act(act), v);
    }
    if (r == doc_->ruleSet().rules[std::size_t(index.row())]) return true;
    return doc_->replaceRule(index.row(), r,
                             tr("Edit %1 of %2").arg(qs(table().acts[act].name), rowName));
}

QVariant RuleTableModel::headerData(int section, Qt::Orientation o, int role) const {
    if (o == Qt::Vertical) return role == Qt::DisplayRole ? QVariant(section + 1) : QVariant();
    const core::AttributeTable& t = table();
    if (role == Qt::ToolTipRole) {
        if (const int a = attrOfColumn(section); a >= 0) {
            const auto& i = t.attrs[std::size_t(a)];
            return QString("%1: %2 … %3 %4, step %5%6")
                .arg(qs(i.name))
                .arg(i.min)
                .arg(i.max)
                .arg(qs(i.unit))
                .arg(i.step)
                .arg(i.cyclic ? " (cyclic: an interval may wrap)" : "");
        }
        return {};
    }
    if (role != Qt::DisplayRole) return {};
    // Two lines ("forward" over "sonar") keep the sensor columns narrow; the tooltip has the name.
    if (const int a = attrOfColumn(section); a >= 0)
        return qs(t.attrs[std::size_t(a)].name).replace('_', '\n');
    if (section >= kFirstAct && section < kStrength)
        return "→ " + qs(t.acts[std::size_t(section - kFirstAct)].name);
    switch (section) {
        case 0:
            return "#";
        case kStrength:
            return "strength";
        case kFires:
            return "fires";
        case kOrigin:
            return "made by";
        default:
            return {};
    }
}

Qt::ItemFlags RuleTableModel::flags(const QModelIndex& index) const {
    if (!index.isValid()) return Qt::ItemIsDropEnabled;
    Qt::ItemFlags f = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
    // Editing needs every rule's place in the text: only while the text has no errors.
    if (doc_->errorCount() == 0) {
        f |= Qt::ItemIsDragEnabled;
        if (index.column() >= kFirstAttr && index.column() < kStrength) f |= Qt::ItemIsEditable;
    }
    return f;
}

int RuleTableModel::addRule(int row) {
    row = std::clamp(row, 0, rows_);
    core::Rule r;  // matches everything; drives straight on at full speed until refined
    r.sets = {true, true};
    r.value = {table().acts[0].max, 0};
    return doc_->insertRule(row, r, tr("Add rule %1").arg(row + 1)) ? row : -1;
}

int RuleTableModel::duplicateRule(int row) {
    if (row < 0 || row >= rows_) return -1;
    const core::Rule r = doc_->ruleSet().rules[std::size_t(row)];
    return doc_->insertRule(row + 1, r, tr("Duplicate rule %1").arg(row + 1)) ? row + 1 : -1;
}

bool RuleTableModel::deleteRule(int row) {
    return doc_->removeRule(row, tr("Delete rule %1").arg(row + 1));
}

bool RuleTableModel::moveRule(int from, int to) {
    return doc_->moveRule(from, to, tr("Move rule %1 to %2").arg(from + 1).arg(to + 1));
}

Qt::DropActions RuleTableModel::supportedDropActions() const {
    return Qt::MoveAction;
}

QStringList RuleTableModel::mimeTypes() const {
    return {kRowMime};
}

QMimeData* RuleTableModel::mimeData(const QModelIndexList& indexes) const {
    if (indexes.isEmpty()) return nullptr;
    auto* m = new QMimeData;
    m->setData(kRowMime, QByteArray::number(indexes.first().row()));
    return m;
}

bool RuleTableModel::dropMimeData(const QMimeData* data, Qt::DropAction action, int row, int column,
                                  const QModelIndex& parent) {
    (void)column;
    if (action != Qt::MoveAction || !data || !data->hasFormat(kRowMime)) return false;
    bool ok = false;
    const int from = data->data(kRowMime).toInt(&ok);
    if (!ok || from < 0 || from >= rows_) return false;
    int target = row >= 0 ? row : parent.isValid() ? parent.row() : rows_;
    const int to = std::clamp(target > from ? target - 1 : target, 0, rows_ - 1);
    moveRule(from, to);
    // The document has moved the rule already; answering "not dropped" keeps the view from
    // removing the source row a second time.
    return false;
}

}  // namespace samuel::editor
