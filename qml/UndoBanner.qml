// SPDX-License-Identifier: GPL-3.0-or-later
// After a selection that can be undone: "Undo "a": move back", large, at the top.
import QtQuick

Rectangle {
    id: banner
    property QtObject access: null
    property real fontSize: 40
    readonly property bool shown: access !== null && access.undoAvailable
    objectName: "undoBanner"
    visible: shown
    height: shown ? label.implicitHeight + fontSize * 0.6 : 0
    color: "#0b3d91"
    border.color: "#ffffff"
    border.width: 4
    radius: 8
    Text {
        id: label
        objectName: "undoText"
        anchors { left: parent.left; right: parent.right; verticalCenter: parent.verticalCenter
                  margins: banner.fontSize / 2 }
        text: banner.access ? "\u21b6 " + banner.access.undoText : ""
        color: "#ffffff"
        font.pixelSize: banner.fontSize * 0.8
        font.bold: true
        elide: Text.ElideRight
        horizontalAlignment: Text.AlignHCenter
    }
}
