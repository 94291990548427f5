// SPDX-License-Identifier: GPL-3.0-or-later
// What the Settings tests share: a QApplication (widgets, offscreen by default), file
// helpers, and a private copy of the shipped config/ folder so saves never touch the
// repository.
#pragma once

#include <QApplication>
#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QFileInfo>
#include <QFont>

#include <gtest/gtest.h>

namespace settings_test {

/// Creates the process's QApplication once. pointSize > 0 sets the application font: the
/// pages are used (and photographed) at a large text size, as a therapist would set it.
inline void ensureWidgetsApp(int pointSize = 0) {
    static int argc = 1;
    static char name[] = "quadrobot_settings_test";
    static char *argv[] = {name, nullptr};
    if (QCoreApplication::instance())
        return;
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    new QApplication(argc, argv);
    if (pointSize > 0) {
        QFont font = QApplication::font();
        font.setPointSize(pointSize);
        QApplication::setFont(font);
    }
}

/// The whole file; a file that cannot be opened fails the test (and gives an empty array).
inline QByteArray readAll(const QString &path) {
    QFile f(path);
    EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << path.toStdString();
    return f.readAll();
}

/// Replaces the file (and creates its folder), as an editor or another program would.
inline void writeAll(const QString &path, const QByteArray &data) {
    QDir().mkpath(QFileInfo(path).absolutePath());
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly | QIODevice::Truncate)) << path.toStdString();
    f.write(data);
}

/// Copies the shipped config/ folder (main file, lists, layouts) into `to`; returns `to`.
inline QString copyShippedConfig(const QString &to) {
    const QDir src(QStringLiteral(QUADROBOT_SOURCE_DIR "/config"));
    QDirIterator it(src.path(), QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString f = it.next();
        const QString target = QDir(to).filePath(src.relativeFilePath(f));
        QDir().mkpath(QFileInfo(target).absolutePath());
        EXPECT_TRUE(QFile::copy(f, target)) << target.toStdString();
    }
    return to;
}

} // namespace settings_test
