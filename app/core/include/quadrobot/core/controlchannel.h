// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>
#include <QString>

#include <functional>

class QLocalServer;
class QSocketNotifier;

namespace quadrobot {

/// The running app's command channel (issue 7: "the main app picks up a saved configuration
/// ... on a reload command"). A QLocalServer (a Unix socket in the temporary folder) named
/// after the user and the configuration file, so several apps with different configurations
/// (tests, two patients' profiles) do not answer for each other. One command per connection,
/// one line each way (UTF-8): the client writes "reload\n", the app answers
/// "ok <what was done>\n" or "error <file:line:column: message>\n". SIGHUP is the same as
/// "reload".
class ControlServer : public QObject {
    Q_OBJECT
public:
    /// Runs \a command ("reload", "quit"); returns the answer text, *ok false for an error.
    using Handler = std::function<QString(const QString &command, bool *ok)>;

    explicit ControlServer(Handler handler, QObject *parent = nullptr);
    ~ControlServer() override;

    /// Listens for the app running with \a configPath. False with *error when another running
    /// app already answers for that file, or the socket cannot be made.
    bool listen(const QString &configPath, QString *error);
    /// The socket's path ("/tmp/quadrobot-1000-3f2a…").
    QString socketPath() const;
    /// SIGHUP runs "reload" on the GUI thread (self-pipe: a signal handler may only write()).
    /// One server per process can have it; false if the pipe cannot be made.
    bool handleSighup();

    /// The server name for \a configPath: "quadrobot-<uid>-<first 16 hex digits of the SHA-1
    /// of the canonical path>".
    static QString serverName(const QString &configPath);

private:
    void onConnection();

    Handler m_handler;
    QLocalServer *m_server = nullptr;
    QSocketNotifier *m_sighup = nullptr;
};

/// What the running app answered.
struct ControlReply {
    bool delivered = false; ///< false: no app runs with that configuration (or it hung)
    bool ok = false;
    QString message;
};

/// Sends \a command to the app running with \a configPath and waits up to \a timeoutMs for
/// the answer (a reload with real devices takes a few hundred ms).
ControlReply sendControlCommand(const QString &configPath, const QString &command,
                                int timeoutMs = 10000);

} // namespace quadrobot
