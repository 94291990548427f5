// SPDX-License-Identifier: GPL-3.0-or-later
// The main configuration file (app/core config.cpp, xmltree.cpp): parse, validate, and the
// lossless round trip the Settings application relies on (what is written back reads back
// the same).
#include "fuzzinput.h"

#include "quadrobot/core/config.h"
#include "quadrobot/core/xmltree.h"

using namespace quadrobot;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
    const QByteArray text = quadrobot::fuzz::bytes(data, size);
    const QString name = QStringLiteral("/fuzz/quadrobot.xml");
    ConfigError error;
    auto document = XmlDocument::parse(text, name, &error);
    if (!document) {
        if (error.toString().isEmpty())
            quadrobot::fuzz::fail("syntax error without a message");
        return 0;
    }
    const QByteArray written = document->serialize();
    ConfigError again;
    auto reread = XmlDocument::parse(written, name, &again);
    if (!reread)
        quadrobot::fuzz::fail("serialize() wrote XML that does not parse");
    if (reread->serialize() != written)
        quadrobot::fuzz::fail("serialize -> parse -> serialize is not stable");

    const ConfigLoadResult result = validateAppConfig(std::move(*document), name);
    if (!result.config && result.errors.isEmpty())
        quadrobot::fuzz::fail("configuration rejected without an error");
    for (const ConfigError &e : result.errors) {
        if (e.message.isEmpty())
            quadrobot::fuzz::fail("an error without a message");
    }
    return 0;
}
