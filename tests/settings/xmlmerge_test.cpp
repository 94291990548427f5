// SPDX-License-Identifier: GPL-3.0-or-later
// Three-way merge of a configuration edited in Settings while the app or another editor
// changed it on disk (issue 7): what combines on its own, what is a conflict, what is kept.
#include "quadrobot/settings/xmlmerge.h"

#include "quadrobot/core/config.h"
#include "quadrobot/core/keyboardlayout.h"

#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace quadrobot;
using namespace quadrobot::settings;

namespace {

XmlDocument parse(const QByteArray &xml, const QString &name = QStringLiteral("quadrobot.xml")) {
    ConfigError error;
    auto doc = XmlDocument::parse(xml, name, &error);
    EXPECT_TRUE(doc.has_value()) << error.toString().toStdString();
    return doc ? std::move(*doc) : XmlDocument{};
}

/// The merged file as text, for assertions a person can read.
QString text(const XmlDocument &doc) { return QString::fromUtf8(doc.serialize()); }

const QByteArray kBase = R"(<?xml version="1.0" encoding="UTF-8"?>
<!-- the patient's configuration -->
<quadrobot version="1">
    <style theme="default" fontSize="44" highlightColor="#ffd400"/>
    <handlers>
        <handler plugin="KeySwitch" id="keyboard">
            <param name="selectKeys" value="Space"/>
        </handler>
        <!-- the scanner for the afternoon -->
        <handler plugin="AutoScroll" id="autoscroll">
            <param name="interval" value="1500"/>
        </handler>
    </handlers>
    <vendor-extension level="3"><probe/></vendor-extension>
    <fuser plugin="NaiveFuser"/>
    <screens start="main">
        <screen id="main" type="YesNoSelector" questions="Pain?"/>
    </screens>
</quadrobot>
)";

QByteArray replaced(QByteArray text, const char *from, const char *to) {
    EXPECT_TRUE(text.contains(from)) << from;
    return text.replace(from, to);
}

TEST(XmlMerge, DisjointEditsCombineWithoutQuestions) {
    // Settings: larger font. The app's other editor: a slower scan.
    const auto mine = replaced(kBase, "fontSize=\"44\"", "fontSize=\"60\"");
    const auto theirs = replaced(kBase, "value=\"1500\"", "value=\"2500\"");
    XmlMerge merge(parse(kBase), parse(mine), parse(theirs));
    EXPECT_TRUE(merge.conflicts().isEmpty());
    EXPECT_EQ(merge.myChanges(), 1);
    EXPECT_EQ(merge.theirChanges(), 1);
    const auto result = merge.result();
    ASSERT_TRUE(result);
    // Both edits reach the typed configuration the app builds.
    const auto checked = validateAppConfig(cloneDocument(*result), QStringLiteral("merged.xml"));
    ASSERT_TRUE(checked.config) << checked.errors.value(0).toString().toStdString();
    EXPECT_EQ(checked.config->style.fontSize, 60);
    EXPECT_EQ(checked.config->handlers.at(1).params.value(QStringLiteral("interval")),
              QStringLiteral("2500"));
    // Everything else is as it was: comments, the unknown element, attribute order.
    const auto expected = replaced(theirs, "fontSize=\"44\"", "fontSize=\"60\"");
    EXPECT_EQ(text(*result), text(parse(expected)));
}

