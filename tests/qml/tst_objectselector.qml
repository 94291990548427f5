// SPDX-License-Identifier: GPL-3.0-or-later
import QtQuick
import QtTest

TestCase {
    id: testCase
    name: "ObjectSelector"
    width: 1280
    height: 800
    when: windowShown

    // TestCase itself is invisible: views go into the window's content item so that their
    // visibility is real, and are laid out (rendered) before positions are read.
    function host() { return testCase.parent ? testCase.parent : testCase }
    function shown(v) { waitForRendering(v); return v }

    property Component view: Qt.createComponent("qrc:/qml/ObjectSelector.qml")

    function test_emptyModelSaysWhatIsHappening() {
        var screen = screens.objectSelector([])
        var v = createTemporaryObject(view, host(), { screen: screen, width: 1280, height: 800 })
        verify(findChild(v, "emptyMessage").visible)
        screens.addObject(screen, "cup")
        compare(v.grid.count, 1)
        verify(!findChild(v, "emptyMessage").visible)
    }

    function test_gridFollowsTheModelAndSelectionReportsTheObject() {
        var screen = screens.objectSelector(["cup", "bottle", "book", "phone"])
        var v = createTemporaryObject(view, host(), { screen: screen, width: 1280, height: 800 })
        compare(v.grid.count, 4)
        compare(v.grid.columns, 2)
        screens.addObject(screen, "apple")
        compare(v.grid.count, 5)
        compare(v.grid.columns, 3)
        var spy = createTemporaryObject(spyComponent, testCase, { target: screen, signalName: "objectSelected" })
        screen.moveBackward()
        verify(findChild(v, "cell4").isCurrent)
        screen.selectCurrent()
        compare(spy.count, 1)
        compare(spy.signalArguments[0][1], "apple")
    }

    Component { id: spyComponent; SignalSpy {} }
}
