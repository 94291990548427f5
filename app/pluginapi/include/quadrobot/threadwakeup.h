// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Wakes the thread that owns a ThreadWakeup from any other thread, without Qt's event queue
// (docs/reliability.md "ThreadSanitizer", rows 15, 18). A worker thread that hands data to
// the GUI thread keeps it under its own mutex and calls wake(); the callback then runs on
// the GUI thread and takes the data. A queued signal would do the same, but posting an event
// to another thread grows and moves that thread's posted-event list inside libQt6Core under
// a QMutex (a futex ThreadSanitizer cannot see), which TSan then reports as a race between
// the two threads. Here the only cross-thread act is a write() to an eventfd, which TSan
// models as a release (and the read() as the matching acquire).

#include <QObject>
#include <QSocketNotifier>

#include <sys/eventfd.h>
#include <unistd.h>

#include <cstdint>
#include <functional>
#include <stdexcept>

namespace quadrobot {

class ThreadWakeup {
public:
    /// \a onWake runs on the constructing thread's event loop after one or more wake() calls
    /// (they are merged). Throws std::runtime_error when no eventfd can be made.
    explicit ThreadWakeup(std::function<void()> onWake)
        : m_fd(::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK)), m_onWake(std::move(onWake)) {
        if (m_fd < 0)
            throw std::runtime_error("ThreadWakeup: eventfd() failed");
        m_notifier = new QSocketNotifier(m_fd, QSocketNotifier::Read);
        QObject::connect(m_notifier, &QSocketNotifier::activated, m_notifier, [this] {
            std::uint64_t count = 0;
            // Resets the counter; a wake() after this read makes the fd readable again.
            if (::read(m_fd, &count, sizeof count) == sizeof count)
                m_onWake();
        });
    }
    /// On the constructing thread, after every thread that calls wake() has ended.
    ~ThreadWakeup() {
        delete m_notifier;
        ::close(m_fd);
    }
    ThreadWakeup(const ThreadWakeup &) = delete;
    ThreadWakeup &operator=(const ThreadWakeup &) = delete;

    /// Any thread: the callback will run (once for any number of calls before it does).
    void wake() {
        const std::uint64_t one = 1;
        // Cannot fail short of a bad fd: the counter would have to reach 2^64 - 1 first.
        [[maybe_unused]] const ssize_t written = ::write(m_fd, &one, sizeof one);
    }

private:
    int m_fd;
    std::function<void()> m_onWake;
    QSocketNotifier *m_notifier = nullptr;
};

} // namespace quadrobot
