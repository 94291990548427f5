// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/plugin/command.h"
#include "thinkgearparser.h"

#include <cstdint>
#include <optional>

namespace quadrobot::mindwave {

/// Tuning of MindWaveCommandLogic.
struct MindWaveCommandParams {
    /// eSense 0..100; attention >= this -> selectCurrent. NeuroSky calls 60-80 "slightly
    /// elevated": 70 needs a deliberate effort but is reachable by untrained users.
    int attentionThreshold = 70;
    /// eSense 0..100; meditation >= this -> moveForward (same scale and reasoning).
    int meditationThreshold = 70;
    /// eSense points: after a command a level must fall below threshold - hysteresis before
    /// it can fire again. The levels jitter by a few points from second to second; 10 is
    /// above that jitter.
    int hysteresis = 10;
    /// ms after any command during which no other command is issued. eSense updates once a
    /// second, so 2 s means at least one update in which the user sees the effect.
    int refractoryMs = 2000;
};

/// Turns eSense levels into GUI commands (thesis 3.5.2): attention above its threshold
/// selects the current item, meditation above its threshold moves forward. Free of any
/// device or clock: the caller passes the time of each packet.
class MindWaveCommandLogic {
public:
    using Params = MindWaveCommandParams;

    explicit MindWaveCommandLogic(Params params = {})
        : m_params(params) {}
    const Params &params() const { return m_params; }

    /// Processes one packet received at \a nowMs (monotonic milliseconds). Returns the
    /// command to issue, if any; never more than one per packet.
    std::optional<CommandType> process(const ThinkGearPacket &packet, std::int64_t nowMs);

    /// Last poor-signal value seen (0 good .. 200 no contact); -1 before the first one.
    int poorSignal() const { return m_poorSignal; }

private:
    struct Channel {
        bool armed = false;
    };
    void updateArming(Channel &channel, int level, int threshold) const;

    Params m_params;
    Channel m_attention;
    Channel m_meditation;
    int m_poorSignal = -1;
    std::optional<std::int64_t> m_lastCommandMs;
};

} // namespace quadrobot::mindwave
