// SPDX-License-Identifier: GPL-3.0-or-later
import QtQuick
import QtTest

TestCase {
    id: testCase
    name: "YesNoSelector"
    width: 800
    height: 600
    when: windowShown

    property Component view: Qt.createComponent("qrc:/qml/YesNoSelector.qml")

    function test_forwardTogglesAndSelectShowsTheAnswerFullScreen() {
        var screen = screens.yesNo("Are you in pain?|Are you thirsty?")
        var v = createTemporaryObject(view, testCase.parent, { screen: screen, width: 800, height: 600 })
        compare(findChild(v, "question").text, "Are you in pain?")
        verify(findChild(v, "option0").isCurrent)
        screen.moveForward()
        verify(findChild(v, "option1").isCurrent)
        screen.selectCurrent()
        compare(screen.answered, true)
        compare(v.answered, true)
        var answer = findChild(v, "answer")
        verify(answer.visible)
        compare(answer.width, 800)
        compare(screen.answer, "No")
        screen.moveForward()           // any command returns to the (next) question
        verify(!answer.visible)
        compare(findChild(v, "question").text, "Are you thirsty?")
    }
}
