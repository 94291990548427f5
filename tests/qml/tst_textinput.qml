// SPDX-License-Identifier: GPL-3.0-or-later
import QtQuick
import QtTest

TestCase {
    id: testCase
    name: "TextInput"
    width: 1280
    height: 800
    when: windowShown

    // TestCase itself is invisible: views go into the window's content item so that their
    // visibility is real, and are laid out (rendered) before positions are read.
    function host() { return testCase.parent ? testCase.parent : testCase }
    function shown(v) { waitForRendering(v); return v }

    property Component view: Qt.createComponent("qrc:/qml/TextInput.qml")

    function make(layout, props, predict) {
        var screen = screens.textInput(layout, props, predict)
        verify(screen !== null, "the layout loads")
        var v = createTemporaryObject(view, host(), { screen: screen, width: 1280, height: 800 })
        verify(v !== null, "the view loads")
        return shown(v)
    }

    function walkTo(v, label) {
        var target = v.screen.indexOfKey(label)
        verify(target >= 0, label)
        while (v.screen.currentIndex !== target)
            v.screen.moveForward()
    }

    function test_t9KeysAreDrawnInFourRowsAndTheCurrentKeyIsHighlighted() {
        var v = make("t9.xml", {}, false)
        compare(v.keyRows.length, 4)
        var first = findChild(v, "key0")
        verify(first.isCurrent, "the first key is current on entry")
        v.screen.moveForward()
        verify(findChild(v, "key1").isCurrent)
        verify(!first.isCurrent)
        compare(findChild(v, "key1").width, findChild(v, "key0").width, "equal keys in a row")
    }

    function test_multiTapShowsThePendingLetterUnderlined() {
        var v = make("t9.xml", {}, false)
        walkTo(v, "ghi 4")
        v.screen.selectCurrent()
        v.screen.selectCurrent()
        compare(v.screen.text, "h")
        var typed = findChild(v, "typedText")
        verify(typed.text.indexOf("<u>") >= 0, "a letter that may still change is underlined")
    }

    function test_noPredictorSaysSoInThePredictionRow() {
        var v = make("qwerty.xml", {}, false)
        var status = findChild(v, "predictionStatus")
        verify(status.visible)
        verify(status.text.length > 0)
    }

    function test_predictionsAppearAsARowAndCompleteTheWord() {
        var v = make("qwerty.xml", { predictions: 3 }, true)
        walkTo(v, "c")
        v.screen.selectCurrent()
        compare(v.predictions.length, 3)
        var p0 = findChild(v, "prediction0")
        verify(p0 !== null)
        compare(v.screen.currentName, "c", "the highlight stays on the key")
        while (v.screen.currentIndex !== 0)
            v.screen.moveBackward()
        verify(p0.isCurrent)
        v.screen.selectCurrent()
        compare(v.screen.text, "chest ")
    }

    function test_deleteReplacementMovesTheDeleteKeyNextToTheTypedKey() {
        var v = make("qwerty.xml", { deleteAfterLastKey: "true" }, false)
        walkTo(v, "e")
        v.screen.selectCurrent()
        var e = v.screen.currentIndex
        waitForRendering(v)
        var del = findChild(v, "key" + (e + 1))
        verify(del !== null)
        var ekey = findChild(v, "key" + e)
        v.screen.moveForward()
        compare(v.screen.currentName, "Delete")
        // drawn right after "e", in the same row
        compare(del.y, ekey.y)
        verify(del.x > ekey.x)
    }

    function test_gazeOnAKeyMakesItCurrent() {
        var v = make("qwerty.xml", {}, false)
        var key = findChild(v, "key" + v.screen.indexOfKey("m"))
        var p = key.mapToGlobal(key.width / 2, key.height / 2)
        v.screen.cursorCoordinates(Qt.point(p.x, p.y))
        compare(v.screen.currentName, "m")
    }
}
