#pragma once
// File handling of the designer window: New / Open / Open Recent / Examples /
// Save / Save As / Export (PNG, SVG, PDF), and the unsaved-changes prompt.
// Errors from the core are shown as they are (file, JSON path, message).

#include <QObject>
#include <QStringList>

class QAction;
class QMenu;
class QRectF;
class QWidget;

namespace fd {

class Document;
namespace canvas {
class FormationScene;
}

class FileController : public QObject {
    Q_OBJECT
public:
    FileController(Document* doc, canvas::FormationScene* scene, QWidget* window);

    QAction* newAction() const { return new_; }
    QAction* openAction() const { return open_; }
    QAction* saveAction() const { return save_; }
    QAction* saveAsAction() const { return saveAs_; }
    QMenu* recentMenu() const { return recent_; }
    QMenu* examplesMenu() const { return examples_; }
    QAction* exportAction() const { return export_; }

    /// No dialogs (screenshots, tests): errors go to lastError() and stderr.
    void setQuiet(bool quiet) { quiet_ = quiet; }
    bool isQuiet() const { return quiet_; }
    QString lastError() const { return lastError_; }

    /// Opens `path` (after the unsaved-changes prompt); false keeps the document. `asCopy`: as an
    /// untitled copy (File > Examples), not added to Open Recent.
    bool openPath(const QString& path, bool asCopy = false);
    bool saveTo(const QString& path);
    /// Asks to save unsaved changes; false means the user cancelled.
    bool maybeSave();
    /// Writes the canvas to PNG, SVG or PDF (chosen by the suffix) through QSaveFile: the whole
    /// scene (exportRect()), SVG and PDF as vectors. On error the previous file is kept.
    bool exportCanvas(const QString& path);
    /// The scene area an export frames: design items and visible overlays (trails, desired path).
    QRectF exportRect() const;

    /// Directories searched for examples/*.json: the install dir, then the source tree.
    static QStringList exampleDirectories();

signals:
    void message(const QString& text, int timeoutMs);

public slots:
    void newDocument();
    void open();
    bool save();
    bool saveAs();

private:
    void error(const QString& title, const QString& text);
    void addRecent(const QString& path);
    void rebuildRecent();
    void rebuildExamples();
    void exportDialog();
    Document* doc_;
    canvas::FormationScene* scene_;
    QWidget* window_;
    QAction *new_, *open_, *save_, *saveAs_;
    QMenu *recent_, *examples_;
    QAction* export_;
    bool quiet_ = false;
    QString lastError_;
};

}  // namespace fd
