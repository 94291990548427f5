// SPDX-License-Identifier: GPL-3.0-or-later
// EyeTribe Tracker Server messages (plugins/eyetribe): a TCP byte stream split into JSON
// objects, each parsed as a reply, a gaze frame or a calibration result, and the frames run
// through the mapper and blink detector the handler uses.
#include "fuzzinput.h"
#include "gazefilter.h"
#include "trackerprotocol.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>

using namespace quadrobot::eyetribe;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size) {
    if (size == 0)
        return 0;
    const std::size_t chunk = 1 + data[0] % 64; // a TCP read of 1..64 bytes
    ++data;
    --size;

    JsonStreamSplitter splitter;
    GazeMapper mapper(0.3);
    mapper.setWindow(QRectF(0, 0, 1280, 800));
    BlinkDetector blinks(50, 600);
    for (std::size_t at = 0; at < size; at += chunk) {
        const auto piece = quadrobot::fuzz::bytes(data + at, std::min(chunk, size - at));
        for (const QByteArray &object : splitter.feed(piece)) {
            if (object.size() > JsonStreamSplitter::kMaxObjectBytes)
                quadrobot::fuzz::fail("splitter returned an object above its limit");
            QString error;
            const auto reply = TrackerReply::parse(object, &error);
            if (!reply)
                continue;
            reply->statusMessage();
            if (const auto frame = GazeFrame::fromValues(reply->values)) {
                blinks.process(frame->timeMs, frame->gazeTracked());
                if (frame->gazeTracked()) {
                    if (const auto p = mapper.map(frame->avg);
                        p && (!std::isfinite(p->x()) || !std::isfinite(p->y())))
                        quadrobot::fuzz::fail("cursor point not finite");
                }
            }
            if (reply->values.contains(QLatin1String("calibresult"))) {
                if (const auto result = CalibrationResult::fromJson(
                        reply->values.value(QLatin1String("calibresult")).toObject()))
                    result->quality();
            }
        }
    }
    return 0;
}
