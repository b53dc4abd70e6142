#include "plots/plotexport.h"

#include "atomicwrite.h"

#include <QBuffer>
#include <QCoreApplication>
#include <QFileInfo>
#include <QPdfWriter>
#include <QSvgGenerator>
#include <qcustomplot.h>

#include <memory>

namespace fd {

bool exportPlot(QCustomPlot* plot, const QString& fileName, const QString& title, QString* error) {
    const QString suffix = QFileInfo(fileName).suffix().toLower();
    const int w = plot->width() > 50 ? plot->width() : 800, h = plot->height() > 50 ? plot->height() : 500;
    QByteArray bytes;  // rendered in memory, then written atomically (a full disk keeps the previous file)
    QBuffer buffer(&bytes);
    bool ok = buffer.open(QIODevice::WriteOnly);
    if (ok && (suffix == "svg" || suffix == "pdf")) {
        std::unique_ptr<QPaintDevice> device;
        if (suffix == "svg") {
            auto* gen = new QSvgGenerator;
            gen->setOutputDevice(&buffer);
            gen->setSize(QSize(w, h));
            gen->setViewBox(QRect(0, 0, w, h));
            gen->setTitle(title);
            device.reset(gen);
        } else {
            auto* pdf = new QPdfWriter(&buffer);
            pdf->setResolution(72);  // one device pixel = one point: the page is the plot's size
            pdf->setPageSize(QPageSize(QSizeF(w, h), QPageSize::Point));
            pdf->setPageMargins(QMarginsF());
            pdf->setTitle(title);
            device.reset(pdf);
        }
        QCPPainter painter(device.get());
        ok = painter.isActive();
        if (ok) {
            painter.setMode(QCPPainter::pmVectorized);
            painter.setMode(QCPPainter::pmNoCaching);
            plot->toPainter(&painter, w, h);
            painter.end();
        }
    } else if (ok) {
        ok = plot->toPixmap(w, h, 2.0).toImage().save(&buffer, "PNG");
    }
    buffer.close();
    QString why = QCoreApplication::translate("fd::SimPlot", "cannot render");
    if (ok) ok = writeFileAtomically(fileName, bytes, &why);
    if (!ok && error)
        *error =
            QCoreApplication::translate("fd::SimPlot", "%1: cannot write the plot: %2 (the previous file is unchanged)")
                .arg(fileName, why);
    return ok;
}

}  // namespace fd
