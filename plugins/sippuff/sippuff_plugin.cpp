// SPDX-License-Identifier: GPL-3.0-or-later
#include "sippuff_plugin.h"

#include "sippuffconfig.h"
#include "sippuffhandler.h"

namespace quadrobot::sippuff {

IControlHandler *SipPuffFactory::createHandler(const QString &instanceId, const QVariantMap &params,
                                               QString *error) {
    QString why;
    const auto p = sipPuffParamsFromConfig(params, &why);
    if (!p) {
        if (error)
            *error = QStringLiteral("SipPuff: ") + why;
        return nullptr;
    }
    auto *handler = new SipPuffHandler(*p, createHidapiBackend());
    handler->setInstanceId(instanceId);
    return handler;
}

} // namespace quadrobot::sippuff
