// SPDX-License-Identifier: GPL-3.0-or-later
// A QGuiApplication for GoogleTest programs (offscreen platform, set by CTest).
#pragma once

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QGuiApplication>
#include <QTest>

#include <functional>

namespace testing_env {

inline void ensureApp() {
    static int argc = 1;
    static char name[] = "quadrobot_test";
    static char *argv[] = {name, nullptr};
    if (!QCoreApplication::instance()) {
        if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
            qputenv("QT_QPA_PLATFORM", "offscreen");
        new QGuiApplication(argc, argv);
    }
}

/// Runs the event loop until \a done or \a timeoutMs; returns done().
inline bool waitFor(const std::function<bool()> &done, int timeoutMs = 5000) {
    QElapsedTimer t;
    t.start();
    while (!done() && t.elapsed() < timeoutMs)
        QTest::qWait(5);
    return done();
}

} // namespace testing_env
