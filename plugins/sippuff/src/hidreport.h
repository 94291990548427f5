// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "sippuffstatemachine.h"

#include <QByteArrayView>

#include <cstdint>
#include <vector>

namespace quadrobot::sippuff {

/// Which bits of an input report carry sip and puff. The Sip/Puff Breeze is a USB HID
/// mouse (thesis 5.1.2): in a mouse report the first byte holds the buttons, bit 0 left,
/// bit 1 right; the Breeze sends sip as the left and puff as the right button.
struct HidButtonLayout {
    int buttonByte = 0;           ///< byte offset of the button bits (1 if a report id leads)
    std::uint8_t sipMask = 0x01;  ///< left button
    std::uint8_t puffMask = 0x02; ///< right button
};

struct BreathEdge {
    Breath breath;
    bool pressed; ///< true: went down, false: went up
};

/// Turns a stream of HID input reports into sip/puff press and release edges.
class HidReportDecoder {
public:
    explicit HidReportDecoder(HidButtonLayout layout = {})
        : m_layout(layout) {}

    /// Decodes one report; returns the edges relative to the previous report (a report that
    /// only moves the pointer gives none). Reports too short for the layout are counted and
    /// ignored.
    std::vector<BreathEdge> decode(QByteArrayView report);
    /// Forget the button state (device reopened: a held button is released).
    void reset() { m_previous = 0; }
    int shortReports() const { return m_shortReports; }

private:
    HidButtonLayout m_layout;
    std::uint8_t m_previous = 0;
    int m_shortReports = 0;
};

} // namespace quadrobot::sippuff
