#pragma once
// Canvas tools (Select, Add robot, Connect): each one a class that receives
// the view's mouse events first; returning false lets QGraphicsView handle
// the event (selection clicks, rubber band).

#include <QCursor>
#include <QList>
#include <QObject>
#include <QPointF>

class QMouseEvent;
class QGraphicsLineItem;

namespace fd::canvas {

class CanvasView;
class FormationScene;
class RobotItem;

class Tool : public QObject {
    Q_OBJECT
public:
    explicit Tool(CanvasView* view, QObject* parent = nullptr) : QObject(parent), view_(view) {}
    virtual QString hint() const = 0;
    virtual QCursor cursor() const { return Qt::ArrowCursor; }
    virtual bool usesRubberBand() const { return false; }
    virtual bool mousePress(QMouseEvent*) { return false; }
    virtual bool mouseMove(QMouseEvent*) { return false; }
    virtual bool mouseRelease(QMouseEvent*) { return false; }
    virtual void activate() {}
    virtual void deactivate() { cancel(); }
    virtual void cancel() {}

protected:
    FormationScene* scene() const;
    CanvasView* view_;
};

/// Select, move (drag; one drag = one undo step), rotate (handle), rubber band.
class SelectTool : public Tool {
    Q_OBJECT
public:
    using Tool::Tool;
    QString hint() const override;
    bool usesRubberBand() const override { return true; }
    bool mousePress(QMouseEvent* e) override;
    bool mouseMove(QMouseEvent* e) override;
    bool mouseRelease(QMouseEvent* e) override;
    void cancel() override { mode_ = Mode::Idle; }

private:
    enum class Mode { Idle, MoveRobots, MoveTargets, Rotate };
    Mode mode_ = Mode::Idle;
    QPointF pressScene_;
    QPoint pressView_;
    bool started_ = false;
    QList<int> ids_;
    QList<QPointF> startScene_;  ///< scene positions of the dragged items at press
    int grabbed_ = 0;  ///< index into ids_ of the item under the cursor
    int dragId_ = -1;
};

/// Click on empty canvas to add a robot (snapped to the grid); keep the
/// button down and drag to aim its heading.
class AddRobotTool : public Tool {
    Q_OBJECT
public:
    using Tool::Tool;
    QString hint() const override;
    QCursor cursor() const override { return Qt::CrossCursor; }
    bool mousePress(QMouseEvent* e) override;
    bool mouseMove(QMouseEvent* e) override;
    bool mouseRelease(QMouseEvent* e) override;
    void cancel() override { robot_ = -1; }

private:
    int robot_ = -1;
    QPoint pressView_;
    int dragId_ = -1;
};

/// Drag from robot j onto robot i to add the edge j -> i (i observes j).
class ConnectTool : public Tool {
    Q_OBJECT
public:
    using Tool::Tool;
    QString hint() const override;
    QCursor cursor() const override { return Qt::PointingHandCursor; }
    bool mousePress(QMouseEvent* e) override;
    bool mouseMove(QMouseEvent* e) override;
    bool mouseRelease(QMouseEvent* e) override;
    void cancel() override;
    /// Starts an edge from robot `from` without a drag: the next click on a robot ends it.
    void startFrom(int from);

private:
    void setCandidate(RobotItem* r);
    int from_ = -1;
    bool clickMode_ = false;  ///< started by startFrom(): the press is the end, not a new start
    QGraphicsLineItem* line_ = nullptr;
    RobotItem* candidate_ = nullptr;
};

}  // namespace fd::canvas
