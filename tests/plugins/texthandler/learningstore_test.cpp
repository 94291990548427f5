// SPDX-License-Identifier: GPL-3.0-or-later
#include "learningstore.h"

#include "sqlite_util.h"
#include "test_util.h"

#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

using namespace quadrobot::textpred;
using test::words;

TEST(LearningStore, PersistsAcrossReopen) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("user/medical.db"));
    QString error;
    {
        LearningStore store;
        ASSERT_TRUE(store.open(path, 3, &error)) << error.toStdString();
        ASSERT_TRUE(store.learn({words({"my", "elbow", "hurts"})}, &error));
        ASSERT_TRUE(store.learn({words({"my", "elbow", "is", "sore"})}, &error));
    }
    LearningStore again;
    ASSERT_TRUE(again.open(path, 3, &error));
    const auto m = again.load(&error);
    ASSERT_TRUE(m) << error.toStdString();
    EXPECT_EQ(m->count(words({"my", "elbow"})), 2);
    EXPECT_EQ(m->count(words({"<s>", "my", "elbow"})), 2);
    EXPECT_EQ(m->count(words({"sore"})), 1);
}

TEST(LearningStore, AnInterruptedLearnLeavesTheStoreAsItWas) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("medical.db"));
    QString error;
    {
        LearningStore store;
        ASSERT_TRUE(store.open(path, 3, &error));
        ASSERT_TRUE(store.learn({words({"my", "elbow", "hurts"})}, &error));
    }
    // The child dies inside the transaction, after every row was written but before
    // COMMIT: what a crash or a power cut mid-learn looks like.
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        LearningStore store;
        QString e;
        if (!store.open(path, 3, &e))
            _exit(3);
        store.beforeCommit = [] { _exit(7); };
        store.learn({words({"my", "elbow", "hurts"}), words({"new", "words", "here"})}, &e);
        _exit(0);
    }
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_TRUE(WIFEXITED(status));
    ASSERT_EQ(WEXITSTATUS(status), 7);

    LearningStore store;
    ASSERT_TRUE(store.open(path, 3, &error));
    sql::Database db;
    ASSERT_TRUE(db.open(path, false, true, &error));
    sql::Statement check(db, "PRAGMA integrity_check");
    ASSERT_EQ(check.step(), SQLITE_ROW);
    EXPECT_EQ(check.text(0), "ok");
    const auto m = store.load(&error);
    ASSERT_TRUE(m) << error.toStdString();
    EXPECT_EQ(m->count(words({"my", "elbow"})), 1);
    EXPECT_EQ(m->count(words({"new"})), 0);
}

TEST(LearningStore, UnwritableFolderIsAnError) {
    LearningStore store;
    QString error;
    EXPECT_FALSE(store.open(QStringLiteral("/proc/quadrobot/x.db"), 3, &error));
    EXPECT_FALSE(error.isEmpty());
    EXPECT_FALSE(store.learn({words({"a"})}, &error));
}
