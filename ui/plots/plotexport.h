#pragma once
// Saves a QCustomPlot as PNG, SVG (vector) or PDF (vector) by the file's
// suffix: rendered into memory, then written atomically (atomicwrite.h), so a
// failed export leaves the previous file. Shared by every plot of the designer.

#include <QString>

class QCustomPlot;

namespace fd {

/// `error` gets one line naming the file when it fails.
bool exportPlot(QCustomPlot* plot, const QString& fileName, const QString& title, QString* error = nullptr);

}  // namespace fd
