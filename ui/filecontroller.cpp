#include "filecontroller.h"

#include "canvas/formationscene.h"
#include "document.h"

#include <QAction>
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
}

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
    export_ = new QMenu(tr("&Export Canvas"), window);
    QAction* ex = export_->addAction(tr("As PNG, SVG or PDF\u2026"), this, &FileController::exportDialog);
    ex->setShortcut(QKeySequence(tr("Ctrl+E")));
    rebuildRecent();
    rebuildExamples();
}

void FileController::error(const QString& title, const QString& text) {
    lastError_ = text;
    emit message(text, 10000);
    if (quiet_) std::fprintf(stderr, "%s\n", qPrintable(text));
    else QMessageBox::warning(window_, title, text);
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

bool FileController::openPath(const QString& path) {
    if (!maybeSave()) return false;
    QString err;
    QStringList warnings;
    if (!doc_->load(path, &err, &warnings)) {
        error(tr("Cannot open scenario"), err);
        return false;
    }
    addRecent(doc_->fileName());
    emit message(warnings.isEmpty() ? tr("Opened %1").arg(doc_->fileName())
                                    : tr("Opened %1 (%2 warnings: %3)")
                                          .arg(doc_->fileName()).arg(warnings.size()).arg(warnings.join("; ")),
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
    QString path = QFileDialog::getSaveFileName(window_, tr("Save scenario as"),
                                                doc_->fileName().isEmpty() ? QDir::homePath() + "/untitled.json"
                                                                           : doc_->fileName(),
                                                kFilter);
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
    for (const QString& path : list) {
        QAction* a = recent_->addAction(QFileInfo(path).fileName(), this, [this, path] { openPath(path); });
        a->setToolTip(path);
        a->setStatusTip(path);
    }
    if (list.isEmpty()) recent_->addAction(tr("(no recent files)"))->setEnabled(false);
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
            QAction* a = examples_->addAction(f.completeBaseName(), this, [this, path] { openPath(path); });
            a->setStatusTip(path);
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

bool FileController::exportCanvas(const QString& path) {
    QRectF src = scene_->designRect();
    if (src.isEmpty()) src = QRectF(-100, -100, 200, 200);
    src.adjust(-30, -30, 30, 30);
    const QList<QGraphicsItem*> selected = scene_->selectedItems();
    scene_->clearSelection();  // export what the design is, not the selection
    const QString suffix = QFileInfo(path).suffix().toLower();
    bool ok = true;
    const double scale = 4.0;  // output pixels per centimetre for PNG
    const QSize size = (src.size() * scale).toSize();
    if (suffix == "svg") {
        QSvgGenerator gen;
        gen.setFileName(path);
        gen.setSize(size);
        gen.setViewBox(QRect(QPoint(0, 0), size));
        gen.setTitle(QString::fromStdString(doc_->scenario().name));
        QPainter p(&gen);
        ok = p.isActive();
        if (ok) scene_->render(&p, QRectF(QPointF(0, 0), size), src);
    } else if (suffix == "pdf") {
        QPdfWriter pdf(path);
        pdf.setPageSize(QPageSize(QPageSize::A4));
        pdf.setPageOrientation(src.width() > src.height() ? QPageLayout::Landscape : QPageLayout::Portrait);
        pdf.setTitle(QString::fromStdString(doc_->scenario().name));
        QPainter p(&pdf);
        ok = p.isActive();
        if (ok) scene_->render(&p, QRectF(), src);
    } else {
        QImage img(size, QImage::Format_ARGB32_Premultiplied);
        img.fill(Qt::white);
        QPainter p(&img);
        p.setRenderHint(QPainter::Antialiasing);
        scene_->render(&p, QRectF(QPointF(0, 0), size), src);
        p.end();
        ok = img.save(path);
    }
    for (QGraphicsItem* it : selected) it->setSelected(true);
    if (!ok) error(tr("Export failed"), tr("%1: cannot write the file").arg(path));
    else emit message(tr("Exported the canvas to %1").arg(path), 5000);
    return ok;
}

} // namespace fd
