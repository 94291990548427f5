// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/plugin/factory.h"

namespace quadrobot::textpred {

/// Plugin root object: makes TextHandlers from the configured parameters (texthandler.json).
class TextHandlerFactory : public QObject, public ITextHandlerFactory {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID QUADROBOT_ITEXTHANDLER_IID FILE "texthandler.json")
    Q_INTERFACES(quadrobot::ITextHandlerFactory)
public:
    ITextHandler *createTextHandler(const QVariantMap &params, QString *error) override;
};

} // namespace quadrobot::textpred
