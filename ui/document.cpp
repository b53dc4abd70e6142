#include "document.h"

#include "commands/addedges.h"
#include "commands/addrobot.h"
#include "commands/changeexpression.h"
#include "commands/changeparameter.h"
#include "commands/connectrobots.h"
#include "commands/disconnectrobots.h"
#include "commands/formationfrompositions.h"
#include "commands/moverobots.h"
#include "commands/movetargets.h"
#include "commands/removerobots.h"
#include "commands/renamescenario.h"
#include "commands/rotaterobot.h"
#include "commands/setavoidance.h"
#include "commands/setlaw.h"
#include "commands/setleader.h"
#include "commands/setvelocitybound.h"

#include "formation/analysis.h"
#include "formation/rules.h"
#include "formation/scenario_io.h"

#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QUndoStack>

#include <cmath>
#include <exception>
#include <iterator>
#include <string_view>

namespace fd {

using formation::Scenario;

Scenario emptyScenario() {
    Scenario s;  // the paper's defaults: kappa = 0.05, s = 0.05, v-bar = 0.15
    s.name = "Untitled";
    s.leaderVelocity = {"0.02", "0.03*sin(0.05*t)"};  // Fig. 7
    s.steps = 120;
    return s;
}

Document::Document(QObject* parent) : QObject(parent), scenario_(emptyScenario()), undoStack_(new QUndoStack(this)) {
    connect(undoStack_, &QUndoStack::cleanChanged, this, [this](bool clean) { emit modifiedChanged(!clean); });
}

Document::~Document() = default;

QString Document::displayName() const {
    if (!fileName_.isEmpty()) return QFileInfo(fileName_).fileName();
    return untitledName_.isEmpty() ? tr("untitled.json") : untitledName_;
}

bool Document::isModified() const { return !undoStack_->isClean(); }

void Document::reset(const Scenario& scenario, const QString& fileName, const QString& untitledName) {
    undoStack_->clear();
    scenario_ = scenario;
    fileName_ = fileName;
    untitledName_ = fileName.isEmpty() ? untitledName : QString();
    undoStack_->setClean();
    emit fileNameChanged(fileName_);
    emit changed(Everything);
    emit replaced();
    emit modifiedChanged(false);
}

bool Document::load(const QString& path, QString* error, QStringList* warnings, bool asCopy) {
    try {
        formation::LoadedScenario loaded = formation::loadScenarioFile(QFile::encodeName(path).toStdString());
        if (warnings)
            for (const auto& w : loaded.warnings) warnings->push_back(QString::fromStdString(w));
        if (asCopy)
            reset(loaded.scenario, QString(), QFileInfo(path).completeBaseName() + tr("-copy.json"));
        else
            reset(loaded.scenario, QFileInfo(path).absoluteFilePath());
        return true;
    } catch (const std::exception& e) {
        if (error) *error = QString::fromStdString(e.what());
        return false;
    }
}

bool Document::save(const QString& path, QString* error) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        if (error) *error = tr("%1: cannot write: %2").arg(path, file.errorString());
        return false;
    }
    const std::string json = formation::toJson(scenario_);
    // A short write (a full disk) is an error too: commit() alone does not see every one.
    if (file.write(json.data(), static_cast<qint64>(json.size())) != static_cast<qint64>(json.size())) {
        if (error) *error = tr("%1: cannot write: %2").arg(path, file.errorString());
        file.cancelWriting();
        return false;
    }
    // flush() first: Qt 6.4's commit() renames the file even when the buffered write fails (EFBIG).
    if (!file.flush() || !file.commit()) {
        if (error) *error = tr("%1: cannot write: %2").arg(path, file.errorString());
        file.cancelWriting();
        return false;
    }
    fileName_ = QFileInfo(path).absoluteFilePath();
    untitledName_.clear();
    undoStack_->setClean();
    emit fileNameChanged(fileName_);
    return true;
}

int Document::addRobot(QPointF pos, double theta) {
    const auto& r = scenario_.robots;
    formation::Vec2 target{0.0, 0.0};
    if (!r.empty() && !scenario_.formation.empty())
        target = {scenario_.formation.front().x + pos.x() - r.front().x,
                  scenario_.formation.front().y + pos.y() - r.front().y};
    undoStack_->push(new AddRobot(this, {pos.x(), pos.y(), theta}, target));
    return scenario_.robotCount() - 1;
}

