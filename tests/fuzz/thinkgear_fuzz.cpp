// SPDX-License-Identifier: GPL-3.0-or-later
// ThinkGear serial stream (plugins/mindwave): the bytes a headset or dongle sends, in reads
// of any size, through the parser and the command logic the handler runs.
#include "fuzzinput.h"
#include "mindwavecommands.h"
#include "thinkgearparser.h"

#include <algorithm>
#include <vector>

using namespace quadrobot::mindwave;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
    if (size == 0)
        return 0;
    // The first byte picks the read size, as the serial port hands over 1..32 bytes per
    // readyRead: the parser must give the same packets however the stream is torn.
    const std::size_t chunk = 1 + data[0] % 32;
    ++data;
    --size;

    ThinkGearParser whole;
    const auto wholePackets = whole.feed(QByteArrayView(data, static_cast<qsizetype>(size)));

    ThinkGearParser torn;
    MindWaveCommandLogic logic;
    std::vector<ThinkGearPacket> tornPackets;
    std::int64_t nowMs = 0;
    for (std::size_t at = 0; at < size; at += chunk) {
        const std::size_t n = std::min(chunk, size - at);
        const std::size_t before = tornPackets.size();
        torn.feed(QByteArrayView(data + at, static_cast<qsizetype>(n)), tornPackets);
        for (std::size_t i = before; i < tornPackets.size(); ++i) {
            nowMs += 2; // 512 packets/s
            logic.process(tornPackets[i], nowMs);
        }
    }
    if (tornPackets.size() != wholePackets.size())
        quadrobot::fuzz::fail("packet count depends on how the stream is split");
    if (torn.stats().checksumErrors != whole.stats().checksumErrors)
        quadrobot::fuzz::fail("checksum errors depend on how the stream is split");
    for (const auto &p : wholePackets) {
        if (p.attention && (*p.attention < 0 || *p.attention > 255))
            quadrobot::fuzz::fail("attention outside one byte");
    }

    // A payload on its own, as decodePayload is public.
    if (size <= static_cast<std::size_t>(ThinkGearParser::kMaxPayload))
        ThinkGearParser::decodePayload(data, static_cast<int>(size));
    return 0;
}