TEST(XmlMerge, SameFieldChangedDifferentlyIsAConflictForThePerson) {
    auto mine = replaced(kBase, "fontSize=\"44\"", "fontSize=\"60\"");
    auto theirs = replaced(kBase, "fontSize=\"44\"", "fontSize=\"52\"");
    theirs = replaced(theirs, "questions=\"Pain?\"", "questions=\"Pain?|Thirsty?\"");
    XmlMerge merge(parse(kBase), parse(mine), parse(theirs));
    ASSERT_EQ(merge.conflicts().size(), 1);
    const auto &c = merge.conflicts().first();
    EXPECT_EQ(c.field, QStringLiteral("style › fontSize"));
    EXPECT_EQ(c.mine, QStringLiteral("60"));
    EXPECT_EQ(c.theirs, QStringLiteral("52"));
    // The <style> tag on disk (line 4; the column is where its start tag ends).
    EXPECT_TRUE(c.where.startsWith(QStringLiteral("quadrobot.xml:4:"))) << c.where.toStdString();
    // Never decided silently: no result until the person chooses.
    EXPECT_FALSE(merge.resolved());
    EXPECT_FALSE(merge.result());

    merge.choose(0, XmlMerge::Side::Theirs);
    auto result = merge.result();
    ASSERT_TRUE(result);
    EXPECT_EQ(result->root->firstElement(QStringLiteral("style"))->attribute(
                  QStringLiteral("fontSize")),
              QStringLiteral("52"));
    merge.choose(0, XmlMerge::Side::Mine);
    result = merge.result();
    ASSERT_TRUE(result);
    EXPECT_EQ(result->root->firstElement(QStringLiteral("style"))->attribute(
                  QStringLiteral("fontSize")),
              QStringLiteral("60"));
    // The change only on disk is in either case.
    EXPECT_TRUE(text(*result).contains(QStringLiteral("Pain?|Thirsty?")));
}

TEST(XmlMerge, TheSameChangeOnBothSidesIsNoConflict) {
    const auto both = replaced(kBase, "theme=\"default\"", "theme=\"high-contrast\"");
    XmlMerge merge(parse(kBase), parse(both), parse(both));
    EXPECT_TRUE(merge.conflicts().isEmpty());
    EXPECT_EQ(text(*merge.result()), text(parse(both)));
}

TEST(XmlMerge, HandlersAddedAndRemovedOnEitherSide) {
    // Settings adds a sip/puff switch after the keyboard; the other editor removes auto-scan
    // (unchanged in Settings) and adds a parameter to the keyboard.
    const auto mine = replaced(kBase, "        </handler>\n        <!--",
                               "        </handler>\n"
                               "        <handler plugin=\"SipPuff\" id=\"sip\"/>\n        <!--");
    auto theirs = replaced(kBase,
                           "        <handler plugin=\"AutoScroll\" id=\"autoscroll\">\n"
                           "            <param name=\"interval\" value=\"1500\"/>\n"
                           "        </handler>\n",
                           "");
    theirs = replaced(theirs, "<param name=\"selectKeys\" value=\"Space\"/>",
                      "<param name=\"selectKeys\" value=\"Space\"/>\n"
                      "            <param name=\"forwardKeys\" value=\"Right\"/>");
    XmlMerge merge(parse(kBase), parse(mine), parse(theirs));
    EXPECT_TRUE(merge.conflicts().isEmpty());
    const auto result = merge.result();
    ASSERT_TRUE(result);
    const XmlNode *handlers = result->root->firstElement(QStringLiteral("handlers"));
    QStringList ids;
    for (const XmlNode *h : handlers->elements(QStringLiteral("handler")))
        ids.append(h->attribute(QStringLiteral("id")));
    EXPECT_EQ(ids, (QStringList{QStringLiteral("keyboard"), QStringLiteral("sip")}));
    EXPECT_EQ(handlers->elements(QStringLiteral("handler"))[0]->elements().size(), 2u);
    // The comment that stood before auto-scan stays, after the new switch.
    const QString merged = text(*result);
    EXPECT_LT(merged.indexOf(QStringLiteral("id=\"sip\"")),
              merged.indexOf(QStringLiteral("the scanner for the afternoon")));
}