void Document::removeItems(const QList<int>& robots, const QList<int>& edges) {
    if (robots.isEmpty() && edges.isEmpty()) return;
    if (robots.isEmpty())
        undoStack_->push(new DisconnectRobots(this, edges));
    else
        undoStack_->push(new RemoveRobots(this, robots, edges));
}

void Document::moveRobots(const QList<int>& robots, const QList<QPointF>& positions, int dragId) {
    if (robots.isEmpty()) return;
    QList<formation::Vec2> p;
    for (const QPointF& q : positions) p.push_back({q.x(), q.y()});
    undoStack_->push(new MoveRobots(this, robots, p, dragId));
}

void Document::rotateRobot(int robot, double theta, int dragId) {
    if (robot < 0 || robot >= scenario_.robotCount()) return;
    undoStack_->push(new RotateRobot(this, robot, theta, dragId));
}

void Document::moveTargets(const QList<int>& robots, const QList<QPointF>& targets, int dragId) {
    if (robots.isEmpty()) return;
    QList<formation::Vec2> p;
    for (const QPointF& q : targets) p.push_back({q.x(), q.y()});
    undoStack_->push(new MoveTargets(this, robots, p, dragId));
}

QString Document::edgeRefusal(const std::vector<formation::Edge>& edges, int from, int to) const {
    using formation::rules::EdgeKind;
    switch (formation::rules::edgeKind(edges, scenario_.robotCount(), from, to)) {
    case EdgeKind::Ok: return {};
    case EdgeKind::NoSuchRobot: return tr("No such robot.");
    case EdgeKind::SelfLoop:
        return tr("Refused: an edge from robot %1 to itself (self-loops are not allowed).").arg(from + 1);
    case EdgeKind::IntoLeader:
        return tr("Refused: an edge %1 \u2192 1 into the leader has no effect (the leader observes no robot; "
                  "it follows d\u2081(t)).")
            .arg(from + 1);
    case EdgeKind::Duplicate: return tr("Refused: edge %1 \u2192 %2 already exists.").arg(from + 1).arg(to + 1);
    }
    return {};
}

bool Document::connectRobots(int from, int to, QString* why) {
    const QString refusal = edgeRefusal(scenario_.edges, from, to);
    if (!refusal.isEmpty()) {
        if (why) *why = refusal;
        return false;
    }
    undoStack_->push(new ConnectRobots(this, {from, to}));
    return true;
}

int Document::setLeader(int robot) {
    if (robot <= 0 || robot >= scenario_.robotCount()) return 0;
    auto* c = new SetLeader(this, robot);
    const int dropped = c->droppedEdges();
    undoStack_->push(c);
    return dropped;
}

bool Document::reverseEdge(int edge, QString* why) {
    const auto& edges = scenario_.edges;
    if (edge < 0 || edge >= static_cast<int>(edges.size())) return false;
    const formation::Edge e = edges[edge];
    std::vector<formation::Edge> others = edges;
    others.erase(others.begin() + edge);
    const QString refusal = edgeRefusal(others, e.to, e.from);
    if (!refusal.isEmpty()) {
        if (why) *why = refusal;
        return false;
    }
    undoStack_->beginMacro(tr("Reverse %1 \u2192 %2").arg(e.from + 1).arg(e.to + 1));
    undoStack_->push(new DisconnectRobots(this, {edge}));
    undoStack_->push(new ConnectRobots(this, {e.to, e.from}));
    undoStack_->endMacro();
    return true;
}

bool Document::addEdges(const std::vector<formation::Edge>& edges, const QString& text, QString* why) {
    if (edges.empty()) {
        if (why) *why = tr("No edges to add.");
        return false;
    }
    for (std::size_t k = 0; k < edges.size(); ++k) {
        const formation::Edge& e = edges[k];
        QString reason;
        for (std::size_t j = 0; reason.isEmpty() && j < k; ++j)
            if (edges[j] == e) reason = tr("Refused: edge %1 \u2192 %2 is listed twice.").arg(e.from + 1).arg(e.to + 1);
        if (reason.isEmpty()) reason = edgeRefusal(scenario_.edges, e.from, e.to);
        if (!reason.isEmpty()) {
            if (why) *why = reason;
            return false;
        }
    }
    undoStack_->push(new AddEdges(this, edges, text));
    return true;
}

