// SPDX-License-Identifier: GPL-3.0-or-later
#include "thinkgearparser.h"

#include "thinkgearbytes.h"

#include <QTextStream>

#include <gtest/gtest.h>

#include <map>

using quadrobot::mindwave::DongleStatus;
using quadrobot::mindwave::ThinkGearPacket;
using quadrobot::mindwave::ThinkGearParser;
using namespace quadrobot::testing;

TEST(ThinkGearParser, DecodesESensePacket) {
    ThinkGearParser parser;
    const auto packets = parser.feed(eSensePacket(0, 63, 41));
    ASSERT_EQ(packets.size(), 1u);
    EXPECT_EQ(packets[0].poorSignal, 0);
    EXPECT_EQ(packets[0].attention, 63);
    EXPECT_EQ(packets[0].meditation, 41);
    EXPECT_EQ(parser.stats().checksumErrors, 0u);
}

TEST(ThinkGearParser, DecodesRawSampleBigEndian) {
    ThinkGearParser parser;
    // 0xFF38 big-endian is -200; read little-endian it would be 0x38FF = 14591.
    const auto packets = parser.feed(thinkGearPacket({0x80, 0x02, 0xFF, 0x38}));
    ASSERT_EQ(packets.size(), 1u);
    ASSERT_EQ(packets[0].raw.size(), 1u);
    EXPECT_EQ(packets[0].raw[0], -200);
    EXPECT_EQ(parser.feed(rawPacket(1234))[0].raw[0], 1234);
}

TEST(ThinkGearParser, DecodesEightBigEndianBandPowers) {
    std::vector<std::uint8_t> payload{0x83, 24};
    for (int b = 0; b < 8; ++b) {
        payload.push_back(0x01);
        payload.push_back(std::uint8_t(b));
        payload.push_back(0xFF);
    }
    ThinkGearParser parser;
    const auto packets = parser.feed(thinkGearPacket(payload));
    ASSERT_EQ(packets.size(), 1u);
    ASSERT_TRUE(packets[0].bands.has_value());
    for (int b = 0; b < 8; ++b)
        EXPECT_EQ((*packets[0].bands)[std::size_t(b)], 0x010000u + 0x100u * unsigned(b) + 0xFFu);
}

TEST(ThinkGearParser, DropsPacketWithBadChecksum) {
    QByteArray bad = eSensePacket(0, 90, 10);
    bad[bad.size() - 1] = char(bad.back() ^ 0x01);
    ThinkGearParser parser;
    const auto packets = parser.feed(bad + eSensePacket(0, 20, 30));
    ASSERT_EQ(packets.size(), 1u) << "the corrupted packet must not reach the command logic";
    EXPECT_EQ(packets[0].attention, 20);
    EXPECT_EQ(parser.stats().checksumErrors, 1u);
}

TEST(ThinkGearParser, DropsPacketWithCorruptedPayloadByte) {
    QByteArray bad = eSensePacket(0, 50, 10);
    bad[6] = char(95); // attention byte flipped on the wire: 50 -> 95 would select
    ThinkGearParser parser;
    EXPECT_TRUE(parser.feed(bad).empty());
    EXPECT_EQ(parser.stats().checksumErrors, 1u);
}

TEST(ThinkGearParser, RereadsLengthWhenItIsSync) {
    // AA AA AA 04 ...: the third AA is still part of the sync run.
    const QByteArray stream = QByteArray(1, char(0xAA)) + rawPacket(-5);
    ThinkGearParser parser;
    const auto packets = parser.feed(stream);
    ASSERT_EQ(packets.size(), 1u);
    EXPECT_EQ(packets[0].raw.at(0), -5);
}

TEST(ThinkGearParser, ResynchronisesAfterOversizeLength) {
    QByteArray stream;
    stream.append(char(0xAA)).append(char(0xAA)).append(char(171)).append("\x01\x02\x03", 3);
    stream += eSensePacket(0, 33, 44);
    ThinkGearParser parser;
    const auto packets = parser.feed(stream);
    ASSERT_EQ(packets.size(), 1u);
    EXPECT_EQ(packets[0].attention, 33);
    EXPECT_EQ(parser.stats().oversizeLengths, 1u);
}

TEST(ThinkGearParser, AcceptsEmptyPayload) {
    ThinkGearParser parser;
    const auto packets = parser.feed(thinkGearPacket({}));
    ASSERT_EQ(packets.size(), 1u);
    EXPECT_FALSE(packets[0].attention.has_value());
}

TEST(ThinkGearParser, SkipsUnknownCodesByTheirLength) {
    // 0x07 (1 value byte), 0x90 with 3 value bytes, 0x55-extended 0x04 (not attention!),
    // then the real attention row must still be found.
    ThinkGearParser parser;
    const auto packets = parser.feed(
        thinkGearPacket({0x07, 0x11, 0x90, 0x03, 0x04, 0x04, 0x04, 0x55, 0x04, 0x63, 0x04, 0x21}));
    ASSERT_EQ(packets.size(), 1u);
    EXPECT_EQ(packets[0].attention, 0x21);
    EXPECT_EQ(packets[0].unknownRows, 3);
}

TEST(ThinkGearParser, CountsRowOverrunningPayloadAsMalformed) {
    ThinkGearParser parser;
    EXPECT_TRUE(parser.feed(thinkGearPacket({0x04, 0x10, 0x80, 0x05, 0x01})).empty());
    EXPECT_EQ(parser.stats().malformed, 1u);
}

