// SPDX-License-Identifier: GPL-3.0-or-later
#include "sippuffstatemachine.h"

#include <gtest/gtest.h>

using quadrobot::CommandType;
using namespace quadrobot::sippuff;
using Commands = std::vector<CommandType>;

namespace {

/// Drives the machine like a user: breaths of given lengths and gaps, then lets time pass.
class Breather {
public:
    explicit Breather(SipPuffStateMachine &m)
        : m_m(m) {}
    Breather &breath(Breath b, int heldMs, int gapBeforeMs = 0) {
        m_t += gapBeforeMs;
        add(m_m.press(b, m_t));
        m_t += heldMs;
        add(m_m.release(b, m_t));
        return *this;
    }
    Breather &wait(int ms) {
        // Step in 10 ms ticks, like the handler's timer would fire.
        for (int i = 0; i < ms; i += 10)
            add(m_m.advance(m_t += 10));
        return *this;
    }
    Commands commands;
    std::int64_t now() const { return m_t; }

private:
    void add(const Commands &c) { commands.insert(commands.end(), c.begin(), c.end()); }
    SipPuffStateMachine &m_m;
    std::int64_t m_t = 1000;
};

SipPuffTiming timing() {
    return {60, 250, 600};
}

} // namespace

TEST(SipPuffStateMachine, SingleSipMovesForwardAfterTheQuietTime) {
    SipPuffStateMachine m(CommandTable::defaults(), timing());
    Breather u(m);
    u.breath(Breath::Sip, 200);
    EXPECT_TRUE(u.commands.empty()) << "a second sip could still follow";
    EXPECT_EQ(m.state(), SipPuffStateMachine::State::SipState);
    EXPECT_EQ(m.count(), 1);
    ASSERT_TRUE(m.deadline());
    EXPECT_EQ(*m.deadline(), u.now() + 600);
    u.wait(590);
    EXPECT_TRUE(u.commands.empty());
    u.wait(20);
    EXPECT_EQ(u.commands, Commands{CommandType::MoveForward});
    EXPECT_EQ(m.state(), SipPuffStateMachine::State::Neutral);
    EXPECT_EQ(m.count(), 0) << "onExit resets the count";
}

TEST(SipPuffStateMachine, DoubleSipMovesBackward) {
    SipPuffStateMachine m(CommandTable::defaults(), timing());
    Breather u(m);
    u.breath(Breath::Sip, 180).breath(Breath::Sip, 170, 250);
    EXPECT_EQ(u.commands, Commands{CommandType::MoveBackward}) << "2 is the longest sip series";
    u.wait(2000);
    EXPECT_EQ(u.commands.size(), 1u);
}

TEST(SipPuffStateMachine, PuffSelectsAtOnce) {
    SipPuffStateMachine m(CommandTable::defaults(), timing());
    Breather u(m);
    u.breath(Breath::Puff, 200);
    EXPECT_EQ(u.commands, Commands{CommandType::SelectCurrent});
}

TEST(SipPuffStateMachine, PuffLeavesSipStateThroughOnExit) {
    SipPuffStateMachine m(CommandTable::defaults(), timing());
    Breather u(m);
    u.breath(Breath::Sip, 200).breath(Breath::Puff, 250, 400);
    EXPECT_EQ(u.commands, (Commands{CommandType::MoveForward, CommandType::SelectCurrent}));
}

TEST(SipPuffStateMachine, ShortPressIsIgnored) {
    SipPuffStateMachine m(CommandTable::defaults(), timing());
    Breather u(m);
    u.breath(Breath::Puff, 40).wait(1000);
    EXPECT_TRUE(u.commands.empty());
    EXPECT_EQ(m.rejectedShort(), 1);
    u.breath(Breath::Puff, 60);
    EXPECT_EQ(u.commands, Commands{CommandType::SelectCurrent}) << "exactly the acceptance time";
}

TEST(SipPuffStateMachine, ReboundPuffAfterSipIsIgnored) {
    // Thesis 5.2.2: "the device often issued also a Puff command after some Sips".
    SipPuffStateMachine m(CommandTable::defaults(), timing());
    Breather u(m);
    u.breath(Breath::Sip, 200).breath(Breath::Puff, 120, 80).wait(1000);
    EXPECT_EQ(u.commands, Commands{CommandType::MoveForward});
    EXPECT_EQ(m.rejectedDebounce(), 1);
}

TEST(SipPuffStateMachine, PuffAfterTheDebounceTimeCounts) {
    SipPuffStateMachine m(CommandTable::defaults(), timing());
    Breather u(m);
    u.breath(Breath::Sip, 200).breath(Breath::Puff, 120, 250);
    EXPECT_EQ(u.commands, (Commands{CommandType::MoveForward, CommandType::SelectCurrent}));
}

TEST(SipPuffStateMachine, SeriesWithoutCommandIssuesNothing) {
    CommandTable t;
    t.set(Breath::Sip, 1, CommandType::MoveForward);
    t.set(Breath::Sip, 3, CommandType::SelectCurrent);
    SipPuffStateMachine m(t, timing());
    Breather u(m);
    u.breath(Breath::Sip, 150).breath(Breath::Sip, 150, 200).wait(1000);
    EXPECT_TRUE(u.commands.empty()) << "two sips are not configured";
    u.breath(Breath::Sip, 150).breath(Breath::Sip, 150, 200).breath(Breath::Sip, 150, 200);
    EXPECT_EQ(u.commands, Commands{CommandType::SelectCurrent});
}

TEST(SipPuffStateMachine, SlowSipsAreTwoSingles) {
    SipPuffStateMachine m(CommandTable::defaults(), timing());
    Breather u(m);
    u.breath(Breath::Sip, 200).wait(700).breath(Breath::Sip, 200).wait(700);
    EXPECT_EQ(u.commands, (Commands{CommandType::MoveForward, CommandType::MoveForward}));
}

TEST(CommandTable, ParsesConfiguredMapping) {
    QString error;
    const auto t = CommandTable::parse(QStringLiteral("sip1=selectCurrent, puff1 = moveForward,"
                                                      "PUFF2=moveBackward"),
                                       &error);
    ASSERT_TRUE(t) << error.toStdString();
    EXPECT_EQ(t->lookup(Breath::Sip, 1), CommandType::SelectCurrent);
    EXPECT_EQ(t->lookup(Breath::Puff, 2), CommandType::MoveBackward);
    EXPECT_FALSE(t->lookup(Breath::Sip, 2));
    EXPECT_EQ(t->maxCount(Breath::Puff), 2);
    EXPECT_EQ(t->toString(),
              QStringLiteral("sip1=selectCurrent,puff1=moveForward,puff2=moveBackward"));
}

TEST(CommandTable, RejectsBadEntriesNamingThem) {
    QString error;
    EXPECT_FALSE(CommandTable::parse(QStringLiteral("sip1=jump"), &error));
    EXPECT_TRUE(error.contains(QStringLiteral("jump")));
    EXPECT_FALSE(CommandTable::parse(QStringLiteral("blow1=moveForward"), &error));
    EXPECT_TRUE(error.contains(QStringLiteral("blow1")));
    EXPECT_FALSE(CommandTable::parse(QStringLiteral("sip0=moveForward"), &error));
    EXPECT_FALSE(CommandTable::parse(QStringLiteral("sip1=cursorCoordinates"), &error));
    EXPECT_FALSE(CommandTable::parse(QString(), &error));
}
