// SPDX-License-Identifier: GPL-3.0-or-later
// Keyboard layout files (config/layouts/*.xml, loadKeyboardLayout).
#include "fuzzinput.h"

#include "quadrobot/core/keyboardlayout.h"

using namespace quadrobot;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
    const QString path = quadrobot::fuzz::scratchFile(quadrobot::fuzz::bytes(data, size), ".xml");
    const LayoutLoadResult result = loadKeyboardLayout(path);
    if (!result.layout && result.errors.isEmpty())
        quadrobot::fuzz::fail("layout rejected without an error");
    if (result.layout) {
        // The loader promises a Delete key: mistakes must stay correctable.
        bool hasDelete = false;
        for (const auto &row : result.layout->rows) {
            for (const KeyboardKey &key : row)
                hasDelete = hasDelete || key.action == KeyboardKey::Action::Delete;
        }
        if (!hasDelete)
            quadrobot::fuzz::fail("layout accepted without a Delete key");
    }
    return 0;
}
