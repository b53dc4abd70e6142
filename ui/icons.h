#pragma once
// Small vector icons drawn with QPainter (no icon theme is needed).

#include <QIcon>

namespace fd {

enum class IconId { Select, AddRobot, Connect, Formation, Fit, ZoomIn, ZoomOut, Delete, Compare };

QIcon makeIcon(IconId id);

}  // namespace fd
