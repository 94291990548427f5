// SPDX-License-Identifier: GPL-3.0-or-later
// Item actions (<action> elements of list and main files, app/actions): MQTT/HTTP/serial/
// program definitions a therapist or an import wrote.
#include "fuzzinput.h"

#include "quadrobot/actions/action.h"

using namespace quadrobot;
using namespace quadrobot::actions;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
    const QString file = QStringLiteral("fuzz.xml");
    QList<ConfigError> errors;
    const QList<Action> parsed = parseActionDocument(fuzz::bytes(data, size), file, &errors);
    // Every problem names the file (and so a line and column a therapist can find).
    for (const ConfigError &e : errors)
        if (!e.toString().contains(file))
            fuzz::fail("an action error that does not name its file");
    // What was accepted is usable: a known QoS, a positive timeout, somewhere to send it.
    for (const Action &a : parsed) {
        if (a.qos < 0 || a.qos > 2)
            fuzz::fail("an accepted action with a QoS outside 0-2");
        if (a.timeoutMs <= 0)
            fuzz::fail("an accepted action without a positive timeout");
        if ((a.type == Action::Type::Mqtt && a.topic.isEmpty()) ||
            (a.type == Action::Type::Http && a.url.isEmpty()) ||
            (a.type == Action::Type::Program && a.program.isEmpty()))
            fuzz::fail("an accepted action with nowhere to send it");
    }
    return 0;
}
