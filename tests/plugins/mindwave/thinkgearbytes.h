// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>
#include <QFile>
#include <QString>

#include <cstdint>
#include <vector>

namespace quadrobot::testing {

/// Frames a payload as the headset sends it: AA AA PLENGTH PAYLOAD CHKSUM. The checksum is
/// computed here independently of the parser (spec: ~(sum of payload bytes) & 0xFF).
inline QByteArray thinkGearPacket(const std::vector<std::uint8_t> &payload) {
    QByteArray out;
    out.append(char(0xAA)).append(char(0xAA)).append(char(payload.size()));
    unsigned sum = 0;
    for (auto b : payload) {
        out.append(char(b));
        sum += b;
    }
    out.append(char(~sum & 0xFF));
    return out;
}

/// The once-a-second eSense packet: poor signal, attention, meditation.
inline QByteArray eSensePacket(int poorSignal, int attention, int meditation) {
    return thinkGearPacket({0x02, std::uint8_t(poorSignal), 0x04, std::uint8_t(attention), 0x05,
                            std::uint8_t(meditation)});
}

inline QByteArray rawPacket(std::int16_t sample) {
    const auto u = static_cast<std::uint16_t>(sample);
    return thinkGearPacket({0x80, 0x02, std::uint8_t(u >> 8), std::uint8_t(u & 0xFF)});
}

inline QString baselinePath() {
    return QStringLiteral(QUADROBOT_SHARED_DATA_DIR "/devices/mindwave/akloster_baseline.bytes");
}

inline QByteArray readFile(const QString &path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return f.readAll();
}

} // namespace quadrobot::testing
