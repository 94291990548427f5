// SPDX-License-Identifier: GPL-3.0-or-later
// The result of what a selection did outside the screen (issue 12): "✔ Light on: sent",
// "✖ Call nurse: failed - broker not reachable". Large, at the top, for a few seconds;
// green for done, red for a failure, blue while a hold-to-run action runs or for a message.
import QtQuick

Rectangle {
    id: box
    property var lines: []
    property string state_: ""
    property real fontSize: 40
    readonly property bool shown: lines.length > 0
    objectName: "actionFeedback"
    visible: shown
    height: shown ? column.implicitHeight + fontSize * 0.6 : 0
    // Colours with white text at >= 7:1 contrast (WCAG AAA): dark green, dark red, dark blue.
    color: state_ === "failed" ? "#8b0000" : (state_ === "ok" ? "#0f5323" : "#0b3d91")
    border.color: "#ffffff"
    border.width: 4
    radius: 8
    Column {
        id: column
        anchors { left: parent.left; right: parent.right; verticalCenter: parent.verticalCenter
                  margins: box.fontSize / 2 }
        Repeater {
            model: box.lines
            Text {
                objectName: "actionFeedbackLine"
                width: column.width
                text: modelData
                color: "#ffffff"
                font.pixelSize: box.fontSize * 0.75
                font.bold: true
                wrapMode: Text.WordWrap
                maximumLineCount: 2
                elide: Text.ElideRight
                horizontalAlignment: Text.AlignHCenter
            }
        }
    }
}
