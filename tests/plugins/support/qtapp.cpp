// SPDX-License-Identifier: GPL-3.0-or-later
#include "qtapp.h"

#include <QThread>

#include <memory>

namespace quadrobot::testing {

QCoreApplication *ensureApp() {
    if (auto *app = QCoreApplication::instance())
        return app;
    static int argc = 1;
    static char name[] = "device_test";
    static char *argv[] = {name, nullptr};
    static std::unique_ptr<QCoreApplication> app = std::make_unique<QCoreApplication>(argc, argv);
    return app.get();
}

bool waitUntil(const std::function<bool()> &done, int timeoutMs) {
    ensureApp();
    QElapsedTimer t;
    t.start();
    while (!done()) {
        if (t.elapsed() > timeoutMs)
            return done();
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
        QThread::usleep(200);
    }
    return true;
}

void spin(int ms) {
    ensureApp();
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < ms) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
        QThread::usleep(200);
    }
}

} // namespace quadrobot::testing
