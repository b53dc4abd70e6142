#pragma once
// The document of the designer: it owns the scenario (core data), the file
// name, the modified state and the undo stack. Every change goes through a
// QUndoCommand from ui/commands/; views never own truth, they listen to
// changed(what) and mirror scenario() (syncWithModel()).

#include "formation/scenario.h"

#include <QList>
#include <QObject>
#include <QPointF>
#include <QString>

#include <optional>

class QUndoStack;

namespace fd {

/// Controller/avoidance/horizon parameters editable from the parameter panel.
/// Each but Steps is a formation::ParameterSpec (Document::spec): its range,
/// symbol and tooltip come from the law unit (formation/laws.h).
enum class Param { Kappa, K, VBar, Step, KappaPhi, Radius, Steps, RotationDivisions };

class Document : public QObject {
    Q_OBJECT
public:
    /// What a change touched; listeners redraw only what they need.
    enum What : unsigned {
        RobotPoses = 0x01,  ///< positions / headings (count unchanged)
        RobotSet = 0x02,  ///< robots added or removed (indices shifted)
        Formation = 0x04,  ///< desired positions p_i
        Edges = 0x08,  ///< communication graph
        Parameters = 0x10,  ///< controller, avoidance, horizon, law
        LeaderVelocity = 0x20,  ///< d_1(t) expressions
        Name = 0x40,
        Everything = 0xff
    };
    Q_DECLARE_FLAGS(Changes, What)

    explicit Document(QObject* parent = nullptr);
    ~Document() override;

    const formation::Scenario& scenario() const { return scenario_; }
    QUndoStack* undoStack() const { return undoStack_; }
    QString fileName() const { return fileName_; }
    /// File name for the title bar: the file's, else the untitled name given to reset() (an example's
    /// copy, a worst start), else "untitled.json". Save As offers it.
    QString displayName() const;
    bool isModified() const;

    /// Replaces everything (new document / opened file); clears undo history. Without a file name,
    /// `untitledName` names the untitled document (displayName()).
    void reset(const formation::Scenario& scenario, const QString& fileName = {}, const QString& untitledName = {});
    /// Opens a scenario file. On error returns false, sets *error to the
    /// core's message and leaves the document untouched. `asCopy`: an untitled
    /// copy named NAME-copy.json (an example: Save asks for a file, never writes the example).
    bool load(const QString& path, QString* error, QStringList* warnings = nullptr, bool asCopy = false);
    /// Writes scenario format v1 through QSaveFile; marks the stack clean.
    bool save(const QString& path, QString* error);

    // ---- High-level edits: each pushes exactly one undoable command. ----
    /// Adds a robot at model position `pos` (metres); its target p_i is placed
    /// so its ghost sits where the robot is. Returns the new 0-based index.
    int addRobot(QPointF pos, double theta = 0.0);
    /// Removes robots and edges in one step (edges touching removed robots go too).
    void removeItems(const QList<int>& robots, const QList<int>& edges);
    /// Moves robots to new positions. Calls with the same `dragId` merge
    /// into one undo step (one mouse drag = one step).
    void moveRobots(const QList<int>& robots, const QList<QPointF>& positions, int dragId = -1);
    /// Sets robot i's heading (radians); same-`dragId` calls merge.
    void rotateRobot(int robot, double theta, int dragId = -1);
    /// Moves desired positions p_i; same-`dragId` calls merge.
    void moveTargets(const QList<int>& robots, const QList<QPointF>& targets, int dragId = -1);
    /// Adds edge j -> i (robot i observes robot j). Refuses self-loops and
    /// duplicates: returns false with the reason in *why.
    bool connectRobots(int from, int to, QString* why = nullptr);
    /// Adds several edges j -> i as one undo step named `text` (a suggestion applied). Refuses the whole
    /// list (false, *why) when one is a self-loop, goes into the leader, exists or repeats; empty: false.
    bool addEdges(const std::vector<formation::Edge>& edges, const QString& text, QString* why = nullptr);
    void disconnectEdges(const QList<int>& edges);
    /// Robot i becomes robot 1 (numbers 1 and i swap) in one undo step; returns how many edges into it
    /// were dropped (the leader observes no robot).
    int setLeader(int robot);
    /// Edge j -> i becomes i -> j in one undo step; refused (false, *why) as connectRobots refuses i -> j.
    bool reverseEdge(int edge, QString* why = nullptr);
    /// Why connectRobots would refuse j -> i among `edges` (formation::rules::edgeKind, worded for the
    /// designer); empty when it would add it.
    QString edgeRefusal(const std::vector<formation::Edge>& edges, int from, int to) const;
    void setParameter(Param p, double value);
    /// axis 0 = d_11(t), 1 = d_12(t). The text must already be valid.
    void setExpression(int axis, const QString& text);
    /// Declares leader_velocity.bound (nullopt clears it). Refused (false, *why: one line naming the
    /// field) when it is negative or not finite, or a sample of d_1 exceeds it.
    bool setVelocityBound(std::optional<double> bound, QString* why = nullptr);
    void setLaw(formation::Law law);
    void setAvoidance(bool enabled);
    void setName(const QString& name);
    /// p_i := x_i - x_1 for every robot (the leader's target becomes the origin).
    void formationFromCurrentPositions();

    /// A fresh id for a drag gesture (see moveRobots).
    static int newDragId();

    /// The core's description of p (nullptr for Steps, the integer horizon).
    static const formation::ParameterSpec* spec(Param p);
    /// The Param of a spec (by its key); nullopt for a parameter the designer has no Param for.
    static std::optional<Param> param(const formation::ParameterSpec& spec);
    static double parameter(const formation::Scenario& s, Param p);
    static void setParameter(formation::Scenario& s, Param p, double value);

    // ---- Used by the commands only. ----
    formation::Scenario& mutableScenario() { return scenario_; }
    void notify(Changes what) { emit changed(what); }

signals:
    void changed(fd::Document::Changes what);
    void fileNameChanged(const QString& fileName);
    void modifiedChanged(bool modified);
    /// Emitted after reset()/load(): everything was replaced.
    void replaced();

private:
    formation::Scenario scenario_;
    QString fileName_;
    QString untitledName_;
    QUndoStack* undoStack_;
};

/// An empty scenario (no robots) with the paper's default parameters.
formation::Scenario emptyScenario();

}  // namespace fd

Q_DECLARE_OPERATORS_FOR_FLAGS(fd::Document::Changes)
