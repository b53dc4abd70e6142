#include "recovery/recoverysetup.h"

#include "mainwindow.h"
#include "recovery/autosaver.h"
#include "recovery/recoveryprompt.h"

#include <QCoreApplication>
#include <QPointer>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>

namespace fd {

QString recoveryDirectory() {
    const QString env = qEnvironmentVariable("FD_RECOVERY_DIR");
    return env.isEmpty() ? AutoSaver::defaultDirectory() : env;
}

AutoSaver* installRecovery(MainWindow* window, bool prompt) {
    auto* saver = new AutoSaver(window->document(), window);
    saver->setDirectory(recoveryDirectory());
    QObject::connect(saver, &AutoSaver::message, window->statusBar(), &QStatusBar::showMessage);
    QObject::connect(qApp, &QCoreApplication::aboutToQuit, saver, &AutoSaver::closeCleanly);
    if (prompt && qEnvironmentVariableIsEmpty("FD_NO_RECOVERY") &&
        QSettings().value("recovery/prompt", true).toBool()) {
        QPointer<MainWindow> w(window);
        QTimer::singleShot(0, window, [w, saver] {
            if (w) promptForRecovery(w, w->document(), saver, saver->directory());
        });
    }
    return saver;
}

}  // namespace fd
