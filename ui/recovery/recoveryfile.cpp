#include "recovery/recoveryfile.h"

#include "formation/scenario_io.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

#include <exception>

namespace fd::recovery {

bool writeEnvelope(const QString& path, const Envelope& env, QString* error) {
    const auto fail = [&](const QString& why) {
        if (error) *error = QStringLiteral("%1: %2").arg(path, why);
        return false;
    };
    QJsonParseError pe;
    const QJsonDocument scenario =
        QJsonDocument::fromJson(QByteArray::fromStdString(formation::toJson(env.scenario)), &pe);
    if (!scenario.isObject()) return fail(QStringLiteral("cannot serialise the scenario: %1").arg(pe.errorString()));
    QJsonObject root;
    root["format"] = kFormatTag;
    root["version"] = kFormatVersion;
    root["original_file"] = env.originalFile;
    root["saved_at"] = env.savedAt.toUTC().toString(Qt::ISODateWithMs);
    root["scenario"] = scenario.object();

    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) return fail(QStringLiteral("cannot write: %1").arg(file.errorString()));
    const QByteArray bytes = QJsonDocument(root).toJson(QJsonDocument::Indented);
    // flush() before commit(): Qt 6.4's commit() renames the file even when the buffered write fails.
    if (file.write(bytes) != bytes.size() || !file.flush() || !file.commit())
        return fail(QStringLiteral("cannot write: %1").arg(file.errorString()));
    return true;
}

bool readEnvelope(const QString& path, Envelope* env, QString* error) {
    const auto fail = [&](const QString& why) {
        if (error) *error = QStringLiteral("%1: %2").arg(path, why);
        return false;
    };
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) return fail(QStringLiteral("cannot read: %1").arg(file.errorString()));
    if (file.size() > kMaxFileBytes) return fail(QStringLiteral("larger than %1 bytes").arg(kMaxFileBytes));
    const QByteArray bytes = file.read(kMaxFileBytes + 1);
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &pe);
    if (pe.error != QJsonParseError::NoError)
        return fail(QStringLiteral("malformed JSON at offset %1: %2").arg(pe.offset).arg(pe.errorString()));
    if (!doc.isObject()) return fail(QStringLiteral("not a recovery file (top level is not an object)"));
    const QJsonObject root = doc.object();
    if (root.value("format").toString() != QLatin1String(kFormatTag))
        return fail(QStringLiteral("format: not a recovery file (expected \"%1\")").arg(kFormatTag));
    if (root.value("version").toInt(-1) != kFormatVersion)
        return fail(QStringLiteral("version: unsupported (expected %1)").arg(kFormatVersion));
    const QJsonValue original = root.value("original_file");
    if (!original.isString()) return fail(QStringLiteral("original_file: expected a string"));
    const QDateTime savedAt = QDateTime::fromString(root.value("saved_at").toString(), Qt::ISODateWithMs);
    if (!savedAt.isValid()) return fail(QStringLiteral("saved_at: expected an ISO 8601 time"));
    if (!root.value("scenario").isObject()) return fail(QStringLiteral("scenario: expected an object"));
    try {
        const QByteArray text = QJsonDocument(root.value("scenario").toObject()).toJson(QJsonDocument::Compact);
        formation::LoadedScenario loaded = formation::parseScenario(text.toStdString());
        if (env) *env = {std::move(loaded.scenario), original.toString(), savedAt.toUTC()};
    } catch (const std::exception& e) {
        return fail(QStringLiteral("scenario: %1").arg(QString::fromStdString(e.what())));
    }
    return true;
}

QString lockPathFor(const QString& recoveryPath) {
    QString base = recoveryPath;
    if (base.endsWith(QLatin1String(kFileSuffix))) base.chop(static_cast<int>(qstrlen(kFileSuffix)));
    return base + QLatin1String(kLockSuffix);
}

}  // namespace fd::recovery
