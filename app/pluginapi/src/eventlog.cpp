// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/plugin/eventlog.h"

#include <QDateTime>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonDocument>

#include <map>
#include <memory>
#include <mutex>

namespace quadrobot {
namespace {

struct State {
    std::mutex mutex;
    std::unique_ptr<QFile> file;
    QElapsedTimer clock;
    qint64 seq = 0;
    int nextObserver = 1;
    std::map<int, EventLog::Observer> observers;
    bool writeFailedReported = false;
    State() { clock.start(); }
};

State &state() {
    static State s;
    return s;
}

} // namespace

bool EventLog::open(const QString &path, QString *error) {
    State &s = state();
    std::lock_guard lock(s.mutex);
    auto file = std::make_unique<QFile>(path);
    if (!file->open(QIODevice::WriteOnly | QIODevice::Append | QIODevice::Text)) {
        if (error)
            *error = QStringLiteral("cannot write the event log %1: %2").arg(path, file->errorString());
        return false;
    }
    s.file = std::move(file);
    s.writeFailedReported = false;
    return true;
}

void EventLog::close() {
    State &s = state();
    std::lock_guard lock(s.mutex);
    s.file.reset();
}

QString EventLog::path() {
    State &s = state();
    std::lock_guard lock(s.mutex);
    return s.file ? s.file->fileName() : QString();
}

void EventLog::record(const QString &type, QJsonObject fields) {
    State &s = state();
    std::map<int, Observer> observers;
    {
        std::lock_guard lock(s.mutex);
        fields.insert(QStringLiteral("v"), kFormatVersion);
        fields.insert(QStringLiteral("t"),
                      QDateTime::currentDateTime().toOffsetFromUtc(
                          QDateTime::currentDateTime().offsetFromUtc())
                          .toString(Qt::ISODateWithMs));
        fields.insert(QStringLiteral("ms"), s.clock.elapsed());
        fields.insert(QStringLiteral("seq"), ++s.seq);
        fields.insert(QStringLiteral("type"), type);
        if (s.file) {
            QByteArray line = QJsonDocument(fields).toJson(QJsonDocument::Compact);
            line.append('\n');
            // A full disk must not stop the patient's input: the failure is reported once
            // through the observers (the app shows it) and recording goes on in memory.
            if (s.file->write(line) != line.size() || !s.file->flush()) {
                if (!s.writeFailedReported) {
                    s.writeFailedReported = true;
                    fields.insert(QStringLiteral("write_error"), s.file->errorString());
                }
            }
        }
        observers = s.observers;
    }
    for (auto &[id, observer] : observers)
        observer(fields);
}

int EventLog::addObserver(Observer observer) {
    State &s = state();
    std::lock_guard lock(s.mutex);
    const int id = s.nextObserver++;
    s.observers.emplace(id, std::move(observer));
    return id;
}

void EventLog::removeObserver(int id) {
    State &s = state();
    std::lock_guard lock(s.mutex);
    s.observers.erase(id);
}

} // namespace quadrobot
