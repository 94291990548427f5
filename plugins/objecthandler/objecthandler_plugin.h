// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "objecthandler.h"

#include "quadrobot/plugin/factory.h"

namespace quadrobot::plugins {

class ObjectHandlerFactory : public QObject, public IControlHandlerFactory {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID QUADROBOT_ICONTROLHANDLER_IID FILE "objecthandler.json")
    Q_INTERFACES(quadrobot::IControlHandlerFactory)
public:
    IControlHandler *createHandler(const QString &, const QVariantMap &params,
                                   QString *error) override {
        ObjectHandler::Params p;
        p.source = params.value(QStringLiteral("source")).toString();
        if (p.source.isEmpty()) {
            if (error)
                *error = QStringLiteral("parameter 'source' (a .pcd file or folder) is empty");
            return nullptr;
        }
        p.loop = params.value(QStringLiteral("loop"), true).toBool();
        p.periodMs = params.value(QStringLiteral("period"), 100).toInt();
        p.modelFolder = params.value(QStringLiteral("models")).toString();
        auto &d = p.detector;
        d.clusterTolerance =
            params.value(QStringLiteral("clusterTolerance"), 0.01).toFloat();
        d.minClusterPoints = params.value(QStringLiteral("minClusterPoints"), 300).toInt();
        d.minHeight = params.value(QStringLiteral("minHeight"), 0.01).toFloat();
        d.planeDistance = params.value(QStringLiteral("planeDistance"), 0.015).toFloat();
        p.projector.calibration = params.value(QStringLiteral("calibration")).toString();
        p.projector.monitor = params.value(QStringLiteral("projectorMonitor"), 1).toInt();
        p.projector.animate = params.value(QStringLiteral("animate"), true).toBool();
        p.projector.meshes = params.value(QStringLiteral("meshes")).toString();
        p.projector.modelFolder = p.modelFolder;
        return new ObjectHandler(p);
    }
};

} // namespace quadrobot::plugins
