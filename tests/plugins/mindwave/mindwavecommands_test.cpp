// SPDX-License-Identifier: GPL-3.0-or-later
#include "mindwavecommands.h"

#include "thinkgearbytes.h"

#include <gtest/gtest.h>

#include <random>

using quadrobot::CommandType;
using quadrobot::mindwave::MindWaveCommandLogic;
using quadrobot::mindwave::ThinkGearPacket;
using quadrobot::mindwave::ThinkGearParser;
using namespace quadrobot::testing;

namespace {

ThinkGearPacket eSense(int poor, int attention, int meditation) {
    ThinkGearPacket p;
    p.poorSignal = poor;
    p.attention = attention;
    p.meditation = meditation;
    return p;
}

MindWaveCommandLogic::Params params(int att = 70, int med = 70, int hyst = 10, int refr = 2000) {
    MindWaveCommandLogic::Params p;
    p.attentionThreshold = att;
    p.meditationThreshold = med;
    p.hysteresis = hyst;
    p.refractoryMs = refr;
    return p;
}

} // namespace

TEST(MindWaveCommandLogic, AttentionAboveThresholdSelects) {
    MindWaveCommandLogic logic(params());
    EXPECT_FALSE(logic.process(eSense(0, 40, 20), 0));
    EXPECT_FALSE(logic.process(eSense(0, 69, 20), 1000));
    EXPECT_EQ(logic.process(eSense(0, 70, 20), 2000), CommandType::SelectCurrent);
}

TEST(MindWaveCommandLogic, MeditationAboveThresholdMovesForward) {
    MindWaveCommandLogic logic(params());
    EXPECT_FALSE(logic.process(eSense(0, 20, 30), 0));
    EXPECT_EQ(logic.process(eSense(0, 20, 85), 1000), CommandType::MoveForward);
}

TEST(MindWaveCommandLogic, ThresholdsAreConfigurable) {
    MindWaveCommandLogic logic(params(40, 90));
    EXPECT_FALSE(logic.process(eSense(0, 10, 10), 0));
    EXPECT_FALSE(logic.process(eSense(0, 30, 85), 1000));
    EXPECT_EQ(logic.process(eSense(0, 45, 20), 4000), CommandType::SelectCurrent);
}

TEST(MindWaveCommandLogic, HoldingAttentionHighSelectsOnlyOnce) {
    MindWaveCommandLogic logic(params());
    logic.process(eSense(0, 30, 30), 0);
    int commands = 0;
    for (int s = 1; s <= 20; ++s) // 20 s of attention 80: one deliberate rise
        commands += logic.process(eSense(0, 80, 30), s * 1000) ? 1 : 0;
    EXPECT_EQ(commands, 1);
}

TEST(MindWaveCommandLogic, HysteresisRequiresAClearDropBeforeNextCommand) {
    MindWaveCommandLogic logic(params(70, 70, 10, 0));
    logic.process(eSense(0, 30, 30), 0);
    EXPECT_TRUE(logic.process(eSense(0, 75, 30), 1000));
    EXPECT_FALSE(logic.process(eSense(0, 65, 30), 2000)); // dipped, not below 60
    EXPECT_FALSE(logic.process(eSense(0, 75, 30), 3000));
    EXPECT_FALSE(logic.process(eSense(0, 55, 30), 4000)); // now re-armed
    EXPECT_EQ(logic.process(eSense(0, 72, 30), 5000), CommandType::SelectCurrent);
}

TEST(MindWaveCommandLogic, RefractoryPeriodSeparatesCommands) {
    MindWaveCommandLogic logic(params(70, 70, 10, 3000));
    logic.process(eSense(0, 30, 30), 0);
    EXPECT_EQ(logic.process(eSense(0, 80, 30), 1000), CommandType::SelectCurrent);
    EXPECT_FALSE(logic.process(eSense(0, 30, 90), 2000)) << "meditation within 3 s of a select";
    EXPECT_FALSE(logic.process(eSense(0, 30, 90), 3999));
    EXPECT_EQ(logic.process(eSense(0, 30, 90), 4000), CommandType::MoveForward);
}

TEST(MindWaveCommandLogic, BothCrossingTogetherGiveOneCommand) {
    MindWaveCommandLogic logic(params(70, 70, 10, 1000));
    logic.process(eSense(0, 30, 30), 0);
    EXPECT_EQ(logic.process(eSense(0, 75, 95), 1000), CommandType::MoveForward)
        << "meditation is further above its threshold";
    for (int s = 2; s < 10; ++s)
        EXPECT_FALSE(logic.process(eSense(0, 75, 95), s * 1000)) << "no second command at " << s;
}

