#include "filecontroller.h"

#include "atomicwrite.h"
#include "canvas/canvas.h"
#include "canvas/formationscene.h"
#include "document.h"

#include <QAction>
#include <QBuffer>
#include <QCoreApplication>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QGraphicsItem>
#include <QMenu>
#include <QMessageBox>
#include <QPainter>
#include <QPdfWriter>
#include <QSettings>
#include <QStyle>
#include <QSvgGenerator>
#include <QWidget>
#include <cstdio>

#ifndef FD_SOURCE_EXAMPLES_DIR
#define FD_SOURCE_EXAMPLES_DIR ""
#endif

namespace fd {

namespace {
const char* kRecentKey = "recentFiles";
constexpr int kMaxRecent = 8;
const QString kFilter = QObject::tr("Formation scenarios (*.json);;All files (*)");
}  // namespace

FileController::FileController(Document* doc, canvas::FormationScene* scene, QWidget* window)
    : QObject(window), doc_(doc), scene_(scene), window_(window) {
    QStyle* st = window->style();
    new_ = new QAction(st->standardIcon(QStyle::SP_FileIcon), tr("&New"), this);
    new_->setShortcut(QKeySequence::New);
    new_->setStatusTip(tr("Start an empty scenario (place the leader first)."));
    open_ = new QAction(st->standardIcon(QStyle::SP_DialogOpenButton), tr("&Open\u2026"), this);
    open_->setShortcut(QKeySequence::Open);
    open_->setStatusTip(tr("Open a scenario file (format v1)."));
    save_ = new QAction(st->standardIcon(QStyle::SP_DialogSaveButton), tr("&Save"), this);
    save_->setShortcut(QKeySequence::Save);
    save_->setStatusTip(tr("Save the scenario (written atomically)."));
    saveAs_ = new QAction(tr("Save &As\u2026"), this);
    saveAs_->setShortcut(QKeySequence::SaveAs);
    for (QAction* a : {new_, open_, save_, saveAs_}) a->setToolTip(a->statusTip());
    connect(new_, &QAction::triggered, this, &FileController::newDocument);
    connect(open_, &QAction::triggered, this, &FileController::open);
    connect(save_, &QAction::triggered, this, &FileController::save);
    connect(saveAs_, &QAction::triggered, this, &FileController::saveAs);

    recent_ = new QMenu(tr("Open &Recent"), window);
    connect(recent_, &QMenu::aboutToShow, this, &FileController::rebuildRecent);
    examples_ = new QMenu(tr("&Examples"), window);
    connect(examples_, &QMenu::aboutToShow, this, &FileController::rebuildExamples);
    export_ = new QAction(tr("&Export Canvas\u2026"), this);
    export_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
    export_->setStatusTip(tr("Write the canvas (design, trails, desired path) as PNG, or as vector SVG or PDF."));
    export_->setToolTip(export_->statusTip());
    connect(export_, &QAction::triggered, this, &FileController::exportDialog);
    rebuildRecent();
    rebuildExamples();
}

void FileController::error(const QString& title, const QString& text) {
    lastError_ = text;
    emit message(text, 10000);
    if (quiet_)
        std::fprintf(stderr, "%s\n", qPrintable(text));
    else
        QMessageBox::warning(window_, title, text);
}

bool FileController::maybeSave() {
    if (!doc_->isModified() || quiet_) return true;
    const auto answer = QMessageBox::warning(
        window_, tr("Unsaved changes"), tr("%1 has unsaved changes. Save them?").arg(doc_->displayName()),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save) return save();
    return answer == QMessageBox::Discard;
}

void FileController::newDocument() {
    if (!maybeSave()) return;
    doc_->reset(emptyScenario());
    emit message(tr("New scenario: choose Add robot (R) and click to place the leader."), 8000);
}

void FileController::open() {
    if (!maybeSave()) return;
    const QString dir = doc_->fileName().isEmpty() ? QDir::homePath() : QFileInfo(doc_->fileName()).path();
    const QString path = QFileDialog::getOpenFileName(window_, tr("Open scenario"), dir, kFilter);
    if (!path.isEmpty()) openPath(path);
}

bool FileController::openPath(const QString& path, bool asCopy) {
    if (!maybeSave()) return false;
    QString err;
    QStringList warnings;
    if (!doc_->load(path, &err, &warnings, asCopy)) {
        error(tr("Cannot open scenario"), err);
        return false;
    }
    if (!asCopy) addRecent(doc_->fileName());
    const QString opened = asCopy ? tr("a copy of %1 (untitled: Save asks where)").arg(path) : doc_->fileName();
    emit message(warnings.isEmpty()
                     ? tr("Opened %1").arg(opened)
                     : tr("Opened %1 (%2 warnings: %3)").arg(opened).arg(warnings.size()).arg(warnings.join("; ")),
                 8000);
    return true;
}

bool FileController::saveTo(const QString& path) {
    QString err;
    if (!doc_->save(path, &err)) {
        error(tr("Cannot save scenario"), err);
        return false;
    }
    addRecent(doc_->fileName());
    emit message(tr("Saved %1").arg(doc_->fileName()), 5000);
    return true;
}

bool FileController::save() {
    if (doc_->fileName().isEmpty()) return saveAs();
    return saveTo(doc_->fileName());
}

bool FileController::saveAs() {
    QString path = QFileDialog::getSaveFileName(
        window_, tr("Save scenario as"),
        doc_->fileName().isEmpty() ? QDir::homePath() + "/" + doc_->displayName() : doc_->fileName(), kFilter);
    if (path.isEmpty()) return false;
    if (QFileInfo(path).suffix().isEmpty()) path += ".json";
    return saveTo(path);
}

void FileController::addRecent(const QString& path) {
    QSettings settings;
    QStringList list = settings.value(kRecentKey).toStringList();
    list.removeAll(path);
    list.prepend(path);
    while (list.size() > kMaxRecent) list.removeLast();
    settings.setValue(kRecentKey, list);
}

void FileController::rebuildRecent() {
    recent_->clear();
    const QStringList list = QSettings().value(kRecentKey).toStringList();
    QStringList names;
    for (const QString& path : list) names << QFileInfo(path).fileName();
    for (const QString& path : list) {
        // Files of the same name are told apart by their folder.
        const QFileInfo info(path);
        const QString text = names.count(info.fileName()) > 1
                                 ? tr("%1 — %2").arg(info.fileName(), QDir::toNativeSeparators(info.path()))
                                 : info.fileName();
        QAction* a = recent_->addAction(text, this, [this, path] { openPath(path); });
        a->setToolTip(path);
        a->setStatusTip(path);
    }
    if (list.isEmpty())
        recent_->addAction(tr("(no recent files)"))->setEnabled(false);
    else {
        recent_->addSeparator();
        recent_->addAction(tr("Clear list"), this, [] { QSettings().remove(kRecentKey); });
    }
}

QStringList FileController::exampleDirectories() {
    QStringList dirs;
    const QString app = QCoreApplication::applicationDirPath();
    for (const QString& d : {app + "/../share/formation-designer/examples", QString(FD_SOURCE_EXAMPLES_DIR)}) {
        const QString clean = QDir::cleanPath(d);
        if (!d.isEmpty() && QDir(clean).exists() && !dirs.contains(clean)) dirs.push_back(clean);
    }
    return dirs;
}

void FileController::rebuildExamples() {
    examples_->clear();
    QStringList seen;
    for (const QString& dir : exampleDirectories())
        for (const QFileInfo& f : QDir(dir).entryInfoList({"*.json"}, QDir::Files, QDir::Name)) {
            if (seen.contains(f.fileName())) continue;  // the installed copy wins
            seen.push_back(f.fileName());
            const QString path = f.absoluteFilePath();
            // An untitled copy: Save (or a stray key in a save prompt) never writes over the shipped file.
            QAction* a = examples_->addAction(f.completeBaseName(), this, [this, path] { openPath(path, true); });
            a->setStatusTip(tr("Open a copy of %1 (untitled)").arg(path));
        }
    if (seen.isEmpty()) examples_->addAction(tr("(no examples found)"))->setEnabled(false);
}

void FileController::exportDialog() {
    QString base = doc_->fileName().isEmpty() ? QDir::homePath() + "/formation" : doc_->fileName();
    base = QFileInfo(base).path() + "/" + QFileInfo(base).completeBaseName() + ".png";
    const QString path = QFileDialog::getSaveFileName(window_, tr("Export canvas"), base,
                                                      tr("PNG image (*.png);;SVG drawing (*.svg);;PDF (*.pdf)"));
    if (!path.isEmpty()) exportCanvas(path);
}

QRectF FileController::exportRect() const {
    // Everything drawn: the design, and the trails, desired path and poses that other modules overlay.
    QRectF r = scene_->contentRect();
    if (r.isEmpty()) r = QRectF(-100, -100, 200, 200);
    return r.adjusted(-30, -30, 30, 30);
}

bool FileController::exportCanvas(const QString& path) {
    const QRectF src = exportRect();
    const QList<QGraphicsItem*> selected = scene_->selectedItems();
    scene_->clearSelection();  // export what the design is, not the selection
    // Items paint from device pixmap caches on screen; an export paints them directly, so that SVG
    // and PDF get paths and text rather than embedded bitmaps.
    QList<QPair<QGraphicsItem*, QGraphicsItem::CacheMode>> cached;
    for (QGraphicsItem* it : scene_->items())
        if (it->cacheMode() != QGraphicsItem::NoCache) {
            cached.push_back({it, it->cacheMode()});
            it->setCacheMode(QGraphicsItem::NoCache);
        }
    const QString suffix = QFileInfo(path).suffix().toLower();
    QByteArray bytes;  // rendered in memory, then written atomically (a full disk keeps the previous file)
    QBuffer buffer(&bytes);
    bool ok = buffer.open(QIODevice::WriteOnly);
    const double scale = 4.0;  // output pixels per centimetre for PNG
    QSize size = (src.size() * scale).toSize();
    if (size.width() > 8000 || size.height() > 8000) size.scale(8000, 8000, Qt::KeepAspectRatio);
    if (ok && suffix == "svg") {
        QSvgGenerator gen;
        gen.setOutputDevice(&buffer);
        gen.setSize(src.size().toSize());
        gen.setViewBox(QRectF(QPointF(0, 0), src.size()));
        gen.setTitle(QString::fromStdString(doc_->scenario().name));
        QPainter p(&gen);
        ok = p.isActive();
        if (ok) scene_->render(&p, QRectF(QPointF(0, 0), src.size()), src);
    } else if (ok && suffix == "pdf") {
        QPdfWriter pdf(&buffer);
        pdf.setPageSize(QPageSize(QPageSize::A4));
        pdf.setPageOrientation(src.width() > src.height() ? QPageLayout::Landscape : QPageLayout::Portrait);
        pdf.setTitle(QString::fromStdString(doc_->scenario().name));
        QPainter p(&pdf);
        ok = p.isActive();
        if (ok) scene_->render(&p, QRectF(), src);
    } else if (ok) {
        QImage img(size, QImage::Format_ARGB32_Premultiplied);
        img.fill(Qt::white);
        QPainter p(&img);
        p.setRenderHint(QPainter::Antialiasing);
        scene_->render(&p, QRectF(QPointF(0, 0), size), src);
        p.end();
        ok = img.save(&buffer, "PNG");
    }
    for (const auto& [item, mode] : cached) item->setCacheMode(mode);
    for (QGraphicsItem* it : selected) it->setSelected(true);
    buffer.close();
    QString why = tr("cannot render");
    if (ok) ok = writeFileAtomically(path, bytes, &why);
    if (!ok)
        error(tr("Export failed"), tr("%1: cannot write the file: %2 (the previous file is unchanged)")
                                       .arg(path, why.isEmpty() ? tr("unknown error") : why));
    else
        emit message(tr("Exported the canvas to %1").arg(path), 5000);
    return ok;
}

}  // namespace fd
