// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "autoscroll.h"

#include "quadrobot/plugin/factory.h"

namespace quadrobot::plugins {

class AutoScrollFactory : public QObject, public IControlHandlerFactory {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID QUADROBOT_ICONTROLHANDLER_IID FILE "autoscroll.json")
    Q_INTERFACES(quadrobot::IControlHandlerFactory)
public:
    IControlHandler *createHandler(const QString &, const QVariantMap &params, QString *) override {
        AutoScroll::Params p;
        p.intervalMs = params.value(QStringLiteral("interval")).toInt();
        p.firstItemExtraMs = params.value(QStringLiteral("firstItemExtra")).toInt();
        p.stepsBeforePause = params.value(QStringLiteral("stepsBeforePause")).toInt();
        p.enabled = params.value(QStringLiteral("enabled")).toBool();
        return new AutoScroll(p);
    }
};

} // namespace quadrobot::plugins
