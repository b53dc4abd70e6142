#pragma once
// The recovery file of the designer's autosave: one JSON envelope, written
// atomically (QSaveFile), that holds the unsaved scenario (format v1, the
// same object a scenario file holds) and says where it came from:
//
//   { "format": "formation-designer-recovery", "version": 1,
//     "original_file": "/abs/path.json" (or "" when never saved),
//     "saved_at": "2026-01-01T12:00:00.000Z", "scenario": { ...v1... } }
//
// Files are named <id>.recovery.json; <id>.lock is the QLockFile of the
// instance that writes it (see autosaver.h and recoveryprompt.h).

#include "formation/scenario.h"

#include <QDateTime>
#include <QString>

namespace fd::recovery {

inline constexpr const char* kFormatTag = "formation-designer-recovery";
inline constexpr int kFormatVersion = 1;
inline constexpr const char* kFileSuffix = ".recovery.json";
inline constexpr const char* kLockSuffix = ".lock";
/// Recovery files larger than this are treated as damaged (never read whole).
inline constexpr qint64 kMaxFileBytes = 16 * 1024 * 1024;

struct Envelope {
    formation::Scenario scenario;
    QString originalFile;  ///< absolute path, empty for a never-saved document
    QDateTime savedAt;  ///< UTC
};

/// Writes `env` to `path` through QSaveFile. On failure returns false and
/// sets *error to one line naming the path.
bool writeEnvelope(const QString& path, const Envelope& env, QString* error);

/// Reads and validates a recovery file (the scenario goes through the core's
/// parser). On failure returns false and sets *error ("path: what is wrong").
bool readEnvelope(const QString& path, Envelope* env, QString* error);

/// "<dir>/<id>.lock" for "<dir>/<id>.recovery.json".
QString lockPathFor(const QString& recoveryPath);

}  // namespace fd::recovery
