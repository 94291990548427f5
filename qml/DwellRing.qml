// SPDX-License-Identifier: GPL-3.0-or-later
// Dwell progress over the item the gaze rests on: a fill rising from the bottom of the item
// and a thick bar along its top edge, both readable from across the room. progress is 0..1.
import QtQuick

Item {
    id: ring
    property real progress: 0
    property color color: "#ffd400"
    visible: progress > 0
    objectName: "dwellProgress"

    Rectangle {
        anchors { left: parent.left; right: parent.right; bottom: parent.bottom }
        height: parent.height * ring.progress
        color: ring.color
        opacity: 0.45
        radius: 8
    }
    Rectangle {
        anchors { left: parent.left; top: parent.top }
        width: parent.width * ring.progress
        height: Math.max(8, parent.height * 0.06)
        color: ring.color
    }
}
