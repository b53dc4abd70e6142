#pragma once
// Conventions shared by the canvas classes.
//
// Coordinates: one scene unit is one centimetre and the scene's y axis points
// down, so a model point (x, y) in metres is at scene (100 x, -100 y). A
// heading theta (counter-clockwise from +x, radians) is a painter rotation of
// -theta in degrees.
//
// Z order of scene items (overlays from other modules pick a free band):
//     1 ..  9   trails / history below the graph (non-interactive)
//    10         edges j -> i              (EdgeItem)
//    11         proposed edges            (ProposedEdgeItem: suggestions)
//    20         formation ghosts p_i      (TargetItem)
//    30         robots                    (RobotItem)
//    50 .. 99   overlays above robots (simulated poses, annotations)
//   100         tool feedback (connect line)
// Overlay items should set no ItemIsSelectable flag and accept no buttons so
// the tools keep working; the document-mirroring items are rebuilt by
// FormationScene::syncWithModel() and must not be deleted by others.
// Robots, targets and edges paint from a DeviceCoordinateCache pixmap, so a
// frame of the simulation overlay above them costs a blit per item; they call
// update() (or prepareGeometryChange()) whenever their look changes. They are
// never rotated items (Qt rebuilds the cache of a rotated item on every
// paint): a RobotItem draws its body rotated by the heading.

#include "formation/types.h"

#include <QPointF>
#include <cmath>

namespace fd::canvas {

inline constexpr double kUnitsPerMetre = 100.0;
inline constexpr double kRobotRadius = 12.0;  ///< scene units, for hit tests and edge ends

enum Z : int {
    ZTrails = 1,
    ZEdges = 10,
    ZProposedEdges = 11,
    ZTargets = 20,
    ZRobots = 30,
    ZOverlay = 50,
    ZToolFeedback = 100
};

/// QGraphicsItem::type() values of the canvas items.
enum ItemType : int { RobotType = 65536 + 1, TargetType, EdgeType, RotateHandleType, ProposedEdgeType };

inline QPointF toScene(double x, double y) { return {x * kUnitsPerMetre, -y * kUnitsPerMetre}; }
inline QPointF toScene(formation::Vec2 v) { return toScene(v.x, v.y); }
inline QPointF toModel(QPointF p) { return {p.x() / kUnitsPerMetre, -p.y() / kUnitsPerMetre}; }

/// Rounds a scene point to a grid of `step` centimetres, then converts to metres
/// (integer centimetres divided by 100 give the closest doubles to 0.05, 0.3, ...).
inline QPointF snappedModel(QPointF scene, double stepCm) {
    if (stepCm <= 0) return toModel(scene);
    const double cx = std::round(scene.x() / stepCm) * stepCm;
    const double cy = std::round(scene.y() / stepCm) * stepCm;
    return {cx / kUnitsPerMetre + 0.0, -cy / kUnitsPerMetre + 0.0};  // no -0
}

inline double radToDeg(double a) { return a * 180.0 / M_PI; }

}  // namespace fd::canvas
