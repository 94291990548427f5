// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/settings/profilestore.h"

#include "quadrobot/core/config.h"
#include "quadrobot/settings/configmodel.h"

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace quadrobot;
using namespace quadrobot::settings;

namespace {

const QString kTemplate = QStringLiteral(QUADROBOT_SOURCE_DIR "/config");

QMap<QString, QByteArray> contents(const QString &folder) {
    QMap<QString, QByteArray> out;
    QDirIterator it(folder, QDir::Files | QDir::Hidden, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        const QString f = it.next();
        QFile file(f);
        file.open(QIODevice::ReadOnly);
        out.insert(QDir(folder).relativeFilePath(f), file.readAll());
    }
    return out;
}

} // namespace

TEST(ProfileStore, CreatesCopiesAndSwitchesProfiles) {
    QTemporaryDir dir;
    ProfileStore store(dir.path());
    QString error;
    EXPECT_TRUE(store.profiles().isEmpty());
    ASSERT_TRUE(store.create(QStringLiteral("Ana"), kTemplate, &error)) << error.toStdString();
    EXPECT_TRUE(loadAppConfig(store.configPath(QStringLiteral("Ana"))).config);
    EXPECT_TRUE(QFile::exists(store.folder(QStringLiteral("Ana")) + QStringLiteral("/lists/main.xml")));
    ASSERT_TRUE(store.copy(QStringLiteral("Ana"), QStringLiteral("Ben 2"), &error));
    EXPECT_EQ(store.profiles(), (QStringList{QStringLiteral("Ana"), QStringLiteral("Ben 2")}));
    EXPECT_FALSE(store.create(QStringLiteral("Ana"), kTemplate, &error)); // exists
    EXPECT_TRUE(error.contains(QStringLiteral("already exists")));
    EXPECT_FALSE(store.create(QStringLiteral("../escape"), kTemplate, &error));
    EXPECT_FALSE(store.create(QStringLiteral(""), kTemplate, &error));

    EXPECT_TRUE(store.current().isEmpty());
    ASSERT_TRUE(store.setCurrent(QStringLiteral("Ben 2"), &error));
    EXPECT_EQ(ProfileStore(dir.path()).current(), QStringLiteral("Ben 2"));
    EXPECT_FALSE(store.setCurrent(QStringLiteral("Nobody"), &error));
    EXPECT_FALSE(store.remove(QStringLiteral("Ben 2"), &error)); // the current one
    EXPECT_TRUE(store.remove(QStringLiteral("Ana"), &error));
    EXPECT_EQ(store.profiles(), QStringList{QStringLiteral("Ben 2")});
}

// Export a customised profile as one file, import it elsewhere: every file identical.
TEST(ProfileStore, ExportImportRoundTrip) {
    QTemporaryDir here;
    QTemporaryDir there;
    ProfileStore a(here.path());
    QString error;
    ASSERT_TRUE(a.create(QStringLiteral("Ana"), kTemplate, &error));
    ConfigModel model;
    ConfigError cerr;
    ASSERT_TRUE(model.load(a.configPath(QStringLiteral("Ana")), &cerr));
    model.setAttribute(QStringLiteral("style"), QStringLiteral("fontSize"), QStringLiteral("72"));
    ASSERT_EQ(model.save(&error), ConfigModel::SaveResult::Saved) << error.toStdString();
    // A binary file (an image) must survive too.
    {
        QDir().mkpath(a.folder(QStringLiteral("Ana")) + QStringLiteral("/images"));
        QFile img(a.folder(QStringLiteral("Ana")) + QStringLiteral("/images/cup.png"));
        ASSERT_TRUE(img.open(QIODevice::WriteOnly));
        img.write(QByteArray("\x89PNG\r\n\x1a\n\0\0\xff", 11));
    }
    const QString bundle = here.filePath(QStringLiteral("ana.quadrobot-profile.json"));
    ASSERT_TRUE(a.exportProfile(QStringLiteral("Ana"), bundle, &error)) << error.toStdString();

    ProfileStore b(there.path());
    const QString name = b.importProfile(bundle, {}, &error);
    ASSERT_EQ(name, QStringLiteral("Ana")) << error.toStdString();
    auto expected = contents(a.folder(QStringLiteral("Ana")));
    expected.remove(QStringLiteral("quadrobot.xml.bak")); // backups stay home
    EXPECT_EQ(contents(b.folder(name)), expected);
    EXPECT_EQ(loadAppConfig(b.configPath(name)).config->style.fontSize, 72);

    // Never over an existing profile; under another name it works.
    EXPECT_TRUE(b.importProfile(bundle, {}, &error).isEmpty());
    EXPECT_TRUE(error.contains(QStringLiteral("already exists")));
    EXPECT_EQ(b.importProfile(bundle, QStringLiteral("Ana copy"), &error), QStringLiteral("Ana copy"));
}

TEST(ProfileStore, RejectsBrokenAndUnsafeBundles) {
    QTemporaryDir dir;
    ProfileStore store(dir.path());
    QString error;
    auto write = [&](const QString &name, const QByteArray &data) {
        QFile f(dir.filePath(name));
        f.open(QIODevice::WriteOnly);
        f.write(data);
        return f.fileName();
    };
    EXPECT_TRUE(store.importProfile(write(QStringLiteral("junk.json"), "not json"), {}, &error).isEmpty());
    EXPECT_TRUE(error.contains(QStringLiteral("JSON error"))) << error.toStdString();

    auto bundle = [](const QString &path) {
        QJsonObject b{{QStringLiteral("format"), QStringLiteral("quadrobot-profile")},
                      {QStringLiteral("version"), 1},
                      {QStringLiteral("name"), QStringLiteral("Evil")},
                      {QStringLiteral("files"),
                       QJsonArray{QJsonObject{{QStringLiteral("path"), QStringLiteral("quadrobot.xml")},
                                              {QStringLiteral("data"), QStringLiteral("PHF1YWRyb2JvdC8+")}},
                                  QJsonObject{{QStringLiteral("path"), path},
                                              {QStringLiteral("data"), QStringLiteral("eA==")}}}}};
        return QJsonDocument(b).toJson();
    };
    for (const char *unsafe : {"../outside.txt", "/etc/passwd", "lists/../../x", "C:/x"}) {
        const QString f = write(QStringLiteral("evil.json"), bundle(QString::fromLatin1(unsafe)));
        EXPECT_TRUE(store.importProfile(f, {}, &error).isEmpty()) << unsafe;
        EXPECT_TRUE(error.contains(QStringLiteral("unsafe"))) << error.toStdString();
    }
    EXPECT_FALSE(QFile::exists(dir.filePath(QStringLiteral("outside.txt"))));
    EXPECT_TRUE(store.profiles().isEmpty());
}
