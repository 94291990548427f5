// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/plugin/parameter.h"

#include <QJsonDocument>

#include <gtest/gtest.h>

using namespace quadrobot;

namespace {
ParameterSpec spec(const char *json) {
    QString error;
    auto s = ParameterSpec::fromJson(QJsonDocument::fromJson(json).object(), &error);
    EXPECT_TRUE(s) << error.toStdString();
    return s.value_or(ParameterSpec{});
}
} // namespace

TEST(ParameterSpec, ConvertsAndRangeChecksNumbers) {
    const auto s = spec(R"({"name":"interval","type":"int","default":1500,"min":200,"max":60000,"unit":"ms"})");
    QString error;
    EXPECT_EQ(s.convert("800", &error).toInt(), 800);
    EXPECT_FALSE(s.convert("100", &error).isValid());
    EXPECT_EQ(error, "interval: 100 is below the minimum 200 ms");
    EXPECT_FALSE(s.convert("1.5", &error).isValid());
    EXPECT_TRUE(error.contains("whole number"));
}

TEST(ParameterSpec, ChoicesBoolsAndColours) {
    const auto choice = spec(R"({"name":"mode","type":"choice","default":"a","choices":["a","b"]})");
    QString error;
    EXPECT_EQ(choice.convert("b", &error).toString(), "b");
    EXPECT_FALSE(choice.convert("c", &error).isValid());
    EXPECT_TRUE(error.contains("a, b"));
    const auto flag = spec(R"({"name":"loop","type":"bool","default":false})");
    EXPECT_TRUE(flag.convert("yes", &error).toBool());
    EXPECT_FALSE(flag.convert("maybe", &error).isValid());
    const auto colour = spec(R"({"name":"c","type":"color","default":"#ffd400"})");
    EXPECT_FALSE(colour.convert("notacolour", &error).isValid());
}

TEST(ParameterSpec, RejectsBrokenSpecs) {
    QString error;
    EXPECT_FALSE(ParameterSpec::fromJson(QJsonDocument::fromJson(R"({"type":"int","default":1})").object(), &error));
    EXPECT_FALSE(ParameterSpec::fromJson(QJsonDocument::fromJson(R"({"name":"x","type":"int"})").object(), &error));
    EXPECT_TRUE(error.contains("no \"default\""));
    EXPECT_FALSE(ParameterSpec::fromJson(
        QJsonDocument::fromJson(R"({"name":"x","type":"int","default":5,"max":3})").object(), &error));
    EXPECT_TRUE(error.contains("bad default"));
}

TEST(ParameterSchema, ResolveFillsDefaultsAndCollectsProblems) {
    QString error;
    auto schema = ParameterSchema::fromJson(
        QJsonDocument::fromJson(R"([{"name":"a","type":"int","default":1,"max":5},
                                    {"name":"b","type":"string","default":"x"}])").array(), &error);
    ASSERT_TRUE(schema);
    auto r = schema->resolve({{"a", "9"}, {"zzz", "1"}});
    EXPECT_EQ(r.errors.size(), 1);
    EXPECT_EQ(r.warnings.size(), 1);
    EXPECT_EQ(r.values.value("b").toString(), "x");
    auto ok = schema->resolve({{"a", "4"}});
    EXPECT_TRUE(ok.errors.isEmpty());
    EXPECT_EQ(ok.values.value("a").toInt(), 4);
}