TEST(ThinkGearParser, DecodesDongleStatus) {
    ThinkGearParser parser;
    const auto packets = parser.feed(thinkGearPacket({0xD0, 0x02, 0x12, 0x34}) +
                                     thinkGearPacket({0xD4, 0x01, 0x01}));
    ASSERT_EQ(packets.size(), 2u);
    EXPECT_EQ(packets[0].dongleStatus, DongleStatus::HeadsetConnected);
    EXPECT_EQ(packets[0].dongleData, (std::vector<std::uint8_t>{0x12, 0x34}));
    EXPECT_EQ(packets[1].dongleStatus, DongleStatus::StandbyOrScanning);
}

TEST(ThinkGearParser, ReassemblesPacketsSplitAcrossReads) {
    const QByteArray stream = eSensePacket(0, 71, 12) + rawPacket(-2048) + eSensePacket(26, 5, 6);
    ThinkGearParser parser;
    std::vector<ThinkGearPacket> packets;
    for (const char c : stream)
        parser.feed(QByteArrayView(&c, 1), packets);
    ASSERT_EQ(packets.size(), 3u);
    EXPECT_EQ(packets[0].attention, 71);
    EXPECT_EQ(packets[1].raw.at(0), -2048);
    EXPECT_EQ(packets[2].poorSignal, 26);
}

TEST(ThinkGearParser, TruncatedPacketCostsOnlyThatPacket) {
    QByteArray cut = rawPacket(100);
    cut.remove(5, 1); // one byte lost on the wire
    const QByteArray stream = rawPacket(1) + cut + eSensePacket(0, 55, 66) + rawPacket(2);
    ThinkGearParser parser;
    const auto packets = parser.feed(stream);
    ASSERT_EQ(packets.size(), 3u);
    EXPECT_EQ(packets[1].attention, 55) << "the packet right after the truncated one survives";
    EXPECT_EQ(packets[2].raw.at(0), 2);
}

// Recorded data: the real MindWave session (FORMAT.md documents the expected counts).
TEST(ThinkGearParserRecorded, BaselineSessionParsesCompletely) {
    const QByteArray bytes = readFile(baselinePath());
    if (bytes.isEmpty())
        GTEST_SKIP() << "recorded stream not found: " << baselinePath().toStdString();
    ASSERT_EQ(bytes.size(), 1332336);
    ThinkGearParser parser;
    std::vector<ThinkGearPacket> packets;
    parser.feed(bytes, packets);
    EXPECT_EQ(parser.stats().packets, 165415u);
    EXPECT_EQ(packets.size(), 165415u);
    EXPECT_EQ(parser.stats().checksumErrors, 0u);
    EXPECT_EQ(parser.stats().skippedBytes, 0u);
    std::size_t raw = 0, big = 0;
    std::map<int, int> poor;
    int minRaw = 0, maxRaw = 0, maxAttention = -1, maxMeditation = -1;
    for (const auto &p : packets) {
        raw += p.raw.size();
        for (auto s : p.raw) {
            minRaw = std::min<int>(minRaw, s);
            maxRaw = std::max<int>(maxRaw, s);
        }
        if (p.bands) {
            ++big;
            EXPECT_TRUE(p.poorSignal && p.attention && p.meditation);
        }
        if (p.poorSignal)
            ++poor[*p.poorSignal];
        maxAttention = std::max(maxAttention, p.attention.value_or(-1));
        maxMeditation = std::max(maxMeditation, p.meditation.value_or(-1));
    }
    EXPECT_EQ(raw, 165093u);
    EXPECT_EQ(big, 322u);
    EXPECT_EQ(poor[0], 309);
    EXPECT_EQ(poor[200], 9);
    EXPECT_EQ(poor[80], 4);
    // Read little-endian, the samples would spread over the whole int16 range.
    EXPECT_GE(minRaw, -2048);
    EXPECT_LE(maxRaw, 2047);
    EXPECT_LE(maxAttention, 100);
    EXPECT_LE(maxMeditation, 100);
}

TEST(ThinkGearParserRecorded, ReencodedFaturitaSamplesRoundTrip) {
    // Decoded per-sample log (FORMAT.md): re-encode the raw column as 0x80 packets.
    QFile f(QStringLiteral(QUADROBOT_SHARED_DATA_DIR "/devices/mindwave/faturita_blinking.dat"));
    if (!f.open(QIODevice::ReadOnly))
        GTEST_SKIP() << "faturita_blinking.dat not found";
    QTextStream in(&f);
    std::vector<std::int16_t> samples;
    QByteArray stream;
    while (!in.atEnd()) {
        const QStringList cols = in.readLine().split(QLatin1Char(' '), Qt::SkipEmptyParts);
        if (cols.size() < 3)
            continue;
        samples.push_back(std::int16_t(cols[2].toInt()));
        stream += rawPacket(samples.back());
    }
    ASSERT_GT(samples.size(), 6000u);
    ThinkGearParser parser;
    std::vector<std::int16_t> decoded;
    // 64-byte reads, like a USB-serial adapter delivering its buffer.
    for (qsizetype i = 0; i < stream.size(); i += 64) {
        for (const auto &p : parser.feed(
                 QByteArrayView(stream).sliced(i, std::min<qsizetype>(64, stream.size() - i))))
            decoded.insert(decoded.end(), p.raw.begin(), p.raw.end());
    }
    EXPECT_EQ(decoded, samples);
}
