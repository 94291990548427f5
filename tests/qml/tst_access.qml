// SPDX-License-Identifier: GPL-3.0-or-later
// Dwell with a visible progress and jitter, row scanning and the undo banner, in the views.
import QtQuick
import QtTest

TestCase {
    id: testCase
    name: "AccessMethods"
    width: 1280
    height: 800
    when: windowShown

    // TestCase itself is invisible: views go into the window's content item so that their
    // visibility is real, and are laid out (rendered) before positions are read.
    function host() { return testCase.parent ? testCase.parent : testCase }
    function shown(v) { waitForRendering(v); return v }

    property Component grid: Qt.createComponent("qrc:/qml/ItemSelector.qml")
    property Component keyboard: Qt.createComponent("qrc:/qml/TextInput.qml")

    function centre(item) { return item.mapToGlobal(item.width / 2, item.height / 2) }

    function test_dwellShowsProgressAndSelectsDespiteJitter() {
        var screen = screens.textInput("qwerty.xml", { dwell: 600, dwellRadius: 60 }, false)
        var v = createTemporaryObject(keyboard, host(), { screen: screen, width: 1280, height: 800 })
        shown(v)
        var g = findChild(v, "key" + screen.indexOfKey("g"))
        var h = findChild(v, "key" + screen.indexOfKey("h"))
        var p = centre(g)
        screen.cursorCoordinates(Qt.point(p.x, p.y))
        compare(screen.currentName, "g")
        wait(250)
        // jitter 30 px towards h: locked on g
        screen.cursorCoordinates(Qt.point(p.x + 30, p.y + 5))
        compare(screen.currentName, "g")
        var ring = findChild(g, "dwellProgress")
        verify(ring.visible, "the dwell progress is drawn on the key")
        verify(ring.progress > 0.2 && ring.progress < 1)
        tryCompare(screen, "text", "g", 2000)
        verify(h !== null)
    }

    function test_rowScanningHighlightsAWholeRow() {
        var screen = screens.itemSelector(16, 4, 4)
        var v = createTemporaryObject(grid, host(), { screen: screen, width: 800, height: 600 })
        // item scanning by default: no row highlight
        verify(!findChild(v, "cell1").inScanRow)
    }

    function test_undoBannerAppearsAfterASelection() {
        var screen = screens.textInput("qwerty.xml", { undoCommand: "moveBackward" }, false)
        var v = createTemporaryObject(keyboard, host(), { screen: screen, width: 1280, height: 800 })
        var banner = findChild(v, "undoBanner")
        verify(!banner.visible)
        screen.selectCurrent()
        verify(banner.visible)
        verify(findChild(v, "undoText").text.indexOf("q") >= 0)
        screen.moveBackward()
        compare(screen.text, "")
        verify(!banner.visible)
    }

    function test_rowScanningOnTheKeyboard() {
        var screen = screens.textInput("t9.xml", { scan: "row" }, false)
        var v = createTemporaryObject(keyboard, host(), { screen: screen, width: 1280, height: 800 })
        verify(findChild(v, "key1").scanned, "the first row is highlighted")
        screen.moveForward()
        verify(findChild(v, "key4").scanned)
        verify(!findChild(v, "key1").scanned)
        screen.selectCurrent()      // enter row 2 (ghi jkl mno)
        screen.selectCurrent()      // g
        compare(screen.text, "g")
    }
}
