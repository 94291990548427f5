// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArrayView>

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace quadrobot::mindwave {

/// Status rows the MindWave USB dongle adds to the stream (codes 0xD0-0xD4).
enum class DongleStatus : std::uint8_t {
    HeadsetConnected = 0xD0, ///< paired; value: 2-byte headset id
    HeadsetNotFound = 0xD1,  ///< the requested (or any) headset did not answer
    HeadsetDisconnected = 0xD2,
    RequestDenied = 0xD3,    ///< a command arrived while the dongle was busy
    StandbyOrScanning = 0xD4 ///< value 0x00 standby, 0x01 scanning
};

/// One checksum-valid ThinkGear packet, decoded. Only the rows that were present are set.
struct ThinkGearPacket {
    std::optional<int> poorSignal;    ///< 0x02, 0 (good) .. 200 (no skin contact)
    std::optional<int> heartRate;     ///< 0x03, beats per minute
    std::optional<int> attention;     ///< 0x04, eSense 0..100
    std::optional<int> meditation;    ///< 0x05, eSense 0..100
    std::optional<int> blinkStrength; ///< 0x16, 1..255
    std::vector<std::int16_t> raw;    ///< 0x80, raw EEG samples (ADC units, 512 Hz)
    /// 0x83: delta, theta, lowAlpha, highAlpha, lowBeta, highBeta, lowGamma, midGamma
    /// (unitless ASIC band powers, 24-bit unsigned).
    std::optional<std::array<std::uint32_t, 8>> bands;
    std::optional<DongleStatus> dongleStatus;
    std::vector<std::uint8_t> dongleData; ///< value bytes of the dongle status row
    int unknownRows = 0;                  ///< rows skipped by their length (unknown codes)
};

/// Running totals since construction (or reset()).
struct ThinkGearStats {
    std::uint64_t bytes = 0;           ///< bytes fed
    std::uint64_t packets = 0;         ///< checksum-valid packets returned
    std::uint64_t checksumErrors = 0;  ///< complete packets dropped for a wrong checksum
    std::uint64_t malformed = 0;       ///< valid checksum but rows overrunning the payload
    std::uint64_t oversizeLengths = 0; ///< PLENGTH > 169: resynchronised
    std::uint64_t skippedBytes = 0;    ///< bytes discarded while looking for SYNC SYNC
};

/// Incremental parser of the NeuroSky ThinkGear serial stream
///   SYNC(0xAA) SYNC(0xAA) PLENGTH(0..169) PAYLOAD[PLENGTH] CHKSUM
/// Bytes may arrive split anywhere; feed() keeps a partial packet for the next call.
class ThinkGearParser {
public:
    static constexpr std::uint8_t kSync = 0xAA;
    static constexpr std::uint8_t kExcode = 0x55;
    /// The protocol's maximum payload; a larger PLENGTH means we are not at a packet start.
    static constexpr int kMaxPayload = 169;

    /// Parses \a bytes and appends every complete valid packet to \a out.
    void feed(QByteArrayView bytes, std::vector<ThinkGearPacket> &out);
    std::vector<ThinkGearPacket> feed(QByteArrayView bytes);

    /// Decodes one payload (without SYNC, PLENGTH, CHKSUM). Returns nullopt if a row
    /// overruns the payload.
    static std::optional<ThinkGearPacket> decodePayload(const std::uint8_t *payload, int length);
    /// The checksum of a payload: ones' complement of the low byte of the byte sum.
    static std::uint8_t checksum(const std::uint8_t *payload, int length);

    const ThinkGearStats &stats() const { return m_stats; }
    void reset();

private:
    void step(std::uint8_t byte, std::vector<ThinkGearPacket> &out);

    enum class State { Sync1, Sync2, Length, Payload, Checksum };
    State m_state = State::Sync1;
    int m_length = 0;
    std::array<std::uint8_t, kMaxPayload> m_payload{};
    int m_filled = 0;
    ThinkGearStats m_stats;
};

} // namespace quadrobot::mindwave
