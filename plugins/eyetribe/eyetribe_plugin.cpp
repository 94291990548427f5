// SPDX-License-Identifier: GPL-3.0-or-later
#include "eyetribe_plugin.h"

#include "eyetribehandler.h"

namespace quadrobot::eyetribe {

IControlHandler *EyeTribeFactory::createHandler(const QString &instanceId,
                                                const QVariantMap &params, QString *error) {
    EyeTribeHandler::Params p;
    p.server.host = params.value(QStringLiteral("host"), p.server.host).toString().trimmed();
    const int port = params.value(QStringLiteral("port"), int(p.server.port)).toInt();
    p.smoothing = params.value(QStringLiteral("smoothing"), p.smoothing).toDouble();
    p.blinkSelect = params.value(QStringLiteral("blinkSelect"), p.blinkSelect).toBool();
    p.blinkMinMs = params.value(QStringLiteral("blinkMin"), p.blinkMinMs).toInt();
    p.blinkMaxMs = params.value(QStringLiteral("blinkMax"), p.blinkMaxMs).toInt();
    p.noGazeWarningMs = params.value(QStringLiteral("noGazeWarning"), p.noGazeWarningMs).toInt();
    p.stream = devicekit::DeviceStreamOptions::fromParams(params);
    const auto refuse = [error](const QString &why) -> IControlHandler * {
        if (error)
            *error = QStringLiteral("EyeTribe: ") + why;
        return nullptr;
    };
    if (p.server.host.isEmpty())
        return refuse(QStringLiteral("host is empty"));
    if (port < 1 || port > 65535)
        return refuse(QStringLiteral("port %1 is not a TCP port").arg(port));
    if (p.blinkMinMs >= p.blinkMaxMs)
        return refuse(QStringLiteral("blinkMin (%1 ms) must be shorter than blinkMax (%2 ms)")
                          .arg(p.blinkMinMs)
                          .arg(p.blinkMaxMs));
    if (p.smoothing < 0.0 || p.smoothing >= 1.0)
        return refuse(QStringLiteral("smoothing must be at least 0 and below 1"));
    p.server.port = static_cast<quint16>(port);
    auto *handler = new EyeTribeHandler(p);
    handler->setInstanceId(instanceId);
    return handler;
}

} // namespace quadrobot::eyetribe
