// SPDX-License-Identifier: GPL-3.0-or-later
// openpty() and cfmakeraw() are BSD extensions glibc hides under strict -std=c++20.
#ifndef _DEFAULT_SOURCE
#define _DEFAULT_SOURCE
#endif
#include "ptypair.h"

#include <cerrno>
#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

namespace quadrobot::testing {

PtyPair::PtyPair() {
    char name[256] = {};
    termios raw{};
    cfmakeraw(&raw);
    if (::openpty(&m_master, &m_slave, name, &raw, nullptr) != 0) {
        m_master = m_slave = -1;
        return;
    }
    m_slavePath = QString::fromLocal8Bit(name);
    // The test keeps its own slave fd open until close(): without it, the master sees EIO
    // between the code under test closing and reopening the port.
}

PtyPair::~PtyPair() {
    close();
}

bool PtyPair::write(const QByteArray &bytes) {
    qsizetype done = 0;
    while (done < bytes.size()) {
        const ssize_t n =
            ::write(m_master, bytes.constData() + done, static_cast<size_t>(bytes.size() - done));
        if (n < 0) {
            if (errno == EINTR || errno == EAGAIN)
                continue;
            return false;
        }
        done += n;
    }
    return true;
}

QByteArray PtyPair::read(int timeoutMs) {
    QByteArray out;
    pollfd p{m_master, POLLIN, 0};
    int wait = timeoutMs;
    while (::poll(&p, 1, wait) > 0 && (p.revents & POLLIN)) {
        char buf[4096];
        const ssize_t n = ::read(m_master, buf, sizeof buf);
        if (n <= 0)
            break;
        out.append(buf, n);
        wait = 20; // collect what follows right behind the first bytes
    }
    return out;
}

void PtyPair::close() {
    if (m_slave >= 0)
        ::close(m_slave);
    if (m_master >= 0)
        ::close(m_master);
    m_master = m_slave = -1;
}

} // namespace quadrobot::testing
