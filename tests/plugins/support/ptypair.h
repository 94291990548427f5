// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>
#include <QString>

namespace quadrobot::testing {

/// A pseudo-terminal pair standing in for a serial device: the code under test opens
/// slavePath() with QSerialPort, the test plays the device on the master side.
class PtyPair {
public:
    PtyPair();
    ~PtyPair();
    PtyPair(const PtyPair &) = delete;
    PtyPair &operator=(const PtyPair &) = delete;

    bool isValid() const { return m_master >= 0; }
    QString slavePath() const { return m_slavePath; }
    int masterFd() const { return m_master; }

    /// Writes all of \a bytes to the master (blocking until the kernel took them).
    bool write(const QByteArray &bytes);
    /// Reads what the code under test wrote, waiting up to \a timeoutMs for the first byte.
    QByteArray read(int timeoutMs = 0);
    /// Closes both ends: the device "goes away" (the slave side sees a hang-up).
    void close();

private:
    int m_master = -1;
    int m_slave = -1;
    QString m_slavePath;
};

} // namespace quadrobot::testing
