#include "shortcutsdialog.h"

#include <QAction>
#include <QDialogButtonBox>
#include <QHeaderView>
#include <QMap>
#include <QTableWidget>
#include <QVBoxLayout>

namespace fd {

ShortcutsDialog::ShortcutsDialog(QWidget* window) : QDialog(window), table_(new QTableWidget(this)) {
    setWindowTitle(tr("Keyboard Shortcuts"));
    setObjectName("shortcutsDialog");
    QList<QAction*> actions = window->findChildren<QAction*>();
    for (QWidget* w : window->findChildren<QWidget*>())
        for (QAction* a : w->actions())
            if (!actions.contains(a)) actions << a;
    QMap<QString, QString> rows;  // sorted by command
    for (QAction* a : actions) {
        if (a->shortcuts().isEmpty()) continue;
        QStringList keys;
        for (const QKeySequence& k : a->shortcuts()) keys << k.toString(QKeySequence::NativeText);
        rows.insert(a->text().remove('&').remove(QString::fromUtf8("\u2026")), keys.join(tr(" or ")));
    }
    const QString gestures[][2] = {{tr("Rotate a robot"), tr("Ctrl+wheel over it, or drag its round handle")},
                                   {tr("Free placement (no grid snap)"), tr("Shift while placing or dragging")},
                                   {tr("Zoom the canvas"), tr("Wheel")},
                                   {tr("Pan the canvas"), tr("Middle-button drag")},
                                   {tr("Cancel a gesture, clear the selection"), tr("Esc")},
                                   {tr("Context menu of a robot, edge or the canvas"), tr("Right click")}};
    table_->setColumnCount(2);
    table_->setHorizontalHeaderLabels({tr("Command"), tr("Keys")});
    table_->setRowCount(static_cast<int>(rows.size() + std::size(gestures)));
    int row = 0;
    for (auto it = rows.cbegin(); it != rows.cend(); ++it, ++row) {
        table_->setItem(row, 0, new QTableWidgetItem(it.key()));
        table_->setItem(row, 1, new QTableWidgetItem(it.value()));
    }
    for (const auto& g : gestures) {
        table_->setItem(row, 0, new QTableWidgetItem(g[0]));
        table_->setItem(row++, 1, new QTableWidgetItem(g[1]));
    }
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setToolTip(tr("Keys of the window's commands; they also work while a parameter field has focus "
                          "(keys with Ctrl, Alt or Meta)."));
    auto* lay = new QVBoxLayout(this);
    lay->addWidget(table_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    lay->addWidget(buttons);
    resize(520, 560);
}

}  // namespace fd
