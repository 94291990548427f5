// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/devicekit/backoff.h"

#include <algorithm>

namespace quadrobot::devicekit {

Backoff::Backoff(int initialMs, int maximumMs)
    : m_initialMs(std::max(1, initialMs))
    , m_maximumMs(std::max(m_initialMs, maximumMs))
    , m_nextMs(m_initialMs) {}

int Backoff::nextDelayMs() {
    const int delay = m_nextMs;
    // Doubling (not a fixed period) because an absent device is usually absent for long:
    // the retries thin out, the first ones come quickly.
    m_nextMs = std::min(m_maximumMs, m_nextMs * 2);
    ++m_attempts;
    return delay;
}

void Backoff::reset() {
    m_nextMs = m_initialMs;
    m_attempts = 0;
}

} // namespace quadrobot::devicekit