TEST(MindWaveCommandLogic, NoCommandsWhileSignalIsPoor) {
    MindWaveCommandLogic logic(params(70, 70, 10, 0));
    logic.process(eSense(0, 30, 30), 0);
    EXPECT_FALSE(logic.process(eSense(26, 90, 90), 1000));
    EXPECT_FALSE(logic.process(eSense(200, 90, 90), 2000));
    // Good again but still high: no command until a fresh rise.
    EXPECT_FALSE(logic.process(eSense(0, 90, 90), 3000));
    EXPECT_FALSE(logic.process(eSense(0, 40, 40), 4000));
    EXPECT_EQ(logic.process(eSense(0, 90, 40), 5000), CommandType::SelectCurrent);
}

TEST(MindWaveCommandLogic, PoorSignalFromEarlierPacketStillGates) {
    MindWaveCommandLogic logic(params(70, 70, 10, 0));
    logic.process(eSense(0, 30, 30), 0);
    logic.process(eSense(51, 30, 30), 500);
    ThinkGearPacket attentionOnly;
    attentionOnly.attention = 99; // no poor-signal row in this packet
    EXPECT_FALSE(logic.process(attentionOnly, 1000));
}

TEST(MindWaveCommandLogic, NoCommandBeforeFirstSignalQualityReport) {
    MindWaveCommandLogic logic(params(70, 70, 10, 0));
    ThinkGearPacket p;
    p.attention = 10;
    logic.process(p, 0);
    p.attention = 90;
    EXPECT_FALSE(logic.process(p, 1000));
}

// Recorded session: time is taken from the 512 Hz raw sample count, as it was recorded.
TEST(MindWaveCommandLogicRecorded, BaselineCommandsRespectEveryRule) {
    const QByteArray bytes = readFile(baselinePath());
    if (bytes.isEmpty())
        GTEST_SKIP() << "recorded stream not found";
    ThinkGearParser parser;
    const auto packets = parser.feed(bytes);
    const auto p = params(60, 60, 10, 2000);
    MindWaveCommandLogic logic(p);
    std::int64_t rawSamples = 0;
    std::int64_t lastCommandMs = -1000000;
    int poor = -1, commands = 0, selects = 0, forwards = 0;
    for (const auto &packet : packets) {
        rawSamples += std::int64_t(packet.raw.size());
        const std::int64_t nowMs = rawSamples * 1000 / 512;
        if (packet.poorSignal)
            poor = *packet.poorSignal;
        const auto command = logic.process(packet, nowMs);
        if (!command)
            continue;
        ++commands;
        EXPECT_EQ(poor, 0) << "command with poor signal at " << nowMs << " ms";
        EXPECT_GE(nowMs - lastCommandMs, p.refractoryMs) << "two commands too close";
        lastCommandMs = nowMs;
        if (*command == CommandType::SelectCurrent) {
            ++selects;
            EXPECT_GE(packet.attention.value_or(0), p.attentionThreshold);
        } else {
            ++forwards;
            EXPECT_EQ(*command, CommandType::MoveForward);
            EXPECT_GE(packet.meditation.value_or(0), p.meditationThreshold);
        }
    }
    // 322 s of a real user at rest: levels do cross 60 now and then, but a command every
    // eSense packet would be a broken hysteresis.
    EXPECT_GT(commands, 0);
    EXPECT_LT(commands, 322 / 5);
    std::printf("baseline: %d commands (%d select, %d forward)\n", commands, selects, forwards);
}

TEST(MindWaveCommandLogicFuzz, RandomBytesNeverProduceCommands) {
    for (unsigned seed : {1u, 2u, 3u, 42u, 2026u}) {
        std::mt19937 rng(seed);
        std::uniform_int_distribution<int> byte(0, 255);
        QByteArray noise(1 << 20, Qt::Uninitialized);
        for (auto &c : noise)
            c = char(byte(rng));
        ThinkGearParser parser;
        MindWaveCommandLogic logic(params(70, 70, 10, 0));
        int commands = 0;
        std::int64_t t = 0;
        // Reads of varying size, like a serial port under load.
        for (qsizetype i = 0; i < noise.size();) {
            const qsizetype n = 1 + byte(rng) % 200;
            for (const auto &packet :
                 parser.feed(QByteArrayView(noise).sliced(i, std::min(n, noise.size() - i))))
                commands += logic.process(packet, t += 10) ? 1 : 0;
            i += n;
        }
        EXPECT_EQ(commands, 0) << "seed " << seed;
        EXPECT_EQ(parser.stats().bytes, std::uint64_t(noise.size()));
    }
}
