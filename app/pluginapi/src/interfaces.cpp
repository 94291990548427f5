// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/plugin/icontrolhandler.h"
#include "quadrobot/plugin/ifuser.h"
#include "quadrobot/plugin/ilogger.h"
#include "quadrobot/plugin/itexthandler.h"

#include <QRegularExpression>

namespace quadrobot {
namespace {

/// Handlers and fusers have the same four command signals; this emits the one for \a command.
template <typename Emitter> void emitCommandSignal(Emitter *emitter, const Command &command) {
    switch (command.type) {
    case CommandType::MoveForward:
        emit emitter->moveForward();
        break;
    case CommandType::MoveBackward:
        emit emitter->moveBackward();
        break;
    case CommandType::SelectCurrent:
        emit emitter->selectCurrent();
        break;
    case CommandType::CursorCoordinates:
        emit emitter->cursorCoordinates(command.point);
        break;
    }
}

} // namespace

IControlHandler::IControlHandler(QObject *parent) : QObject(parent) {}
IControlHandler::~IControlHandler() = default;

void IControlHandler::emitCommand(const Command &command) { emitCommandSignal(this, command); }

void IControlHandler::setHealth(DeviceHealth health, const QString &message) {
    if (health == m_health && message == m_healthMessage)
        return;
    m_health = health;
    m_healthMessage = message;
    emit healthChanged(health, message);
}

IFuser::IFuser(QObject *parent) : QObject(parent) {}
IFuser::~IFuser() = default;

void IFuser::addHandler(IControlHandler *handler) {
    if (!handler || m_handlers.contains(handler))
        return;
    m_handlers.append(handler);
    // One lambda per signal keeps the source: fusers that suppress duplicates or gate
    // unhealthy devices need to know which device a command came from.
    connect(handler, &IControlHandler::moveForward, this,
            [this, handler] { receive(handler, {CommandType::MoveForward, {}}); });
    connect(handler, &IControlHandler::moveBackward, this,
            [this, handler] { receive(handler, {CommandType::MoveBackward, {}}); });
    connect(handler, &IControlHandler::selectCurrent, this,
            [this, handler] { receive(handler, {CommandType::SelectCurrent, {}}); });
    connect(handler, &IControlHandler::cursorCoordinates, this, [this, handler](QPointF p) {
        receive(handler, {CommandType::CursorCoordinates, p});
    });
    connect(handler, &IControlHandler::healthChanged, this,
            [this, handler](DeviceHealth h, const QString &) { healthChanged(handler, h); });
}

void IFuser::removeHandler(IControlHandler *handler) {
    if (!handler)
        return;
    m_handlers.removeAll(handler);
    disconnect(handler, nullptr, this, nullptr);
}

QList<IControlHandler *> IFuser::handlers() const {
    QList<IControlHandler *> list;
    for (const auto &h : m_handlers) {
        if (h)
            list.append(h.data());
    }
    return list;
}

void IFuser::receive(IControlHandler *source, const Command &command) {
    emit commandReceived(source, command);
    fuse(source, command);
}

void IFuser::forward(IControlHandler *source, const Command &command) {
    // The event is announced before the screen reacts, so the stream reads in causal order:
    // command_forwarded, then item_current / item_selected.
    emit commandForwarded(source, command);
    emitCommandSignal(this, command);
}

ITextHandler::ITextHandler(QObject *parent) : QObject(parent) {}
ITextHandler::~ITextHandler() = default;

QString ITextHandler::completion(const QString &text, const QString &prediction) const {
    static const QRegularExpression kPartialWord(QStringLiteral("(\\S*)$"));
    QString result = text;
    const auto match = kPartialWord.match(text);
    result.chop(match.captured(1).size());
    return result + prediction + QLatin1Char(' ');
}

ILogger::~ILogger() = default;

QString logTypeName(LogType type) {
    switch (type) {
    case LogType::Trace:
        return QStringLiteral("trace");
    case LogType::Debug:
        return QStringLiteral("debug");
    case LogType::Info:
        return QStringLiteral("info");
    case LogType::Warning:
        return QStringLiteral("warning");
    case LogType::Error:
        return QStringLiteral("error");
    case LogType::Critical:
        return QStringLiteral("critical");
    }
    return QStringLiteral("info");
}

bool parseLogType(const QString &name, LogType *type) {
    for (LogType t : {LogType::Trace, LogType::Debug, LogType::Info, LogType::Warning,
                      LogType::Error, LogType::Critical}) {
        if (name.compare(logTypeName(t), Qt::CaseInsensitive) == 0) {
            *type = t;
            return true;
        }
    }
    if (name.compare(QLatin1String("warn"), Qt::CaseInsensitive) == 0) {
        *type = LogType::Warning;
        return true;
    }
    return false;
}

} // namespace quadrobot