TEST(XmlMerge, RemovedOnOneSideChangedOnTheOtherIsAConflict) {
    // Settings removed auto-scan; the other editor made it faster.
    const auto mine = replaced(kBase,
                               "        <handler plugin=\"AutoScroll\" id=\"autoscroll\">\n"
                               "            <param name=\"interval\" value=\"1500\"/>\n"
                               "        </handler>\n",
                               "");
    const auto theirs = replaced(kBase, "value=\"1500\"", "value=\"900\"");
    XmlMerge merge(parse(kBase), parse(mine), parse(theirs));
    ASSERT_EQ(merge.conflicts().size(), 1);
    const auto &c = merge.conflicts().first();
    EXPECT_EQ(c.field, QStringLiteral("handlers › handler \"autoscroll\""));
    EXPECT_EQ(c.mine, QStringLiteral("(removed)"));
    EXPECT_TRUE(c.theirs.contains(QStringLiteral("AutoScroll"))) << c.theirs.toStdString();

    merge.choose(0, XmlMerge::Side::Theirs); // keep it, with the disk's interval
    auto result = merge.result();
    ASSERT_TRUE(result);
    EXPECT_TRUE(text(*result).contains(QStringLiteral("value=\"900\"")));
    merge.choose(0, XmlMerge::Side::Mine); // removed
    result = merge.result();
    EXPECT_FALSE(text(*result).contains(QStringLiteral("AutoScroll")));
}

TEST(XmlMerge, ListItemsInsertedOnBothSidesKeepTheirPlaces) {
    const QByteArray base = R"(<list rows="2" columns="2">
    <item name="Water" next="confirm"/>
    <item name="Food" next="confirm"/>
    <item name="TV">
        <item name="Music" next="confirm"/>
    </item>
</list>
)";
    // Settings: "Tea" after Water, "Radio" in the TV sub-list.
    auto mine = replaced(base, "<item name=\"Food\"",
                         "<item name=\"Tea\" next=\"confirm\"/>\n    <item name=\"Food\"");
    mine = replaced(mine, "<item name=\"Music\" next=\"confirm\"/>",
                    "<item name=\"Music\" next=\"confirm\"/>\n<item name=\"Radio\"/>");
    // On disk: Food leads elsewhere, and "Coffee" is added at the end.
    auto theirs = replaced(base, "name=\"Food\" next=\"confirm\"", "name=\"Food\" next=\"food\"");
    theirs = replaced(theirs, "    </item>\n</list>",
                      "    </item>\n    <item name=\"Coffee\"/>\n</list>");
    XmlMerge merge(parse(base, QStringLiteral("main.xml")), parse(mine), parse(theirs));
    EXPECT_TRUE(merge.conflicts().isEmpty());
    const auto result = merge.result();
    ASSERT_TRUE(result);
    QStringList names;
    for (const XmlNode *i : result->root->elements(QStringLiteral("item")))
        names.append(i->attribute(QStringLiteral("name")));
    EXPECT_EQ(names, (QStringList{QStringLiteral("Water"), QStringLiteral("Tea"),
                                  QStringLiteral("Food"), QStringLiteral("TV"),
                                  QStringLiteral("Coffee")}));
    EXPECT_EQ(result->root->elements()[2]->attribute(QStringLiteral("next")),
              QStringLiteral("food"));
    EXPECT_EQ(result->root->elements()[3]->elements().size(), 2u); // Music, Radio
}

TEST(XmlMerge, UnknownElementsAndCommentsFromBothSidesAreKeptInPlace) {
    // Settings changes a value; the other editor (a newer version) adds a comment, an unknown
    // element and an unknown attribute, and edits the unknown element's text.
    QByteArray base = kBase;
    base = replaced(base, "<probe/>", "<probe>old</probe>");
    const auto mine = replaced(base, "id=\"main\" type", "id=\"main\" type");
    auto edited = replaced(mine, "questions=\"Pain?\"", "questions=\"Cold?\"");
    auto theirs = replaced(base, "    <fuser", "    <!-- added on the ward -->\n"
                                             "    <telemetry every=\"60\"/>\n    <fuser");
    theirs = replaced(theirs, "<probe>old</probe>", "<probe>new</probe>");
    theirs = replaced(theirs, "<vendor-extension level=\"3\">",
                      "<vendor-extension level=\"3\" mode=\"quiet\">");
    XmlMerge merge(parse(base), parse(edited), parse(theirs));
    EXPECT_TRUE(merge.conflicts().isEmpty());
    const auto result = merge.result();
    ASSERT_TRUE(result);
    const QString merged = text(*result);
    for (const char *kept : {"<!-- the patient's configuration -->",
                             "<!-- the scanner for the afternoon -->",
                             "<!-- added on the ward -->", "<telemetry every=\"60\"/>",
                             "<vendor-extension level=\"3\" mode=\"quiet\">",
                             "<probe>new</probe>", "questions=\"Cold?\""})
        EXPECT_TRUE(merged.contains(QLatin1String(kept))) << kept << "\n" << merged.toStdString();
    // The prolog comment is still before the root, the new comment before <fuser>.
    ASSERT_EQ(result->prolog.size(), 1u);
    EXPECT_LT(merged.indexOf(QStringLiteral("added on the ward")),
              merged.indexOf(QStringLiteral("<fuser")));
    EXPECT_GT(merged.indexOf(QStringLiteral("added on the ward")),
              merged.indexOf(QStringLiteral("</vendor-extension>")));
}

