// SPDX-License-Identifier: GPL-3.0-or-later
// The configuration switch <logging recordDevices="true">: every device handler whose
// plugin can record does so next to the session log, unless its own "record" says no.
#include "ptypair.h"
#include "qtapp.h"
#include "thinkgearbytes.h"

#include "quadrobot/core/config.h"
#include "quadrobot/core/handlermanager.h"
#include "quadrobot/core/plugincatalog.h"
#include "quadrobot/plugin/eventlog.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace quadrobot;
using namespace quadrobot::testing;

namespace {

QByteArray readAll(const QString &path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

} // namespace

TEST(DeviceRecordingSwitch, LoggingRecordDevicesRecordsEveryDeviceThatCan) {
    ensureApp();
    PtyPair pty;
    ASSERT_TRUE(pty.isValid());
    QTemporaryDir dir;
    const QString configPath = dir.filePath(QStringLiteral("quadrobot.xml"));
    {
        QFile f(configPath);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(QStringLiteral(R"(<?xml version="1.0" encoding="UTF-8"?>
<quadrobot version="1">
    <logging dir="logs" recordDevices="true"/>
    <handlers>
        <handler plugin="MindWave" id="eeg">
            <param name="port" value="%1"/><param name="baud" value="57600"/>
        </handler>
        <handler plugin="MindWave" id="spare">
            <param name="port" value="/dev/nonexistent"/><param name="record" value="false"/>
        </handler>
        <handler plugin="AutoScroll" id="scan"/>
    </handlers>
    <fuser plugin="NaiveFuser"/>
    <screens start="yesno"><screen id="yesno" type="YesNoSelector" questions="A?"/></screens>
</quadrobot>
)")
                    .arg(pty.slavePath())
                    .toUtf8());
    }
    const auto loaded = loadAppConfig(configPath);
    ASSERT_TRUE(loaded.config) << (loaded.errors.isEmpty()
                                       ? std::string()
                                       : loaded.errors.first().toString().toStdString());
    EXPECT_TRUE(loaded.config->logging.recordDevices);

    const QString logs = dir.filePath(QStringLiteral("logs"));
    ASSERT_TRUE(QDir().mkpath(logs));
    ASSERT_TRUE(EventLog::open(QDir(logs).filePath(QStringLiteral("events-1.jsonl")), nullptr));
    PluginCatalog catalog{{QStringLiteral(QUADROBOT_PLUGIN_DIR)}};
    catalog.scan();
    {
        HandlerManager manager(&catalog);
        const auto report = manager.loadHandlers(*loaded.config);
        ASSERT_TRUE(report.errors.isEmpty()) << report.errors.first().toString().toStdString();
        for (const QString &w : report.warnings) // AutoScroll has no "record": not given one
            EXPECT_FALSE(w.contains(QStringLiteral("record"))) << w.toStdString();
        manager.startAll();
        ASSERT_TRUE(pty.write(eSensePacket(0, 20, 20)));
        ASSERT_TRUE(waitUntil([&] {
            return readAll(QDir(logs).filePath(QStringLiteral("devices-1-eeg.jsonl")))
                .contains("\"b64\"");
        }));
    }
    EventLog::close();
    EXPECT_FALSE(QFileInfo::exists(QDir(logs).filePath(QStringLiteral("devices-1-spare.jsonl"))));
    EXPECT_FALSE(QFileInfo::exists(QDir(logs).filePath(QStringLiteral("devices-1-scan.jsonl"))));
    const QByteArray events = readAll(QDir(logs).filePath(QStringLiteral("events-1.jsonl")));
    EXPECT_TRUE(events.contains("\"type\":\"device_recording\"")) << events.constData();
}

TEST(DeviceRecordingSwitch, IsOffUnlessConfigured) {
    EXPECT_FALSE(AppConfig::safeDefault().logging.recordDevices);
    EXPECT_FALSE(LoggingConfig{}.recordDevices);
}
