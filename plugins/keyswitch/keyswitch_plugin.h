// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "keyswitch.h"

#include "quadrobot/plugin/factory.h"

namespace quadrobot::plugins {

class KeySwitchFactory : public QObject, public IControlHandlerFactory {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID QUADROBOT_ICONTROLHANDLER_IID FILE "keyswitch.json")
    Q_INTERFACES(quadrobot::IControlHandlerFactory)
public:
    IControlHandler *createHandler(const QString &, const QVariantMap &params,
                                   QString *error) override {
        KeySwitch::Params p;
        for (auto [name, list] : {std::pair{"forwardKeys", &p.forwardKeys},
                                  std::pair{"backwardKeys", &p.backwardKeys},
                                  std::pair{"selectKeys", &p.selectKeys}}) {
            QString keyError;
            *list = KeySwitch::parseKeys(params.value(QLatin1String(name)).toString(), &keyError);
            if (!keyError.isEmpty()) {
                *error = QStringLiteral("%1: %2").arg(QLatin1String(name), keyError);
                return nullptr;
            }
        }
        p.forwardButton = KeySwitch::parseButton(params.value(QStringLiteral("forwardButton")).toString());
        p.selectButton = KeySwitch::parseButton(params.value(QStringLiteral("selectButton")).toString());
        p.debounceMs = params.value(QStringLiteral("debounce")).toInt();
        return new KeySwitch(p);
    }
};

} // namespace quadrobot::plugins
