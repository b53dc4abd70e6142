#include "docklayout.h"

#include <QDockWidget>
#include <QLayout>
#include <QMainWindow>

#include <algorithm>

namespace fd {

namespace {

QDockWidget* dock(QMainWindow* w, const char* name) { return w->findChild<QDockWidget*>(QString::fromLatin1(name)); }

/// Puts the present docks of `names` in `area`, the first as the area's one dock, the others as its tabs.
QList<QDockWidget*> tabbed(QMainWindow* w, Qt::DockWidgetArea area, std::initializer_list<const char*> names) {
    QList<QDockWidget*> out;
    for (const char* name : names)
        if (QDockWidget* d = dock(w, name)) {
            d->setFloating(false);
            w->addDockWidget(area, d);
            if (!out.isEmpty()) w->tabifyDockWidget(out.front(), d);
            out.push_back(d);
        }
    return out;
}

}  // namespace

QString layoutKey(DockLayout layout) { return layout == DockLayout::Design ? "design" : "analysis"; }

void arrangeDocks(QMainWindow* w, DockLayout layout) {
    const QLayout::SizeConstraint constraint = w->layout()->sizeConstraint();
    w->layout()->setSizeConstraint(QLayout::SetNoConstraint);
    // Analysis: the Checks become a tab beside the Parameters, so that the two plots side by side still
    // fit a 1280 px wide screen (their minimum widths are 349 and 449 px).
    const QList<QDockWidget*> right =
        layout == DockLayout::Design
            ? tabbed(w, Qt::RightDockWidgetArea, {"parametersDock", "undoHistoryDock", "edgeSuggestionsDock"})
            : tabbed(w, Qt::RightDockWidgetArea,
                     {"parametersDock", "checksDock", "undoHistoryDock", "edgeSuggestionsDock"});
    const QList<QDockWidget*> left =
        layout == DockLayout::Design ? tabbed(w, Qt::LeftDockWidgetArea, {"checksDock"}) : QList<QDockWidget*>();
    QList<QDockWidget*> bottom;
    QDockWidget* inputs = dock(w, "inputsPlotDock");
    QDockWidget* analysis = dock(w, "analysisPlotsDock");
    if (layout == DockLayout::Design) {
        bottom = tabbed(w, Qt::BottomDockWidgetArea, {"analysisPlotsDock", "inputsPlotDock", "designDock"});
    } else {  // the Inputs plot on the left, the Analysis plots (the Design dock a tab behind) on the right
        bottom = tabbed(w, Qt::BottomDockWidgetArea, {"inputsPlotDock"});
        if (analysis) {
            analysis->setFloating(false);
            if (inputs)
                w->splitDockWidget(inputs, analysis, Qt::Horizontal);
            else
                w->addDockWidget(Qt::BottomDockWidgetArea, analysis);
            bottom.push_back(analysis);
        }
        if (QDockWidget* design = dock(w, "designDock")) {
            design->setFloating(false);
            if (analysis)
                w->tabifyDockWidget(analysis, design);
            else
                w->addDockWidget(Qt::BottomDockWidgetArea, design);
            bottom.push_back(design);
        }
    }
    for (QDockWidget* d : left + right + bottom)
        if (d->objectName() != "edgeSuggestionsDock") d->show();
    if (!right.isEmpty()) right.front()->raise();
    if (analysis) analysis->raise();
    w->layout()->setSizeConstraint(constraint);
    sizeDocks(w, layout);
}

void sizeDocks(QMainWindow* w, DockLayout layout) {
    QDockWidget* left = dock(w, "checksDock");
    QDockWidget* right = dock(w, "parametersDock");
    QDockWidget* inputs = dock(w, "inputsPlotDock");
    QDockWidget* analysis = dock(w, "analysisPlotsDock");
    const int width = w->width(), height = w->height();
    if (left) w->resizeDocks({left}, {std::clamp(width / 5, 300, 360)}, Qt::Horizontal);
    if (right) w->resizeDocks({right}, {std::clamp(width / 5, 300, 380)}, Qt::Horizontal);
    if (analysis) {
        const double share = layout == DockLayout::Design ? 0.3 : 0.5;
        w->resizeDocks({analysis}, {static_cast<int>(share * height)}, Qt::Vertical);
        if (layout == DockLayout::Analysis && inputs) {
            const int row = width - (left ? left->width() : 0) - (right ? right->width() : 0);
            w->resizeDocks({inputs, analysis}, {row / 2, row / 2}, Qt::Horizontal);
        }
    }
}

QRect fitToScreen(QRect wanted, const QRect& available, const QMargins& frame) {
    const QRect room = available.marginsRemoved(frame);
    if (room.isEmpty()) return wanted;
    wanted.setSize(wanted.size().boundedTo(room.size()));
    if (wanted.right() > room.right()) wanted.moveRight(room.right());
    if (wanted.bottom() > room.bottom()) wanted.moveBottom(room.bottom());
    if (wanted.left() < room.left()) wanted.moveLeft(room.left());
    if (wanted.top() < room.top()) wanted.moveTop(room.top());
    return wanted;
}

}  // namespace fd
