// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A whole Application for tests: the given <handler> elements, NaiveFuser and one Yes/No
// screen, its configuration and logs in a temporary folder, plugins from the build tree.
#include "quadrobot/core/application.h"

#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <memory>

namespace testing_env {

inline std::unique_ptr<quadrobot::Application> startYesNoApp(const QTemporaryDir &dir,
                                                              const QString &handlers) {
    const QString config = dir.filePath(QStringLiteral("q.xml"));
    QFile f(config);
    EXPECT_TRUE(f.open(QIODevice::WriteOnly));
    f.write(QStringLiteral(R"(<?xml version="1.0"?>
<quadrobot version="1">
  <handlers>%1</handlers>
  <fuser plugin="NaiveFuser"/>
  <screens start="yesno"><screen id="yesno" type="YesNoSelector"/></screens>
</quadrobot>
)")
                .arg(handlers)
                .toUtf8());
    f.close();
    quadrobot::Application::Options o;
    o.configPath = config;
    o.logDir = dir.filePath(QStringLiteral("logs"));
    o.pluginDirs = {QStringLiteral(QUADROBOT_PLUGIN_DIR)};
    auto app = std::make_unique<quadrobot::Application>(o);
    QString fatal;
    EXPECT_TRUE(app->start(&fatal)) << fatal.toStdString();
    return app;
}

} // namespace testing_env