TEST(XmlMerge, DifferentReordersOnBothSidesAreAConflict) {
    const QByteArray base = R"(<list rows="1" columns="3">
    <item name="A"/>
    <item name="B"/>
    <item name="C"/>
</list>
)";
    const QByteArray mine = R"(<list rows="1" columns="3">
    <item name="C"/>
    <item name="A"/>
    <item name="B"/>
</list>
)";
    const QByteArray theirs = R"(<list rows="1" columns="3">
    <item name="B"/>
    <item name="A"/>
    <item name="C"/>
</list>
)";
    XmlMerge merge(parse(base), parse(mine), parse(theirs));
    ASSERT_EQ(merge.conflicts().size(), 1);
    EXPECT_EQ(merge.conflicts()[0].field, QStringLiteral("order"));
    EXPECT_EQ(merge.conflicts()[0].mine, QStringLiteral("item \"C\", item \"A\", item \"B\""));
    merge.choose(0, XmlMerge::Side::Theirs);
    EXPECT_EQ(text(*merge.result()), text(parse(theirs)));
    // One side reordering while the other edits is no conflict: the order is taken.
    const auto edit = replaced(base, "<item name=\"B\"/>", "<item name=\"B\" next=\"x\"/>");
    XmlMerge quiet(parse(base), parse(mine), parse(edit));
    EXPECT_TRUE(quiet.conflicts().isEmpty());
    EXPECT_EQ(text(*quiet.result()),
              text(parse(replaced(mine, "<item name=\"B\"/>", "<item name=\"B\" next=\"x\"/>"))));
}

TEST(XmlMerge, KeyboardLayoutKeysAndRowsMerge) {
    // The shipped T9 layout: Settings relabels "abc 2", the other editor relabels "def 3" and
    // removes the Speak key; the merge is a layout the app's loader reads.
    QFile f(QStringLiteral(QUADROBOT_SOURCE_DIR "/config/layouts/t9.xml"));
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QByteArray base = f.readAll();
    const auto mine = replaced(base, "label=\"abc 2\"", "label=\"ABC\"");
    auto theirs = replaced(base, "label=\"def 3\"", "label=\"DEF\"");
    theirs = replaced(theirs, "\n        <key action=\"speak\"/>", "");
    XmlMerge merge(parse(base, QStringLiteral("t9.xml")), parse(mine), parse(theirs));
    EXPECT_TRUE(merge.conflicts().isEmpty());
    const auto result = merge.result();
    ASSERT_TRUE(result);
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("t9.xml"));
    QFile out(path);
    ASSERT_TRUE(out.open(QIODevice::WriteOnly));
    out.write(result->serialize());
    out.close();
    const auto loaded = loadKeyboardLayout(path);
    ASSERT_TRUE(loaded.layout) << loaded.errors.value(0).toString().toStdString();
    QStringList labels;
    bool speak = false;
    for (const auto &row : loaded.layout->rows) {
        for (const auto &key : row) {
            labels.append(key.label);
            speak = speak || key.action == KeyboardKey::Action::Speak;
        }
    }
    EXPECT_TRUE(labels.contains(QStringLiteral("ABC")));
    EXPECT_TRUE(labels.contains(QStringLiteral("DEF")));
    EXPECT_FALSE(speak);
    EXPECT_TRUE(text(*result).contains(QStringLiteral("T9 (text on 9 keys)"))); // prolog comment
}

