// SPDX-License-Identifier: GPL-3.0-or-later
#include "mindwavecommands.h"

namespace quadrobot::mindwave {

void MindWaveCommandLogic::updateArming(Channel &channel, int level, int threshold) const {
    // A channel arms only once its level has been clearly below the threshold. Without this,
    // a user who holds attention at 75 would select every refractory period (thesis 3.5.2
    // "two or more commands are not issued"): one deliberate rise, one command.
    if (level < threshold - m_params.hysteresis)
        channel.armed = true;
}

std::optional<CommandType> MindWaveCommandLogic::process(const ThinkGearPacket &packet,
                                                         std::int64_t nowMs) {
    if (packet.poorSignal)
        m_poorSignal = *packet.poorSignal;
    if (m_poorSignal > 0) {
        // With poor contact the headset's eSense values are estimates from noise: no
        // command, and the user must show a fresh rise once the signal is good again.
        m_attention.armed = false;
        m_meditation.armed = false;
        return std::nullopt;
    }
    if (m_poorSignal < 0)
        return std::nullopt; // no signal-quality report yet: do not trust the levels

    if (packet.attention)
        updateArming(m_attention, *packet.attention, m_params.attentionThreshold);
    if (packet.meditation)
        updateArming(m_meditation, *packet.meditation, m_params.meditationThreshold);

    const bool attentionFires =
        packet.attention && m_attention.armed && *packet.attention >= m_params.attentionThreshold;
    const bool meditationFires = packet.meditation && m_meditation.armed &&
                                 *packet.meditation >= m_params.meditationThreshold;
    if (!attentionFires && !meditationFires)
        return std::nullopt;
    if (m_lastCommandMs && nowMs - *m_lastCommandMs < m_params.refractoryMs)
        return std::nullopt; // still armed: fires when the refractory period is over

    // Both crossing in the same eSense packet (they update together once a second): only
    // one command, the channel further above its threshold, and both are disarmed so the
    // other does not follow right after the refractory period (thesis 3.5.2).
    CommandType command = CommandType::SelectCurrent;
    if (attentionFires && meditationFires) {
        const int attentionMargin = *packet.attention - m_params.attentionThreshold;
        const int meditationMargin = *packet.meditation - m_params.meditationThreshold;
        command = meditationMargin > attentionMargin ? CommandType::MoveForward
                                                     : CommandType::SelectCurrent;
    } else if (meditationFires) {
        command = CommandType::MoveForward;
    }
    if (packet.attention && *packet.attention >= m_params.attentionThreshold)
        m_attention.armed = false;
    if (packet.meditation && *packet.meditation >= m_params.meditationThreshold)
        m_meditation.armed = false;
    m_lastCommandMs = nowMs;
    return command;
}

} // namespace quadrobot::mindwave
