// SPDX-License-Identifier: GPL-3.0-or-later
// A large message over every screen when something needs the patient's or caregiver's
// attention (device lost, configuration problem), saying what happens next.
import QtQuick

Rectangle {
    id: banner
    property string text: ""
    property real fontSize: 40
    visible: text.length > 0
    height: visible ? label.implicitHeight + fontSize : 0
    color: "#b00020"
    border.color: "#ffffff"
    border.width: 4

    Text {
        id: label
        objectName: "alertText"
        // The warning sign makes the banner recognisable before it is read.
        text: banner.text.length > 0 ? "\u26a0 " + banner.text : ""
        anchors { left: parent.left; right: parent.right; verticalCenter: parent.verticalCenter
                  margins: banner.fontSize / 2 }
        color: "#ffffff"
        font.pixelSize: banner.fontSize * 0.8
        font.bold: true
        wrapMode: Text.Wrap
        maximumLineCount: 4
        textFormat: Text.PlainText
        elide: Text.ElideRight
    }
}