TEST(XmlMerge, ARowInsertedAboveDoesNotShiftTheOtherSidesEdits) {
    // Rows have no id: Settings inserts a row at the top while the other editor relabels a
    // key of the (then) first row and removes the last row's Speak key.
    QFile f(QStringLiteral(QUADROBOT_SOURCE_DIR "/config/layouts/t9.xml"));
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QByteArray base = f.readAll();
    const auto mine = replaced(base, "    <row>\n        <key label=\".,?! 1\"",
                               "    <row><key chars=\"äöü\"/></row>\n"
                               "    <row>\n        <key label=\".,?! 1\"");
    auto theirs = replaced(base, "label=\"abc 2\"", "label=\"ABC\"");
    theirs = replaced(theirs, "\n        <key action=\"speak\"/>", "");
    XmlMerge merge(parse(base, QStringLiteral("t9.xml")), parse(mine), parse(theirs));
    EXPECT_TRUE(merge.conflicts().isEmpty()) << merge.conflicts().value(0).field.toStdString();
    const auto result = merge.result();
    ASSERT_TRUE(result);
    const auto rows = result->root->elements(QStringLiteral("row"));
    ASSERT_EQ(rows.size(), 5u);
    EXPECT_EQ(rows[0]->elements()[0]->attribute(QStringLiteral("chars")), QStringLiteral("äöü"));
    EXPECT_EQ(rows[1]->elements()[1]->attribute(QStringLiteral("label")), QStringLiteral("ABC"));
    EXPECT_EQ(rows[4]->elements().size(), 4u); // Speak removed on disk
    const auto expected = replaced(theirs, "    <row>\n        <key label=\".,?! 1\"",
                                   "    <row><key chars=\"äöü\"/></row>\n"
                                   "    <row>\n        <key label=\".,?! 1\"");
    EXPECT_EQ(text(*result), text(parse(expected)));
}

TEST(XmlMerge, ElementTextMergesLikeAnAttribute) {
    const QByteArray base = "<quadrobot><handlers><handler plugin=\"A\" id=\"a\">"
                            "<param name=\"x\">1</param><param name=\"y\">2</param>"
                            "</handler></handlers></quadrobot>";
    const auto mine = replaced(base, ">1<", ">5<");
    const auto theirs = replaced(base, ">2<", ">7<");
    XmlMerge merge(parse(base), parse(mine), parse(theirs));
    EXPECT_TRUE(merge.conflicts().isEmpty());
    EXPECT_EQ(text(*merge.result()), text(parse(replaced(mine, ">2<", ">7<"))));
    const auto clash = replaced(base, ">1<", ">9<");
    XmlMerge conflicting(parse(base), parse(mine), parse(clash));
    ASSERT_EQ(conflicting.conflicts().size(), 1);
    EXPECT_EQ(conflicting.conflicts()[0].field,
              QStringLiteral("handlers › handler \"a\" › param \"x\" › text"));
}

TEST(XmlMerge, ReadDiskVersionReportsWhereTheFileIsBroken) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("quadrobot.xml"));
    ConfigError error;
    EXPECT_FALSE(readDiskVersion(path, &error)); // gone
    QFile f(path);
    ASSERT_TRUE(f.open(QIODevice::WriteOnly));
    f.write("<quadrobot>\n  <style fontSize=\"4\"\n</quadrobot>\n");
    f.close();
    EXPECT_FALSE(readDiskVersion(path, &error));
    EXPECT_TRUE(error.toString().startsWith(QStringLiteral("quadrobot.xml:3:"))) <<
        error.toString().toStdString();
}

} // namespace
