// SPDX-License-Identifier: GPL-3.0-or-later
// The SipPuff handler end to end: recorded report sequences through the hidapi seam, read
// on the handler's worker thread, commands and health observed on its signals.
#include "sippuffhandler.h"

#include "fakehid.h"
#include "qtapp.h"
#include "quadrobot/plugin/log.h"

#include <QCoreApplication>
#include <QThread>

#include <spdlog/sinks/ringbuffer_sink.h>

#include <gtest/gtest.h>

using quadrobot::CommandType;
using quadrobot::DeviceHealth;
using quadrobot::IControlHandler;
using namespace quadrobot::sippuff;
using namespace quadrobot::testing;

namespace {

class SipPuffHandlerTest : public ::testing::Test {
protected:
    void SetUp() override {
        ensureApp();
        m_shared = std::make_shared<FakeHidBackend::Shared>();
        m_shared->devices = {FakeHidBackend::keyboard(), FakeHidBackend::breeze()};
        m_params.match.vendorId = 0x1234;
        m_params.match.productId = 0x0b12;
        m_params.backoffInitialMs = 30;
        m_params.backoffMaximumMs = 100;
    }

    std::unique_ptr<SipPuffHandler> makeHandler() {
        auto h =
            std::make_unique<SipPuffHandler>(m_params, std::make_shared<FakeHidBackend>(m_shared));
        QObject::connect(h.get(), &IControlHandler::moveForward,
                         [this] { m_commands.push_back(CommandType::MoveForward); });
        QObject::connect(h.get(), &IControlHandler::moveBackward,
                         [this] { m_commands.push_back(CommandType::MoveBackward); });
        QObject::connect(h.get(), &IControlHandler::selectCurrent,
                         [this] { m_commands.push_back(CommandType::SelectCurrent); });
        return h;
    }

    void play(const QString &file) {
        auto reports = loadReports(file);
        ASSERT_FALSE(reports.empty()) << file.toStdString();
        std::lock_guard lock(m_shared->mutex);
        m_shared->pending.insert(m_shared->pending.end(), reports.begin(), reports.end());
    }

    /// Runs the event loop until the fake device delivered everything and the quiet time
    /// of the last series has passed.
    void playAndSettle(SipPuffHandler &h, const QString &file) {
        const int before = m_shared->delivered;
        const auto n = int(loadReports(file).size());
        play(file);
        ASSERT_TRUE(waitUntil([&] { return m_shared->delivered == before + n; }, 10000));
        spin(m_params.timing.quietMs + 150);
        (void)h;
    }

    std::shared_ptr<FakeHidBackend::Shared> m_shared;
    SipPuffHandler::Params m_params;
    std::vector<CommandType> m_commands;
};

} // namespace

TEST_F(SipPuffHandlerTest, OpensTheMatchingDeviceAndReportsConnected) {
    auto h = makeHandler();
    h->start();
    ASSERT_TRUE(waitUntil([&] { return h->health() == DeviceHealth::Connected; }));
    EXPECT_TRUE(h->healthMessage().contains(QStringLiteral("Sip/Puff Breeze")));
    EXPECT_TRUE(h->healthMessage().contains(QStringLiteral("/dev/hidraw7")));
}

TEST_F(SipPuffHandlerTest, SingleSipMovesForward) {
    auto h = makeHandler();
    h->start();
    ASSERT_TRUE(waitUntil([&] { return h->health() == DeviceHealth::Connected; }));
    playAndSettle(*h, QStringLiteral("single_sip.txt"));
    EXPECT_EQ(m_commands, std::vector{CommandType::MoveForward});
}

TEST_F(SipPuffHandlerTest, DoubleSipMovesBackward) {
    auto h = makeHandler();
    h->start();
    playAndSettle(*h, QStringLiteral("double_sip.txt"));
    EXPECT_EQ(m_commands, std::vector{CommandType::MoveBackward});
}

TEST_F(SipPuffHandlerTest, SipThenPuffMovesThenSelects) {
    auto h = makeHandler();
    h->start();
    playAndSettle(*h, QStringLiteral("sip_then_puff.txt"));
    EXPECT_EQ(m_commands, (std::vector{CommandType::MoveForward, CommandType::SelectCurrent}));
}

TEST_F(SipPuffHandlerTest, NoiseTwitchAndReboundPuffAreIgnored) {
    auto h = makeHandler();
    h->start();
    playAndSettle(*h, QStringLiteral("noisy_sip.txt"));
    EXPECT_EQ(m_commands, std::vector{CommandType::MoveForward});
    EXPECT_EQ(h->stateMachine().rejectedShort(), 1);
    EXPECT_EQ(h->stateMachine().rejectedDebounce(), 1);
}

TEST_F(SipPuffHandlerTest, ConfiguredTableAndButtonsAreUsed) {
    m_params.layout.sipMask = 0x02; // this user's device sends sips as the right button
    m_params.layout.puffMask = 0x01;
    QString error;
    m_params.table =
        *CommandTable::parse(QStringLiteral("puff1=selectCurrent,sip1=moveBackward"), &error);
    auto h = makeHandler();
    h->start();
    playAndSettle(*h, QStringLiteral("puff.txt")); // right button: a sip for this user
    EXPECT_EQ(m_commands, std::vector{CommandType::MoveBackward});
}

