// SPDX-License-Identifier: GPL-3.0-or-later
// HID input reports (plugins/sippuff): reports of any length and content with their timing,
// through the decoder and the fig. 3.5 state machine, as the reader thread feeds them.
#include "fuzzinput.h"
#include "hidreport.h"
#include "sippuffstatemachine.h"

#include <QString>

#include <algorithm>

using namespace quadrobot::sippuff;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
    if (size < 2)
        return 0;
    HidButtonLayout layout;
    layout.buttonByte = data[0] % 4;
    layout.sipMask = static_cast<std::uint8_t>(1u << (data[1] % 8));
    layout.puffMask = static_cast<std::uint8_t>(1u << ((data[1] >> 3) % 8));
    data += 2;
    size -= 2;

    // The commands table is a parameter text: also outside data.
    QString tableError;
    auto table = CommandTable::parse(
        QString::fromLatin1(reinterpret_cast<const char *>(data), static_cast<qsizetype>(
                                                                     std::min<std::size_t>(size, 64))),
        &tableError);
    SipPuffStateMachine machine(table ? *table : CommandTable::defaults(), SipPuffTiming{});
    HidReportDecoder decoder(layout);

    // Records: [length 0..15][delay 0..255 ms][report bytes].
    std::int64_t nowMs = 0;
    std::size_t at = 0;
    while (at + 2 <= size) {
        const std::size_t length = data[at] % 16;
        nowMs += data[at + 1];
        at += 2;
        const std::size_t n = std::min(length, size - at);
        for (const auto &edge : decoder.decode(QByteArrayView(data + at,
                                                               static_cast<qsizetype>(n)))) {
            if (edge.pressed)
                machine.press(edge.breath, nowMs);
            else
                machine.release(edge.breath, nowMs);
        }
        at += n;
        if (const auto deadline = machine.deadline(); deadline && *deadline <= nowMs)
            machine.advance(nowMs);
        if (machine.count() < 0)
            quadrobot::fuzz::fail("negative press count");
    }
    machine.advance(nowMs + 10'000);
    return 0;
}
