// SPDX-License-Identifier: GPL-3.0-or-later
// EyeTribe calibration screen: shows the current calibration point of a
// CalibrationController (context property or property `controller`) and the result.
import QtQuick

Rectangle {
    id: root
    property var controller
    // The EyeTribe documentation's tip: the background should match the app's average
    // colour; our screens are dark.
    color: "#202020"

    Rectangle {
        id: dot
        objectName: "calibrationDot"
        visible: root.controller && root.controller.running && root.controller.pointIndex >= 0
        // Big while the eyes travel to it, small while sampling: the gaze settles on the centre.
        width: root.controller && root.controller.sampling ? 16 : 48
        height: width
        radius: width / 2
        color: "#f0f0f0"
        x: root.controller ? root.controller.point.x - width / 2 : 0
        y: root.controller ? root.controller.point.y - height / 2 : 0
        Behavior on width { NumberAnimation { duration: 300 } }
        Rectangle {
            anchors.centerIn: parent
            width: 4; height: 4; radius: 2
            color: "#202020"
        }
    }

    Text {
        objectName: "calibrationMessage"
        anchors.horizontalCenter: parent.horizontalCenter
        anchors.bottom: parent.bottom
        anchors.bottomMargin: 40
        color: root.controller && !root.controller.running && root.controller.quality !== ""
               ? (root.controller.succeeded ? "#80e080" : "#ff8080") : "#c0c0c0"
        font.pixelSize: 28
        text: root.controller ? root.controller.message : ""
    }
}
