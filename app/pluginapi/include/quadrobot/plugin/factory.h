// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/plugin/icontrolhandler.h"
#include "quadrobot/plugin/ifuser.h"
#include "quadrobot/plugin/itexthandler.h"

#include <QVariantMap>
#include <QtPlugin>

namespace quadrobot {

/// The root object of a plugin is a factory (KDE KPluginFactory style), so one plugin type
/// can have several configured instances (thesis 3.4, abstract factory). The parameters
/// arrive already checked against the plugin's JSON metadata and completed with defaults;
/// a factory that still cannot use them returns nullptr and says why in *error.
class IControlHandlerFactory {
public:
    virtual ~IControlHandlerFactory() = default;
    virtual IControlHandler *createHandler(const QString &instanceId, const QVariantMap &params,
                                           QString *error) = 0;
};

class IFuserFactory {
public:
    virtual ~IFuserFactory() = default;
    virtual IFuser *createFuser(const QVariantMap &params, QString *error) = 0;
};

class ITextHandlerFactory {
public:
    virtual ~ITextHandlerFactory() = default;
    virtual ITextHandler *createTextHandler(const QVariantMap &params, QString *error) = 0;
};

} // namespace quadrobot

// The factory interfaces carry the IID of what they make: a plugin built against another
// major version of an interface is refused by the loader before it is instantiated.
Q_DECLARE_INTERFACE(quadrobot::IControlHandlerFactory, QUADROBOT_ICONTROLHANDLER_IID)
Q_DECLARE_INTERFACE(quadrobot::IFuserFactory, QUADROBOT_IFUSER_IID)
Q_DECLARE_INTERFACE(quadrobot::ITextHandlerFactory, QUADROBOT_ITEXTHANDLER_IID)
