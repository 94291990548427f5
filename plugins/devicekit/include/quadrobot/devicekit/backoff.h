// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

namespace quadrobot::devicekit {

/// Exponential reconnect back-off: the delay before the next attempt to open a device,
/// in milliseconds, doubling from \a initialMs up to \a maximumMs; reset() after success.
class Backoff {
public:
    explicit Backoff(int initialMs = kInitialMs, int maximumMs = kMaximumMs);

    /// The delay to wait before the next attempt (ms); each call doubles the following one.
    int nextDelayMs();
    /// The delay nextDelayMs() will return, without advancing (ms).
    int peekDelayMs() const { return m_nextMs; }
    /// Number of attempts since the last reset().
    int attempts() const { return m_attempts; }
    void reset();

    /// A device that was unplugged for a moment comes back within half a second of the
    /// first retry; 8 s at most keeps a replugged device usable within one breath of waiting
    /// while not flooding the log with one failure line per second for an absent device.
    static constexpr int kInitialMs = 500;
    static constexpr int kMaximumMs = 8000;

private:
    int m_initialMs;
    int m_maximumMs;
    int m_nextMs;
    int m_attempts = 0;
};

} // namespace quadrobot::devicekit
