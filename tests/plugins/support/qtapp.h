// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QCoreApplication>
#include <QElapsedTimer>

#include <functional>

namespace quadrobot::testing {

/// Makes sure a QCoreApplication exists (GoogleTest's main does not create one).
QCoreApplication *ensureApp();

/// Runs the event loop until \a done returns true or \a timeoutMs passes; returns done().
bool waitUntil(const std::function<bool()> &done, int timeoutMs = 5000);

/// Runs the event loop for \a ms milliseconds.
void spin(int ms);

} // namespace quadrobot::testing
