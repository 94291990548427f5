// SPDX-License-Identifier: GPL-3.0-or-later
#include "thinkgearparser.h"

#include <algorithm>

namespace quadrobot::mindwave {

namespace {
constexpr std::uint8_t kPoorSignal = 0x02;
constexpr std::uint8_t kHeartRate = 0x03;
constexpr std::uint8_t kAttention = 0x04;
constexpr std::uint8_t kMeditation = 0x05;
constexpr std::uint8_t kBlink = 0x16;
constexpr std::uint8_t kRaw = 0x80;
constexpr std::uint8_t kAsicBands = 0x83;
constexpr std::uint8_t kFirstMultiByte = 0x80;
constexpr int kBandCount = 8;
constexpr int kBandBytes = 3;
} // namespace

std::uint8_t ThinkGearParser::checksum(const std::uint8_t *payload, int length) {
    unsigned sum = 0;
    for (int i = 0; i < length; ++i)
        sum += payload[i];
    return static_cast<std::uint8_t>(~sum & 0xFFu);
}

std::optional<ThinkGearPacket> ThinkGearParser::decodePayload(const std::uint8_t *payload,
                                                              int length) {
    ThinkGearPacket packet;
    int i = 0;
    while (i < length) {
        // Extended code level: each leading 0x55 raises it by one. No extended codes are
        // defined by NeuroSky yet; such rows are skipped by length like unknown codes.
        int level = 0;
        while (i < length && payload[i] == kExcode) {
            ++level;
            ++i;
        }
        if (i >= length)
            return std::nullopt;
        const std::uint8_t code = payload[i++];
        int valueLength = 1;
        if (code >= kFirstMultiByte) {
            if (i >= length)
                return std::nullopt;
            valueLength = payload[i++];
        }
        if (i + valueLength > length)
            return std::nullopt;
        const std::uint8_t *v = payload + i;
        i += valueLength;
        if (level != 0) {
            ++packet.unknownRows;
            continue;
        }
        switch (code) {
        case kPoorSignal:
            packet.poorSignal = v[0];
            break;
        case kHeartRate:
            packet.heartRate = v[0];
            break;
        case kAttention:
            packet.attention = v[0];
            break;
        case kMeditation:
            packet.meditation = v[0];
            break;
        case kBlink:
            packet.blinkStrength = v[0];
            break;
        case kRaw:
            if (valueLength == 2) {
                // Big-endian two's complement (ThinkGear spec: "first byte is the high
                // byte"); several ports get this backwards and see noise.
                packet.raw.push_back(
                    static_cast<std::int16_t>(static_cast<std::uint16_t>((v[0] << 8) | v[1])));
            } else {
                ++packet.unknownRows;
            }
            break;
        case kAsicBands:
            if (valueLength == kBandCount * kBandBytes) {
                std::array<std::uint32_t, kBandCount> bands{};
                for (int b = 0; b < kBandCount; ++b) {
                    const std::uint8_t *p = v + b * kBandBytes;
                    bands[b] = (std::uint32_t{p[0]} << 16) | (std::uint32_t{p[1]} << 8) | p[2];
                }
                packet.bands = bands;
            } else {
                ++packet.unknownRows;
            }
            break;
        case 0xD0:
        case 0xD1:
        case 0xD2:
        case 0xD3:
        case 0xD4:
            packet.dongleStatus = static_cast<DongleStatus>(code);
            packet.dongleData.assign(v, v + valueLength);
            break;
        default:
            ++packet.unknownRows;
            break;
        }
    }
    return packet;
}

void ThinkGearParser::feed(QByteArrayView bytes, std::vector<ThinkGearPacket> &out) {
    m_stats.bytes += static_cast<std::uint64_t>(bytes.size());
    for (const char c : bytes)
        step(static_cast<std::uint8_t>(c), out);
}

void ThinkGearParser::step(std::uint8_t b, std::vector<ThinkGearPacket> &out) {
    switch (m_state) {
    case State::Sync1:
        if (b == kSync)
            m_state = State::Sync2;
        else
            ++m_stats.skippedBytes;
        break;
    case State::Sync2:
        if (b == kSync) {
            m_state = State::Length;
        } else {
            m_stats.skippedBytes += 2;
            m_state = State::Sync1;
        }
        break;
    case State::Length:
        if (b == kSync) {
            // Spec: "PLENGTH == 0xAA: re-read" - a third SYNC, we are still in the sync run
            // and the next byte is the length.
            ++m_stats.skippedBytes;
        } else if (b > kMaxPayload) {
            ++m_stats.oversizeLengths;
            m_stats.skippedBytes += 3;
            m_state = State::Sync1;
        } else {
            m_length = b;
            m_filled = 0;
            m_state = m_length == 0 ? State::Checksum : State::Payload;
        }
        break;
    case State::Payload:
        m_payload[static_cast<std::size_t>(m_filled++)] = b;
        if (m_filled == m_length)
            m_state = State::Checksum;
        break;
    case State::Checksum:
        m_state = State::Sync1;
        if (b != checksum(m_payload.data(), m_length)) {
            // The spec says drop the whole packet: a flipped bit in a raw sample is harmless,
            // but one in an attention value could fire a command.
            ++m_stats.checksumErrors;
            // A truncated packet (a byte lost on the wire) swallows the start of the next
            // one as its payload. Rescanning what we buffered finds that next SYNC SYNC, so
            // one lost byte costs one packet, not two. Each rescan is shorter than the
            // buffer it came from, so the recursion ends.
            std::array<std::uint8_t, kMaxPayload + 1> replay{};
            const int n = m_length;
            std::copy_n(m_payload.begin(), n, replay.begin());
            replay[static_cast<std::size_t>(n)] = b;
            for (int i = 0; i <= n; ++i)
                step(replay[static_cast<std::size_t>(i)], out);
            break;
        }
        if (auto packet = decodePayload(m_payload.data(), m_length)) {
            ++m_stats.packets;
            out.push_back(std::move(*packet));
        } else {
            ++m_stats.malformed;
        }
        break;
    }
}

std::vector<ThinkGearPacket> ThinkGearParser::feed(QByteArrayView bytes) {
    std::vector<ThinkGearPacket> out;
    feed(bytes, out);
    return out;
}

void ThinkGearParser::reset() {
    m_state = State::Sync1;
    m_length = 0;
    m_filled = 0;
    m_stats = {};
}

} // namespace quadrobot::mindwave
