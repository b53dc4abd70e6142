#pragma once
// Writes bytes to a file atomically through QSaveFile and checks every step:
// a short write (a full disk: write() stores part and then fails with EFBIG)
// is reported, and the previous file stays as it was. Exports render into
// memory first and write with this, because the painters (QSvgGenerator,
// QPdfWriter, QImageWriter) do not report a short write of their device.

#include <QByteArray>
#include <QSaveFile>
#include <QString>

namespace fd {

inline bool writeFileAtomically(const QString& path, const QByteArray& bytes, QString* why) {
    QSaveFile file(path);
    bool ok = file.open(QIODevice::WriteOnly) && file.write(bytes) == bytes.size() && file.flush() &&
              file.error() == QFileDevice::NoError;
    if (ok) ok = file.commit();  // flush() first: Qt 6.4's commit() renames even after a failed buffered write
    if (!ok) {
        if (why) *why = file.errorString().isEmpty() ? QStringLiteral("unknown error") : file.errorString();
        file.cancelWriting();
    }
    return ok;
}

}  // namespace fd
