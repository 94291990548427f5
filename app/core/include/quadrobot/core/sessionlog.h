// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/core/config.h"
#include "quadrobot/plugin/ilogger.h"

#include <QObject>
#include <QString>
#include <QStringList>

#include <spdlog/common.h>

namespace quadrobot {

/// The Logger of thesis 3.5.11: sets up the session log (spdlog rotating file, ISO-8601
/// millisecond timestamps with zone), the console, the event stream file, and feeds the
/// configured message types to the LogViewer status bar (latestMessage).
class SessionLog : public QObject, public ILogger {
    Q_OBJECT
    Q_PROPERTY(QString latestMessage READ latestMessage NOTIFY messageShown)
    Q_PROPERTY(QString latestType READ latestType NOTIFY messageShown)
    Q_PROPERTY(bool viewerVisible READ viewerVisible CONSTANT)
public:
    explicit SessionLog(QObject *parent = nullptr);
    ~SessionLog() override;

    /// Opens "<dir>/session-<time>.log" and "<dir>/events-<time>.jsonl". An unusable folder
    /// is reported in *error and logging continues on the console and in the viewer.
    bool open(const LoggingConfig &config, const QString &dirOverride, QString *error);

    QString logPath() const { return m_logPath; }
    QString eventPath() const { return m_eventPath; }
    QString directory() const { return m_dir; }

    /// Folder used when neither the config nor the command line names one.
    static QString defaultDirectory();

    void loggerCallback(LogType type, const QString &message,
                        const QString &subsystem = QStringLiteral("app")) override;

    QString latestMessage() const { return m_latest; }
    QString latestType() const { return m_latestType; }
    bool viewerVisible() const { return m_viewerVisible; }
    QStringList viewerTypes() const { return m_viewerTypes; }
    /// The last messages shown to the viewer, oldest first (ring buffer of 64).
    QStringList recentMessages() const { return m_recent; }

signals:
    void messageShown(const QString &type, const QString &message);
    /// The session log file could not be written (disk full, folder removed); once per spell.
    void writeFailed(const QString &message);

private slots:
    /// Called on this object's thread for every spdlog message.
    void messageFromSink(const QString &spdlogType, const QString &message);

private:
    void show(const QString &type, const QString &message);

    QString m_dir;
    QString m_logPath;
    QString m_eventPath;
    QString m_latest;
    QString m_latestType;
    QStringList m_recent;
    QStringList m_viewerTypes;
    bool m_viewerVisible = true;
};

spdlog::level::level_enum toSpdlogLevel(LogType type);

} // namespace quadrobot
