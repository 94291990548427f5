// SPDX-License-Identifier: GPL-3.0-or-later
import QtQuick
import QtTest

TestCase {
    id: testCase
    name: "CustomList"
    width: 1280
    height: 800
    when: windowShown

    // TestCase itself is invisible: views go into the window's content item so that their
    // visibility is real, and are laid out (rendered) before positions are read.
    function host() { return testCase.parent ? testCase.parent : testCase }
    function shown(v) { waitForRendering(v); return v }

    property Component view: Qt.createComponent("qrc:/qml/CustomList.qml")

    function make() {
        var screen = screens.bodyMap({})
        verify(screen !== null, "the body map list loads")
        var v = createTemporaryObject(view, host(), { screen: screen, width: 1280, height: 800 })
        verify(v !== null, "the view loads")
        return shown(v)
    }

    function test_theBodyMapIsDrawnAndRegionsSitOnIt() {
        var v = make()
        var bg = findChild(v, "background")
        tryCompare(bg, "status", Image.Ready)
        verify(bg.paintedWidth > 100, "the SVG is rendered")
        compare(v.regions.count, 13)
        var head = findChild(v, "region0")
        var foot = findChild(v, "region11")
        verify(head.y < foot.y, "the head is above the feet")
        verify(head.x >= bg.left0 && head.x + head.width <= bg.left0 + bg.paintedWidth)
    }

    function test_forwardWalksTheRegionsAndTheCurrentOneIsHighlighted() {
        var v = make()
        verify(findChild(v, "region0").isCurrent)
        v.screen.moveForward()
        verify(findChild(v, "region1").isCurrent)
        compare(v.screen.currentName, "Neck")
        v.screen.moveBackward()
        v.screen.moveBackward()
        compare(v.screen.currentName, "Left foot", "circular")
    }

    function test_gazeOnTheChestMakesItCurrent() {
        var v = make()
        var chest = findChild(v, "region3")
        var p = chest.mapToGlobal(chest.width / 2, chest.height / 2)
        v.screen.cursorCoordinates(Qt.point(p.x, p.y))
        compare(v.screen.currentName, "Chest")
    }
}
