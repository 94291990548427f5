// SPDX-License-Identifier: GPL-3.0-or-later
#include "faceparams.h"

#include "quadrobot/plugin/datapaths.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

namespace quadrobot::facegesture {

QString defaultDetectorModel() {
    // The shipped config/ (installed: <prefix>/share/quadrobot/config; in the build tree a
    // link to the source's config/): the data-path helper, as the other plugins.
    return QDir::cleanPath(datapaths::defaultsDir() +
                           QStringLiteral("/models/face/yunet_2022mar.onnx"));
}

std::optional<FaceParams> FaceParams::fromMap(const QVariantMap &params, QString *error) {
    FaceParams p;
    const auto fail = [&](const QString &why) -> std::optional<FaceParams> {
        if (error)
            *error = why;
        return std::nullopt;
    };
    const auto text = [&](const char *key, const QString &fallback) {
        const QVariant v = params.value(QLatin1String(key));
        return v.isValid() ? v.toString().trimmed() : fallback;
    };
    const auto integer = [&](const char *key, int fallback) {
        const QVariant v = params.value(QLatin1String(key));
        return v.isValid() ? v.toInt() : fallback;
    };
    const auto real = [&](const char *key, double fallback) {
        const QVariant v = params.value(QLatin1String(key));
        return v.isValid() ? v.toDouble() : fallback;
    };
    const auto boolean = [&](const char *key, bool fallback) {
        const QVariant v = params.value(QLatin1String(key));
        return v.isValid() ? v.toBool() : fallback;
    };

    p.source.camera = text("camera", p.source.camera);
    p.source.width = integer("width", p.source.width);
    p.source.height = integer("height", p.source.height);
    p.source.fps = integer("fps", p.source.fps);
    p.source.video = text("video", {});

    p.analyzer.detectorModel = text("faceModel", {});
    if (p.analyzer.detectorModel.isEmpty())
        p.analyzer.detectorModel = defaultDetectorModel();
    p.analyzer.landmarkModel = text("landmarkModel", QString::fromLatin1(kDefaultLandmarkModel));
    p.analyzer.detectEvery = integer("detectEvery", p.analyzer.detectEvery);
    p.analyzer.detectionSize = integer("detectionSize", p.analyzer.detectionSize);
    p.analyzer.scoreThreshold = real("faceScore", p.analyzer.scoreThreshold);

    EngineParams &e = p.engine;
    e.mirrored = boolean("mirrored", e.mirrored);
    e.pointer = boolean("pointer", e.pointer);
    e.pointerParams.rangeX = real("pointerRangeX", e.pointerParams.rangeX);
    e.pointerParams.rangeY = real("pointerRangeY", e.pointerParams.rangeY);
    e.pointerParams.minCutoffHz = real("pointerSmoothing", e.pointerParams.minCutoffHz);
    e.pointerParams.beta = real("pointerSpeedup", e.pointerParams.beta);
    e.pointerParams.speedFloorPx = real("pointerSpeedFloor", e.pointerParams.speedFloorPx);
    e.pointerParams.deadZonePx = real("pointerDeadZone", e.pointerParams.deadZonePx);
    e.pointerParams.steadyEyesPx = real("pointerSteadyEyes", e.pointerParams.steadyEyesPx);
    const QString source =
        text("pointerSource", e.pointerParams.source == PointerSource::Pose ? QStringLiteral("pose")
                                                                            : QStringLiteral("nose"));
    if (source != QLatin1String("nose") && source != QLatin1String("pose"))
        return fail(QStringLiteral("pointerSource: \"%1\" is neither nose nor pose").arg(source));
    e.pointerParams.source = source == QLatin1String("pose") ? PointerSource::Pose : PointerSource::Nose;
    const QString eyes = text("eyes", QStringLiteral("both"));
    if (eyes != QLatin1String("both") && eyes != QLatin1String("either"))
        return fail(QStringLiteral("eyes: \"%1\" is neither both nor either").arg(eyes));
    e.bothEyes = eyes == QLatin1String("both");
    e.maxTurnDeg = real("maxTurn", e.maxTurnDeg);
    e.minBrightness = real("minBrightness", e.minBrightness);
    e.otherFaceSize = real("otherFaceSize", e.otherFaceSize);
    e.commandGapMs = integer("commandGap", e.commandGapMs);
    for (Gesture g : kAllGestures) {
        GestureRule &r = e.rules[static_cast<std::size_t>(g)];
        const QString stem = gestureKey(g);
        const auto key = [&](const char *suffix) { return (stem + QLatin1String(suffix)).toLatin1(); };
        const QString command = text(key("Command").constData(), actionName(r.action));
        const auto action = parseActionName(command);
        if (!action)
            return fail(QStringLiteral("%1Command: \"%2\" is not off, moveForward, moveBackward, "
                                       "selectCurrent, recentre or pausePointer")
                            .arg(stem, command));
        r.action = *action;
        r.threshold = real(key("Threshold").constData(), r.threshold);
        r.hysteresis = real(key("Hysteresis").constData(), r.hysteresis);
        r.durationMs = integer(key("Duration").constData(), r.durationMs);
        r.refractoryMs = integer(key("Refractory").constData(), r.refractoryMs);
        if (r.hysteresis < 0 || r.hysteresis >= r.threshold)
            return fail(QStringLiteral("%1Hysteresis (%2) must be at least 0 and below "
                                       "%1Threshold (%3)")
                            .arg(stem)
                            .arg(r.hysteresis)
                            .arg(r.threshold));
    }
    p.health.fallbackAfterMs = integer("fallbackAfter", p.health.fallbackAfterMs);
    p.stream = devicekit::DeviceStreamOptions::fromParams(params);

    if (p.source.width < 16 || p.source.height < 16 || p.source.fps < 1)
        return fail(QStringLiteral("width, height and fps must be positive"));
    if (e.pointerParams.rangeX <= 0 || e.pointerParams.rangeY <= 0)
        return fail(QStringLiteral("pointerRangeX and pointerRangeY must be above 0"));
    if (p.source.camera.isEmpty() && p.source.video.isEmpty() && !p.stream.replaying())
        return fail(QStringLiteral("camera is empty (give a device such as /dev/video0, or a "
                                   "video file)"));
    return p;
}

} // namespace quadrobot::facegesture
