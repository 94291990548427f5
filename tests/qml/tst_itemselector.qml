// SPDX-License-Identifier: GPL-3.0-or-later
import QtQuick
import QtTest

TestCase {
    id: testCase
    name: "ItemSelector"
    width: 800
    height: 600
    when: windowShown

    property Component view: Qt.createComponent("qrc:/qml/ItemSelector.qml")

    function make(n, rows, columns) {
        var screen = screens.itemSelector(n, rows, columns)
        var v = createTemporaryObject(view, testCase, { screen: screen, width: 800, height: 600 })
        verify(v !== null, "the view loads")
        return v
    }

    function test_circularNavigationMovesTheHighlight() {
        var v = make(16, 4, 4)
        compare(v.grid.count, 16)
        compare(v.grid.currentIndex, 0)
        for (var i = 0; i < 15; ++i)
            v.screen.moveForward()
        compare(v.grid.currentIndex, 15)
        var last = findChild(v, "cell15")
        verify(last.isCurrent)
        verify(!findChild(v, "cell0").isCurrent)
        v.screen.moveForward()
        compare(v.grid.currentIndex, 0, "forward past the last returns to the first")
        v.screen.moveBackward()
        compare(v.grid.currentIndex, 15, "backward past the first goes to the last")
    }

    function test_cellsAreAnEqualGrid() {
        var v = make(16, 4, 4)
        compare(v.grid.cellWidth, 200)
        var c5 = findChild(v, "cell5")
        compare(c5.x, 200)   // second column
        compare(c5.y, v.grid.cellHeight)
    }

    function test_selectingCellTwelveAsksForTheNextScreen() {
        var v = make(16, 4, 4)
        var spy = createTemporaryObject(spyComponent, testCase, { target: v.screen, signalName: "navigateTo" })
        for (var i = 0; i < 11; ++i)
            v.screen.moveForward()
        compare(v.screen.currentName, "Cell 12")
        v.screen.selectCurrent()
        compare(spy.count, 1)
        compare(spy.signalArguments[0][0], "yesno")
    }

    function test_subListReplacesTheGridAndBackRestoresIt() {
        var v = make(16, 4, 4)
        v.screen.moveForward()
        v.screen.selectCurrent()          // Cell 2 has a sub-list
        compare(v.grid.count, 3)
        compare(findChild(v, "cell0").isCurrent, true)
        v.screen.moveBackward()           // circular: Back
        compare(v.screen.currentName, "Back")
        v.screen.selectCurrent()
        compare(v.grid.count, 16)
        compare(v.grid.currentIndex, 1)
    }

    function test_cursorMakesTheItemUnderThePointCurrent() {
        var v = make(16, 4, 4)
        var cell = findChild(v, "cell9")
        var p = cell.mapToGlobal(cell.width / 2, cell.height / 2)
        v.screen.cursorCoordinates(Qt.point(p.x, p.y))
        compare(v.screen.currentIndex, 9)
        // A point outside the grid changes nothing.
        v.screen.cursorCoordinates(Qt.point(-500, -500))
        compare(v.screen.currentIndex, 9)
    }

    Component { id: spyComponent; SignalSpy {} }
}
