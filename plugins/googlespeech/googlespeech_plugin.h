// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "googlespeechparams.h"

#include "quadrobot/plugin/factory.h"

namespace quadrobot::plugins {

class GoogleSpeechFactory : public QObject, public IControlHandlerFactory {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID QUADROBOT_ICONTROLHANDLER_IID FILE "googlespeech.json")
    Q_INTERFACES(quadrobot::IControlHandlerFactory)
public:
    IControlHandler *createHandler(const QString &, const QVariantMap &params,
                                   QString *error) override {
        auto p = googleSpeechParams(params, error);
        if (!p)
            return nullptr;
        return new GoogleSpeechHandler(std::move(*p));
    }
};

} // namespace quadrobot::plugins