TEST_F(SipPuffHandlerTest, NoMatchingDeviceListsCandidatesInTheLog) {
    auto sink = std::make_shared<spdlog::sinks::ringbuffer_sink_mt>(64);
    auto logger = quadrobot::log::get("plugins.sippuff");
    logger->sinks().push_back(sink);
    m_params.match.productId = 0x9999;
    auto h = makeHandler();
    h->start();
    ASSERT_TRUE(waitUntil([&] { return h->health() == DeviceHealth::Unavailable; }));
    EXPECT_TRUE(h->healthMessage().contains(QStringLiteral("0x1234:0x9999")));
    EXPECT_TRUE(h->healthMessage().contains(QStringLiteral("not found")));
    spin(200); // several retries: the candidates are logged once
    h->stop();
    logger->sinks().pop_back();
    int breeze = 0, keyboard = 0;
    for (const auto &line : sink->last_formatted()) {
        breeze +=
            line.find("0x1234:0x0b12 Origin Instruments Sip/Puff Breeze") != std::string::npos;
        keyboard += line.find("0x046d:0xc31c Logitech USB Keyboard") != std::string::npos;
    }
    EXPECT_EQ(breeze, 1);
    EXPECT_EQ(keyboard, 1);
    EXPECT_TRUE(m_commands.empty());
}

TEST_F(SipPuffHandlerTest, EmptyMatchOpensNothing) {
    m_params.match = {};
    auto h = makeHandler();
    h->start();
    ASSERT_TRUE(waitUntil([&] { return h->health() == DeviceHealth::Unavailable; }));
    EXPECT_EQ(m_shared->opens, 0) << "never grab an arbitrary mouse";
}

TEST_F(SipPuffHandlerTest, UnplugIsLostAndReplugReconnects) {
    auto h = makeHandler();
    h->start();
    ASSERT_TRUE(waitUntil([&] { return h->health() == DeviceHealth::Connected; }));
    {
        // Unplugged in the middle of a sip: its release never arrives.
        std::lock_guard lock(m_shared->mutex);
        m_shared->pending.push_back({0, QByteArray("\x01\x00\x00\x00", 4)});
    }
    ASSERT_TRUE(waitUntil([&] { return m_shared->delivered == 1; }));
    m_shared->unplugged = true;
    ASSERT_TRUE(waitUntil([&] { return h->health() == DeviceHealth::Lost; }));
    EXPECT_TRUE(h->healthMessage().contains(QStringLiteral("unplugged")));
    spin(150);
    EXPECT_NE(h->health(), DeviceHealth::Connected);
    m_shared->unplugged = false;
    ASSERT_TRUE(waitUntil([&] { return h->health() == DeviceHealth::Connected; }, 3000));
    EXPECT_GE(m_shared->opens, 2);
    playAndSettle(*h, QStringLiteral("puff.txt"));
    EXPECT_EQ(m_commands, std::vector{CommandType::SelectCurrent})
        << "the half sip before the unplug does not count";
}

TEST_F(SipPuffHandlerTest, StopEndsTheWorkerPromptly) {
    auto h = makeHandler();
    h->start();
    ASSERT_TRUE(waitUntil([&] { return h->health() == DeviceHealth::Connected; }));
    QElapsedTimer t;
    t.start();
    h->stop();
    EXPECT_LT(t.elapsed(), 500);
}

// The reader's worker hands a burst of reports to the UI thread (a queue under the reader's
// mutex, docs/reliability.md "ThreadSanitizer"): every report arrives, in the order the
// device sent it, with its own bytes, and on the UI thread, where the state machine lives.
TEST_F(SipPuffHandlerTest, ABurstOfReportsArrivesWholeInOrderOnTheUiThread) {
    // 200 reports with no delay: far faster than a person can sip and puff, so that the
    // worker queues many while the UI thread is still busy with earlier ones.
    constexpr int kReports = 200;
    {
        std::lock_guard lock(m_shared->mutex);
        for (int i = 0; i < kReports; ++i)
            m_shared->pending.push_back({0, QByteArray(1, char(i)).append(3, '\0')});
    }
    HidReader reader(std::make_shared<FakeHidBackend>(m_shared), m_params.match, 30, 100);
    std::vector<int> seen;
    bool allOnUiThread = true;
    QObject::connect(&reader, &HidReader::reportReceived,
                     [&](const QByteArray &report, qint64) {
                         allOnUiThread = allOnUiThread &&
                                         QThread::currentThread() == qApp->thread();
                         seen.push_back(static_cast<unsigned char>(report.at(0)));
                     });
    reader.start();
    ASSERT_TRUE(waitUntil([&] { return int(seen.size()) == kReports; }, 10000)) << seen.size();
    reader.stop();
    EXPECT_TRUE(allOnUiThread);
    for (int i = 0; i < kReports; ++i)
        ASSERT_EQ(seen[size_t(i)], i) << "report " << i;
}
