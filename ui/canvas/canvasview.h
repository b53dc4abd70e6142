#pragma once
// The canvas: zoom (wheel, around the cursor), pan (middle button or the
// scroll bars), fit to the design, a metric grid with labels, and dispatch of
// mouse events to the current Tool. Ctrl+wheel over a robot rotates it.

#include <QElapsedTimer>
#include <QGraphicsView>
#include <QList>

#include <functional>

class QAction;

namespace fd::canvas {

class FormationScene;
class RobotItem;
class Tool;

class CanvasView : public QGraphicsView {
    Q_OBJECT
public:
    explicit CanvasView(FormationScene* scene, QWidget* parent = nullptr);
    FormationScene* formationScene() const { return scene_; }

    void setTool(Tool* tool);
    Tool* tool() const { return tool_; }

    /// Grid snapping for new and dragged items, in centimetres (0 = off).
    double snapStep() const { return snap_ ? 5.0 : 0.0; }
    void setSnapEnabled(bool on) { snap_ = on; }
    bool snapEnabled() const { return snap_; }

    double zoom() const;  ///< view pixels per scene unit
    /// The grid step shown at this zoom, in metres.
    double gridStepMetres() const;
    /// The scale bar's label: "1 m grid", "2 m grid", "50 cm grid" (metres from 1 m up).
    QString scaleBarText() const;
    /// The topmost robot under a viewport position, or nullptr.
    RobotItem* robotAt(QPoint viewportPos) const;
    /// Shows a message in the status bar (through the signal below).
    void message(const QString& text, int timeoutMs = 4000) { emit statusMessage(text, timeoutMs); }
    /// Window actions the context menu offers too (its enabled ones, below a separator), e.g. suggestions.
    void addContextAction(QAction* action) { contextActions_.push_back(action); }
    const QList<QAction*>& contextActions() const { return contextActions_; }
    /// What Fit to View frames (scene coordinates): by default the design (robots and targets);
    /// the simulation docks add the simulated trajectories.
    void setFitContent(std::function<QRectF()> content) { fitContent_ = std::move(content); }

public slots:
    void zoomIn();
    void zoomOut();
    void zoomBy(double factor);
    /// Fit to View (F, Ctrl+0): the fit content with a small margin.
    void fitDesign();

signals:
    void statusMessage(const QString& text, int timeoutMs);
    void cursorMoved(QPointF modelPos);
    void zoomChanged(double pixelsPerMetre);
    /// The context menu's "Connect from robot i": the next click on a robot adds i -> that robot.
    void connectFromRequested(int robot);

protected:
    void mousePressEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    void wheelEvent(QWheelEvent* e) override;
    void keyPressEvent(QKeyEvent* e) override;
    void contextMenuEvent(QContextMenuEvent* e) override;
    void drawBackground(QPainter* p, const QRectF& rect) override;
    void drawForeground(QPainter* p, const QRectF& rect) override;
    void scrollContentsBy(int dx, int dy) override;

private:
    FormationScene* scene_;
    Tool* tool_ = nullptr;
    std::function<QRectF()> fitContent_;
    bool snap_ = true;
    bool panning_ = false;
    QPoint panLast_;
    int wheelRobot_ = -1;
    int wheelDragId_ = -1;
    QElapsedTimer wheelTimer_;
    QList<QAction*> contextActions_;
    bool emptyHint_ = true;  ///< the empty design's hint is drawn (drawForeground)
};

}  // namespace fd::canvas
