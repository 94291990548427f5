// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QColor>

namespace quadrobot::settings::patientcolours {

// The TextInput screen's colours (Application::style(), default theme, and
// qml/TextInput.qml), so the therapist sees the keys as the patient will: the layout editor's
// grid (KeyboardCanvas) and its live preview (KeyboardPreview) draw with these.
inline const QColor kBackground(0x1d, 0x27, 0x33);
inline const QColor kText(0xf4, 0xf1, 0xe8); ///< text on the background
inline const QColor kCell(0xf4, 0xf1, 0xe8);
inline const QColor kCellText(0x10, 0x14, 0x18);
inline const QColor kCurrentCell(0xff, 0xf3, 0xb0);
inline const QColor kHighlight(0xff, 0xd4, 0x00);
inline const QColor kDestructiveCell(0xf6, 0xd5, 0xd5);
inline const QColor kDestructiveBorder(0xb0, 0x00, 0x20);

} // namespace quadrobot::settings::patientcolours
