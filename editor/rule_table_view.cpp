// The rule table view: the table, its row actions and the read-only banner.
#include "editor/rule_table_view.h"

#include <QAction>
#include <QHeaderView>
#include <QLabel>
#include <QTableView>
#include <QToolBar>
#include <QVBoxLayout>

#include "editor/rule_set_document.h"
#include "editor/rule_table_delegate.h"
#include "editor/rule_table_model.h"

namespace samuel::editor {

RuleTableView::RuleTableView(RuleSetDocument* doc, QWidget* parent)
    : QWidget(parent), doc_(doc), model_(new RuleTableModel(doc, this)) {
    table_ = new QTableView;
    table_->setObjectName("ruleTable");
    table_->setModel(model_);
    table_->setItemDelegate(new RuleTableDelegate(table_));
    table_->setSelectionBehavior(QAbstractItemView::SelectItems);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                            QAbstractItemView::AnyKeyPressed);
    table_->setDragDropMode(QAbstractItemView::InternalMove);
    table_->setDragEnabled(true);
    table_->setDropIndicatorShown(true);
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setAlternatingRowColors(true);
    table_->setToolTip(
        "Double-click or F2 edits a cell; an empty sensor cell matches any value. "
        "Drag a row to reorder.");

    banner_ = new QLabel;
    banner_->setWordWrap(true);
    banner_->setStyleSheet("QLabel { background: #fff3cd; color: #664d03; padding: 4px; }");

    auto add = [this](const QString& text, const QKeySequence& key, const QString& tip) {
        auto* a = new QAction(text, this);
        a->setShortcut(key);
        a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
        a->setToolTip(tip);
        addAction(a);
        return a;
    };
    add_ = add("Add rule", QKeySequence(Qt::CTRL | Qt::Key_Return),
               "Add a rule below the selected one (matches everything until you refine it)");
    duplicate_ =
        add("Duplicate", QKeySequence(Qt::CTRL | Qt::Key_D), "Duplicate the selected rule");
    delete_ = add("Delete", QKeySequence(Qt::CTRL | Qt::Key_Delete), "Delete the selected rule");
    up_ = add("Move up", QKeySequence(Qt::ALT | Qt::Key_Up), "Move the selected rule up");
    down_ = add("Move down", QKeySequence(Qt::ALT | Qt::Key_Down), "Move the selected rule down");
    connect(add_, &QAction::triggered, this, [this] {
        runAndSelect(model_->addRule(currentRow() < 0 ? model_->rowCount() : currentRow() + 1));
    });
    connect(duplicate_, &QAction::triggered, this,
            [this] { runAndSelect(model_->duplicateRule(currentRow())); });
    connect(delete_, &QAction::triggered, this, [this] {
        const int row = currentRow();
        if (model_->deleteRule(row)) runAndSelect(std::min(row, model_->rowCount() - 1));
    });
    connect(up_, &QAction::triggered, this, [this] {
        const int row = currentRow();
        if (row > 0 && model_->moveRule(row, row - 1)) runAndSelect(row - 1);
    });
    connect(down_, &QAction::triggered, this, [this] {
        const int row = currentRow();
        if (row >= 0 && row + 1 < model_->rowCount() && model_->moveRule(row, row + 1))
            runAndSelect(row + 1);
    });

    auto* bar = new QToolBar;
    bar->setToolButtonStyle(Qt::ToolButtonTextOnly);
    bar->addActions(rowActions());
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(bar);
    layout->addWidget(banner_);
    layout->addWidget(table_, 1);
    connect(doc_, &RuleSetDocument::reparsed, this, &RuleTableView::updateState);
    connect(table_->selectionModel(), &QItemSelectionModel::currentChanged, this,
            &RuleTableView::updateState);
    connect(model_, &QAbstractItemModel::modelReset, this, [this] {
        // A reset replaces the selection model's contents, not the object.
        updateState();
    });
    updateState();
}

QList<QAction*> RuleTableView::rowActions() const {
    return {add_, duplicate_, delete_, up_, down_};
}

int RuleTableView::currentRow() const {
    const QModelIndex i = table_->currentIndex();
    return i.isValid() ? i.row() : -1;
}

void RuleTableView::selectRow(int row) {
    if (row < 0 || row >= model_->rowCount()) return;
    const int col = std::max(0, table_->currentIndex().column());
    table_->setCurrentIndex(model_->index(row, col));
    table_->scrollTo(model_->index(row, col));
}

void RuleTableView::runAndSelect(int row) {
    selectRow(row);
    updateState();
}

void RuleTableView::updateState() {
    const bool ok = doc_->errorCount() == 0;
    banner_->setVisible(!ok);
    if (!ok)
        banner_->setText(QString("The text has %1 error(s): the table is read-only until they "
                                 "are fixed (see the problems under the text).")
                             .arg(doc_->errorCount()));
    const int row = currentRow();
    const int n = model_->rowCount();
    add_->setEnabled(ok);
    duplicate_->setEnabled(ok && row >= 0);
    delete_->setEnabled(ok && row >= 0);
    up_->setEnabled(ok && row > 0);
    down_->setEnabled(ok && row >= 0 && row + 1 < n);
}

}  // namespace samuel::editor
