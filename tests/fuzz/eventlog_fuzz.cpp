// SPDX-License-Identifier: GPL-3.0-or-later
// Event streams (app/report eventlogreader.cpp): the analyst reads files the app wrote, may
// have been cut by a crash, or that someone edited.
#include "fuzzinput.h"

#include "quadrobot/report/eventlogreader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
    const QString path =
        quadrobot::fuzz::scratchFile(quadrobot::fuzz::bytes(data, size), "-events.jsonl");
    const quadrobot::report::Session session = quadrobot::report::readSession(path);
    if (session.corruptLines < 0)
        quadrobot::fuzz::fail("negative corrupt-line count");
    for (const auto &event : session.events)
        event.str("type");
    return 0;
}
