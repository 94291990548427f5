// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/plugin/factory.h"

namespace quadrobot::plugins {

/// Thesis 3.5.7: every received command is forwarded to the screen unchanged.
class NaiveFuser : public IFuser {
    Q_OBJECT
public:
    using IFuser::IFuser;

protected:
    void fuse(IControlHandler *source, const Command &command) override {
        forward(source, command);
    }
};

class NaiveFuserFactory : public QObject, public IFuserFactory {
    Q_OBJECT
    Q_PLUGIN_METADATA(IID QUADROBOT_IFUSER_IID FILE "naivefuser.json")
    Q_INTERFACES(quadrobot::IFuserFactory)
public:
    IFuser *createFuser(const QVariantMap &, QString *) override { return new NaiveFuser; }
};

} // namespace quadrobot::plugins
