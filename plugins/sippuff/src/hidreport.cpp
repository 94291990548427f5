// SPDX-License-Identifier: GPL-3.0-or-later
#include "hidreport.h"

namespace quadrobot::sippuff {

std::vector<BreathEdge> HidReportDecoder::decode(QByteArrayView report) {
    std::vector<BreathEdge> edges;
    if (report.size() <= m_layout.buttonByte) {
        ++m_shortReports;
        return edges;
    }
    const auto buttons = static_cast<std::uint8_t>(report[m_layout.buttonByte]);
    const std::uint8_t changed = buttons ^ m_previous;
    // Releases before presses: if one report shows sip up and puff down at once, the sip
    // must end (and count) before the puff starts, as fig. 3.5 orders them.
    if ((changed & m_layout.sipMask) && !(buttons & m_layout.sipMask))
        edges.push_back({Breath::Sip, false});
    if ((changed & m_layout.puffMask) && !(buttons & m_layout.puffMask))
        edges.push_back({Breath::Puff, false});
    if ((changed & m_layout.sipMask) && (buttons & m_layout.sipMask))
        edges.push_back({Breath::Sip, true});
    if ((changed & m_layout.puffMask) && (buttons & m_layout.puffMask))
        edges.push_back({Breath::Puff, true});
    m_previous = buttons & (m_layout.sipMask | m_layout.puffMask);
    return edges;
}

} // namespace quadrobot::sippuff
