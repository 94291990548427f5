// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// ThreadSanitizer annotations for hand-overs that happen inside Qt (docs/reliability.md
// "ThreadSanitizer"). Debian's libQt6Core is not built with TSan and its QMutex and
// QWaitCondition use futexes directly, so TSan cannot see that QThread::wait() returning
// comes after everything the thread did. These functions make such an edge visible at the
// exact place in our code where it exists; in a build without TSan they are empty inline
// functions and compile to nothing.

#include <QObject>
#include <QThread>

#if defined(__SANITIZE_THREAD__)
#define QUADROBOT_TSAN 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define QUADROBOT_TSAN 1
#endif
#endif

#ifdef QUADROBOT_TSAN
#include <sanitizer/tsan_interface.h>
#endif

namespace quadrobot::tsan {

/// Everything this thread did so far happens before a later acquire() of the same \a key
/// on any thread. The key is only an address; nothing is read or written there.
inline void release(const void *key) noexcept {
#ifdef QUADROBOT_TSAN
    __tsan_release(const_cast<void *>(key));
#else
    static_cast<void>(key);
#endif
}

/// Pairs with the release() calls of the same \a key that really came before this point.
inline void acquire(const void *key) noexcept {
#ifdef QUADROBOT_TSAN
    __tsan_acquire(const_cast<void *>(key));
#else
    static_cast<void>(key);
#endif
}

/// Call once before \a thread starts: when its event loop has ended, the thread's last act
/// that we can hook, the finished() signal (emitted in the thread itself, so this
/// DirectConnection runs there), is a release() on \a thread. Objects moved to the thread
/// are therefore deleted by their owner after wait(), not by deleteLater() on finished:
/// Qt runs those deferred deletes after finished(), where no annotation can follow them.
/// With a \a context (an object living in the thread, connected to finished() before
/// this), the connection goes away with it and comes after that object's own slots.
inline void releaseOnFinish(QThread &thread, QObject *context = nullptr) {
    QObject::connect(&thread, &QThread::finished, context ? context : &thread,
                     [t = &thread] { release(t); }, Qt::DirectConnection);
}

/// QThread::wait() plus the acquire() pairing with releaseOnFinish(): after it returns,
/// TSan knows that everything the thread did came first (what wait() guarantees).
inline bool wait(QThread &thread) {
    const bool finished = thread.wait();
    if (finished)
        acquire(&thread);
    return finished;
}

} // namespace quadrobot::tsan