void Document::disconnectEdges(const QList<int>& edges) {
    if (!edges.isEmpty()) undoStack_->push(new DisconnectRobots(this, edges));
}

void Document::setParameter(Param p, double value) {
    if (parameter(scenario_, p) == value) return;
    // The scenario's rules (formation/rules.h): an edit never makes the document invalid.
    const formation::ParameterSpec* sp = spec(p);
    const auto whole = static_cast<long long>(value);
    const std::string refused = sp                              ? formation::rules::positive(value)
                                : p == Param::RotationDivisions ? formation::rules::rotationDivisions(whole)
                                                                : formation::rules::steps(whole);
    if (!refused.empty() || (!sp && static_cast<double>(whole) != value)) return;
    undoStack_->push(new ChangeParameter(this, p, value));
}

void Document::setExpression(int axis, const QString& text) {
    const std::string t = text.toStdString();
    if ((axis == 0 ? scenario_.leaderVelocity.x : scenario_.leaderVelocity.y) == t) return;
    undoStack_->push(new ChangeExpression(this, axis, t));
}

bool Document::setVelocityBound(std::optional<double> bound, QString* why) {
    if (scenario_.leaderVelocity.bound == bound) return true;
    std::string bad;
    if (bound && !(std::isfinite(*bound) && *bound >= 0.0 && *bound <= formation::Limits::kMaxMagnitude))
        bad = "must be a finite number in [0, 1e9]";
    if (bad.empty() && bound) {
        formation::LeaderVelocity v = scenario_.leaderVelocity;
        v.bound = bound;
        bad = formation::checkDeclaredBound(v, scenario_.steps);
    }
    if (!bad.empty()) {
        if (why) *why = QStringLiteral("leader_velocity.bound: ") + QString::fromStdString(bad);
        return false;
    }
    undoStack_->push(new SetVelocityBound(this, bound));
    return true;
}

void Document::setLaw(formation::Law law) {
    if (scenario_.controller.law != law) undoStack_->push(new SetLaw(this, law));
}

void Document::setAvoidance(bool enabled) {
    if (scenario_.avoidance.enabled != enabled) undoStack_->push(new SetAvoidance(this, enabled));
}

void Document::setName(const QString& name) {
    if (scenario_.name != name.toStdString()) undoStack_->push(new RenameScenario(this, name.toStdString()));
}

void Document::formationFromCurrentPositions() {
    if (!scenario_.robots.empty()) undoStack_->push(new FormationFromPositions(this));
}

int Document::newDragId() {
    static int next = 0;
    return ++next;
}

namespace {
constexpr const char* kParamKeys[] = {"kappa", "k", "vbar", "step", "kappa_phi", "radius"};  // Param order
}  // namespace

const formation::ParameterSpec* Document::spec(Param p) {
    const auto i = static_cast<std::size_t>(p);
    return i < std::size(kParamKeys) ? formation::findParameter(kParamKeys[i]) : nullptr;
}

std::optional<Param> Document::param(const formation::ParameterSpec& spec) {
    for (std::size_t i = 0; i < std::size(kParamKeys); ++i)
        if (std::string_view(kParamKeys[i]) == spec.key) return static_cast<Param>(i);
    return std::nullopt;
}

double Document::parameter(const Scenario& s, Param p) {
    if (p == Param::Steps) return s.steps;
    if (p == Param::RotationDivisions) return s.controller.rotationDivisions;
    return spec(p)->get(s);
}

void Document::setParameter(Scenario& s, Param p, double value) {
    if (p == Param::Steps)
        s.steps = static_cast<int>(value);
    else if (p == Param::RotationDivisions)
        s.controller.rotationDivisions = static_cast<int>(value);
    else
        spec(p)->set(s, value);
}

}  // namespace fd
