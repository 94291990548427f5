// SPDX-License-Identifier: GPL-3.0-or-later
// A real Mosquitto broker on a loopback port, started by the test (Debian `mosquitto`), and a
// libmosquitto subscriber that collects every message it receives.
#pragma once

#include "../core/qt_test_env.h"

#include <QByteArray>
#include <QDir>
#include <QFile>
#include <QStringList>
#include <QStandardPaths>
#include <QString>
#include <QTcpServer>
#include <QTcpSocket>
#include <QTemporaryDir>

#include <mosquitto.h>

#include <csignal>
#include <memory>
#include <mutex>
#include <vector>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char **environ;

namespace testing_env {

/// A program run by the tests (the broker, mosquitto_passwd), started with posix_spawn(), its
/// stdout and stderr in a file. Not QProcess: Qt 6.4 starts children with
/// clone(CLONE_VM | CLONE_VFORK), and ThreadSanitizer's clone() interceptor then runs its
/// fork-child bookkeeping inside the child, which shares this process's memory: from then on
/// TSan takes the test program for a forked child ("starting new threads after multi-threaded
/// fork is not supported. Dying" at the next thread, e.g. the subscriber's) and its view of
/// the locks taken so far is wrong. glibc's posix_spawn() clones internally, past the
/// interceptor (docs/reliability.md "ThreadSanitizer", row 14).
class SpawnedProcess {
public:
    SpawnedProcess(const QString &program, const QStringList &args, const QString &outputFile)
        : m_outputFile(outputFile) {
        std::vector<QByteArray> storage{program.toLocal8Bit()};
        for (const QString &a : args)
            storage.push_back(a.toLocal8Bit());
        std::vector<char *> argv;
        for (QByteArray &a : storage)
            argv.push_back(a.data());
        argv.push_back(nullptr);
        const QByteArray out = outputFile.toLocal8Bit();
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out.constData(),
                                         O_WRONLY | O_CREAT | O_TRUNC, 0644);
        posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
        if (posix_spawn(&m_pid, argv[0], &actions, nullptr, argv.data(), environ) != 0)
            m_pid = -1;
        posix_spawn_file_actions_destroy(&actions);
    }
    ~SpawnedProcess() { stop(); }
    SpawnedProcess(const SpawnedProcess &) = delete;
    SpawnedProcess &operator=(const SpawnedProcess &) = delete;

    bool started() const { return m_pid > 0; }
    bool running() {
        reap(false);
        return m_pid > 0;
    }
    /// Waits up to \a timeoutMs for the program to end; true when it has.
    bool waitForFinished(int timeoutMs) {
        return waitFor([this] { return !running(); }, timeoutMs);
    }
    /// Exit code once finished (-1 while running or when it did not exit normally).
    int exitCode() const { return m_exitCode; }
    /// SIGTERM, up to 3 s for it to end, then SIGKILL.
    void stop() {
        if (!running())
            return;
        ::kill(m_pid, SIGTERM);
        if (!waitForFinished(3000)) {
            ::kill(m_pid, SIGKILL);
            reap(true);
        }
    }
    QString output() const {
        QFile f(m_outputFile);
        return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
    }

private:
    void reap(bool block) {
        if (m_pid <= 0)
            return;
        int status = 0;
        if (::waitpid(m_pid, &status, block ? 0 : WNOHANG) == m_pid) {
            m_exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
            m_pid = -1;
        }
    }

    QString m_outputFile;
    pid_t m_pid = -1;
    int m_exitCode = -1;
};

/// A port that was free a moment ago (the kernel's choice for port 0).
inline int freeLoopbackPort() {
    QTcpServer s;
    s.listen(QHostAddress::LocalHost, 0);
    return s.serverPort();
}

class MosquittoBroker {
public:
    static QString program() {
        for (const QString &p : {QStringLiteral("/usr/sbin/mosquitto"), QStringLiteral("/usr/bin/mosquitto")})
            if (QFile::exists(p))
                return p;
        return QStandardPaths::findExecutable(QStringLiteral("mosquitto"));
    }

    /// \a extra: more mosquitto.conf lines (authentication).
    explicit MosquittoBroker(int port = 0, QString extra = QStringLiteral("allow_anonymous true\n"))
        : m_port(port > 0 ? port : freeLoopbackPort()), m_extra(std::move(extra)) {}
    ~MosquittoBroker() { stop(); }

    int port() const { return m_port; }

    /// Starts the broker and waits until it accepts connections; false when it cannot.
    bool start() {
        const QString conf = m_dir.filePath(QStringLiteral("mosquitto.conf"));
        QFile f(conf);
        if (!f.open(QIODevice::WriteOnly))
            return false;
        f.write(QStringLiteral("listener %1 127.0.0.1\npersistence false\n%2")
                    .arg(m_port).arg(m_extra).toUtf8());
        f.close();
        m_process = std::make_unique<SpawnedProcess>(
            program(), QStringList{QStringLiteral("-c"), conf},
            m_dir.filePath(QStringLiteral("mosquitto.log")));
        if (!m_process->started())
            return false;
        return waitFor([this] {
            QTcpSocket s;
            s.connectToHost(QHostAddress::LocalHost, static_cast<quint16>(m_port));
            return s.waitForConnected(100);
        }, 5000);
    }

    void stop() { m_process.reset(); }

    QString output() const { return m_process ? m_process->output() : QString(); }

private:
    int m_port;
    QString m_extra;
    QTemporaryDir m_dir;
    std::unique_ptr<SpawnedProcess> m_process;
};

struct ReceivedMessage {
    QString topic;
    QByteArray payload;
    int qos = 0;
    bool retain = false;
};

/// Subscribes to every topic ("#") and keeps what arrives (thread-safe).
class Subscriber {
public:
    explicit Subscriber(int port) {
        mosquitto_lib_init();
        m_mosq = mosquitto_new(nullptr, true, this);
        mosquitto_connect_callback_set(m_mosq, [](mosquitto *m, void *obj, int rc) {
            if (rc == 0) {
                mosquitto_subscribe(m, nullptr, "#", 2);
            }
            static_cast<Subscriber *>(obj)->m_connected = rc == 0;
        });
        mosquitto_subscribe_callback_set(m_mosq, [](mosquitto *, void *obj, int, int, const int *) {
            static_cast<Subscriber *>(obj)->m_subscribed = true;
        });
        mosquitto_message_callback_set(m_mosq, [](mosquitto *, void *obj, const mosquitto_message *msg) {
            auto *self = static_cast<Subscriber *>(obj);
            std::lock_guard lock(self->m_mutex);
            self->m_messages.push_back({QString::fromUtf8(msg->topic),
                                        QByteArray(static_cast<const char *>(msg->payload), msg->payloadlen),
                                        msg->qos, msg->retain});
        });
        mosquitto_connect(m_mosq, "127.0.0.1", port, 30);
        mosquitto_loop_start(m_mosq);
    }
    ~Subscriber() {
        mosquitto_disconnect(m_mosq);
        mosquitto_loop_stop(m_mosq, true);
        mosquitto_destroy(m_mosq);
    }
    bool waitSubscribed() { return waitFor([this] { return m_subscribed.load(); }, 5000); }
    std::vector<ReceivedMessage> messages() {
        std::lock_guard lock(m_mutex);
        return m_messages;
    }
    bool waitCount(size_t n, int timeoutMs = 5000) {
        return waitFor([&] { return messages().size() >= n; }, timeoutMs);
    }

private:
    mosquitto *m_mosq = nullptr;
    std::atomic<bool> m_connected{false};
    std::atomic<bool> m_subscribed{false};
    std::mutex m_mutex;
    std::vector<ReceivedMessage> m_messages;
};

} // namespace testing_env
