// SPDX-License-Identifier: GPL-3.0-or-later
#include "gestureengine.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace quadrobot::facegesture {

namespace {
constexpr std::size_t idx(Gesture g) {
    return static_cast<std::size_t>(g);
}
constexpr std::size_t kImageLeft = 0, kImageRight = 1;
} // namespace

QString problemMessage(FaceProblem problem) {
    switch (problem) {
    case FaceProblem::None:
        return QCoreApplication::translate("FaceGesture", "I can see your face");
    case FaceProblem::NoFace:
        return QCoreApplication::translate("FaceGesture",
                                           "I can't see your face — please sit in front of "
                                           "the camera");
    case FaceProblem::ManyFaces:
        return QCoreApplication::translate("FaceGesture",
                                           "I can see more than one face — only the patient "
                                           "should be close to the camera");
    case FaceProblem::TurnedAway:
        return QCoreApplication::translate("FaceGesture",
                                           "Your head is turned too far — please face the "
                                           "screen");
    case FaceProblem::TooDark:
        return QCoreApplication::translate("FaceGesture",
                                           "It is too dark to see your face — please turn on "
                                           "a light");
    }
    return {};
}

std::array<GestureRule, kGestureCount> EngineParams::defaultRules() {
    std::array<GestureRule, kGestureCount> r{};
    // Values and units: docs/devices.md "FaceGesture"; the numbers were chosen on the
    // development clips (docs/benchmarks.md says which) and judged on the others.
    //   eyes: fraction of the person's open eye lost (0 open, ~0.5 closed)
    //   mouth: lip gap in eye distances; brows: relative rise; head: degrees
    // Eyes closed: 300 ms is longer than the closed phase of natural blinks (100-200 ms in
    // the clips) and shorter than a deliberate closure; selecting is the default use.
    r[idx(Gesture::EyesClosed)] = {Action::SelectCurrent, 0.3, 0.1, 300, 1000};
    // Winks: in the dim webcam clips the winking eye loses a third of its dark band while the
    // other eye squints, so the difference stays small (0.1-0.15).
    r[idx(Gesture::WinkLeft)] = {Action::Off, 0.15, 0.07, 300, 1000};
    r[idx(Gesture::WinkRight)] = {Action::Off, 0.15, 0.07, 300, 1000};
    // Mouth: deliberate jaw drops measured 0.27-0.8 eye distances, speech and smiles up to
    // 0.25 (clm_cap12_edit) but for less than 300 ms per syllable.
    r[idx(Gesture::MouthOpen)] = {Action::MoveForward, 0.27, 0.09, 400, 1000};
    // Brows move with speech and expressions (up to +25 % for 300 ms in the talking clips).
    r[idx(Gesture::BrowsRaised)] = {Action::Off, 0.2, 0.07, 400, 1000};
    // Head turns of a deliberate gesture are 10-25°; looking around while talking stays
    // within ±8° for longer than 300 ms only rarely.
    r[idx(Gesture::TurnLeft)] = {Action::Off, 10, 3, 300, 1000};
    r[idx(Gesture::TurnRight)] = {Action::Off, 10, 3, 300, 1000};
    // Looking down at a keyboard or a lap tips the head 10-15°: a nod must be larger.
    r[idx(Gesture::Nod)] = {Action::Off, 15, 5, 400, 1000};
    return r;
}

GestureEngine::GestureEngine(EngineParams params)
    : m_params(params)
    , m_pointer(params.pointerParams)
    , m_earOpen{RunningPercentile(kBaselineFrames, 0.75), RunningPercentile(kBaselineFrames, 0.75)}
    , m_bandOpen{RunningPercentile(kBaselineFrames, 0.75),
                 RunningPercentile(kBaselineFrames, 0.75)}
    // The mouth at rest: a low percentile, because speech opens it much of the time.
    , m_mouthRest(kBaselineFrames, 0.2)
    , m_browRest(kBaselineFrames, 0.5)
    , m_yawRest(kBaselineFrames, 0.5)
    , m_pitchRest(kBaselineFrames, 0.5)
    , m_rollRest(kBaselineFrames, 0.5) {
    setParams(params);
}

void GestureEngine::setParams(const EngineParams &params) {
    m_params = params;
    HeadPointer::Params pp = params.pointerParams;
    pp.mirrored = params.mirrored;
    m_pointer.setParams(pp);
    for (Gesture g : kAllGestures)
        m_detectors[idx(g)].setRule(params.rules[idx(g)]);
}

FaceProblem GestureEngine::problemOf(const FaceFrame &frame, const FaceMeasures &m) const {
    if (!frame.found || !m.valid)
        return frame.brightness < m_params.minBrightness && frame.width > 0
                   ? FaceProblem::TooDark
                   : FaceProblem::NoFace;
    if (frame.otherFace >= m_params.otherFaceSize)
        return FaceProblem::ManyFaces;
    if (frame.brightness < m_params.minBrightness)
        return FaceProblem::TooDark;
    // The turn is judged against the person's neutral when it is known: someone whose camera
    // sits to the side has a "frontal" face at 20°.
    const double yaw = m_yawRest.count() > 0 ? m.yawDeg - m_yawRest.value() : m.yawDeg;
    if (std::abs(yaw) > m_params.maxTurnDeg)
        return FaceProblem::TurnedAway;
    return FaceProblem::None;
}

bool GestureEngine::familyBusy(std::initializer_list<Gesture> gestures) const {
    for (Gesture g : gestures) {
        const auto s = m_detectors[idx(g)].state();
        if (s == GestureDetector::State::Rising || s == GestureDetector::State::Held)
            return true;
        if (m_params.rules[idx(g)].enabled() &&
            m_values[idx(g)] >= m_params.freezeFraction * m_params.rules[idx(g)].threshold)
            return true;
    }
    return false;
}

void GestureEngine::updateBaselines(const FaceMeasures &m) {
    // Only a resting face teaches the baselines: a held gesture must not become "neutral".
    // Before the baselines exist (first frames) every frame is taken.
    const bool warm = m_goodFrames >= kWarmupFrames;
    if (warm && !m_learning)
        return;
    if (!warm || !familyBusy({Gesture::EyesClosed, Gesture::WinkLeft, Gesture::WinkRight})) {
        m_earOpen[kImageLeft].add(m.earImageLeft);
        m_earOpen[kImageRight].add(m.earImageRight);
        m_bandOpen[kImageLeft].add(m.bandImageLeft);
        m_bandOpen[kImageRight].add(m.bandImageRight);
    }
    if (!warm || !familyBusy({Gesture::MouthOpen}))
        m_mouthRest.add(m.mouthGap);
    if (!warm || !familyBusy({Gesture::BrowsRaised}))
        m_browRest.add(m.browHeight);
    if (!warm || !familyBusy({Gesture::TurnLeft, Gesture::TurnRight}))
        m_yawRest.add(m.yawDeg);
    if (!warm || !familyBusy({Gesture::Nod}))
        m_pitchRest.add(m.pitchDeg);
    m_rollRest.add(m.rollDeg);
}

void GestureEngine::computeValues(const FaceMeasures &m) {
    const auto ratio = [](double v, double base) { return base > 1e-6 ? v / base : 1.0; };
    // Openness: the two eye measures relative to the person's own open eye, averaged. The
    // aspect ratio misses closed eyes behind glasses (lp_d9) and the dark band misses a
    // heavy lash line (ef_2eyeclose); together they disagree less than either alone.
    double open[2];
    for (std::size_t e : {kImageLeft, kImageRight}) {
        const double ear = e == kImageLeft ? m.earImageLeft : m.earImageRight;
        const double band = e == kImageLeft ? m.bandImageLeft : m.bandImageRight;
        open[e] = 0.5 * (ratio(ear, m_earOpen[e].value()) + ratio(band, m_bandOpen[e].value()));
    }
    // The person's left eye is on the right of a camera picture that is not mirrored.
    const std::size_t left = m_params.mirrored ? kImageLeft : kImageRight;
    const std::size_t right = m_params.mirrored ? kImageRight : kImageLeft;
    m_openLeft = open[left];
    m_openRight = open[right];
    const double closedLeft = 1 - open[left], closedRight = 1 - open[right];
    m_values[idx(Gesture::EyesClosed)] = m_params.bothEyes ? std::min(closedLeft, closedRight)
                                                           : std::max(closedLeft, closedRight);
    // A turned head hides part of the far eye, which then reads as half closed (the winks'
    // false commands in clm_cap12_edit and ht_capture4 all came during turns): winks count
    // only while the head faces the camera.
    const bool frontal = std::abs(m.yawDeg - m_yawRest.value()) < kWinkMaxTurnDeg;
    m_values[idx(Gesture::WinkLeft)] = frontal ? closedLeft - closedRight : 0;
    m_values[idx(Gesture::WinkRight)] = frontal ? closedRight - closedLeft : 0;
    // A head tilted towards a shoulder: no eye gesture until it is upright again (its own
    // upright: a habitual tilt becomes the neutral within a few seconds).
    if (std::abs(m.rollDeg - m_rollRest.value()) > kEyeMaxRollDeg) {
        m_values[idx(Gesture::EyesClosed)] = 0;
        m_values[idx(Gesture::WinkLeft)] = 0;
        m_values[idx(Gesture::WinkRight)] = 0;
    }
    m_values[idx(Gesture::MouthOpen)] = m.mouthGap - m_mouthRest.value();
    m_values[idx(Gesture::BrowsRaised)] = ratio(m.browHeight, m_browRest.value()) - 1;
    // Turning to one's left moves the nose to the right of an unmirrored picture (+yaw).
    const double yaw = (m.yawDeg - m_yawRest.value()) * (m_params.mirrored ? -1 : 1);
    m_values[idx(Gesture::TurnLeft)] = yaw;
    m_values[idx(Gesture::TurnRight)] = -yaw;
    m_values[idx(Gesture::Nod)] = m.pitchDeg - m_pitchRest.value();
    // Median of the last three frames: one frame of slipped landmarks (motion blur, a hand
    // passing) neither starts nor breaks a gesture (lp_d12 frame 126: the lip gap reads 0.06
    // in the middle of a wide-open mouth). Costs one frame of latency.
    for (std::size_t g = 0; g < kGestureCount; ++g) {
        auto &h = m_history[g];
        h[0] = h[1];
        h[1] = h[2];
        h[2] = m_values[g];
        if (m_historyFrames >= 2) {
            const double a = h[0], b = h[1], c = h[2];
            m_values[g] = std::max(std::min(a, b), std::min(std::max(a, b), c));
        }
    }
    ++m_historyFrames;
}

EngineOutput GestureEngine::process(const FaceFrame &frame) {
    EngineOutput out;
    m_measures = measureFace(frame);
    // Only the pointer's pose source uses the head pose: with the nose source (the default)
    // no cv::solvePnP runs.
    if (m_measures.valid && m_params.pointerParams.source == PointerSource::Pose) {
        if (const auto pose = m_pose.estimate(frame)) {
            m_measures.poseValid = true;
            m_measures.facingX = pose->facingX;
            m_measures.facingY = pose->facingY;
            m_measures.poseYawDeg = pose->yawDeg;
            m_measures.posePitchDeg = pose->pitchDeg;
            m_measures.poseRollDeg = pose->rollDeg;
        }
    } else {
        m_pose.reset();
    }
    out.problem = problemOf(frame, m_measures);
    if (out.problem != FaceProblem::None) {
        // Lost, covered, turned away, a second face: no command can be trusted, and when the
        // face is back every gesture must first be seen at rest.
        for (auto &d : m_detectors)
            d.disarm();
        if (out.problem == FaceProblem::NoFace)
            m_pointer.faceLost();
        m_pointer.skipFrame();
        m_goodFrames = std::min(m_goodFrames, kWarmupFrames);
        m_values.fill(0);
        m_historyFrames = 0;
        return out;
    }
    // Away for longer than a glance (someone else may sit down now): learn the face afresh.
    if (m_lastGoodMs && frame.timeMs - *m_lastGoodMs > kForgetFaceMs)
        m_goodFrames = 0;
    m_lastGoodMs = frame.timeMs;
    if (m_goodFrames == 0) {
        // A new face (or the first): its baselines are its own.
        for (auto &b : m_earOpen)
            b.clear();
        for (auto &b : m_bandOpen)
            b.clear();
        m_mouthRest.clear();
        m_browRest.clear();
        m_yawRest.clear();
        m_pitchRest.clear();
        m_rollRest.clear();
    }
    updateBaselines(m_measures);
    ++m_goodFrames;
    computeValues(m_measures);
    out.warmedUp = m_goodFrames > kWarmupFrames;

    const bool gapOver =
        !m_lastCommand || frame.timeMs - *m_lastCommand >= m_params.commandGapMs;
    // Every enabled detector sees the frame; if two are due on the same frame the one
    // furthest above its threshold gives the command and the other is spent ("never two
    // commands at once", as MindWave's rule).
    std::optional<Gesture> winner;
    double best = 0;
    std::vector<Gesture> fired;
    for (Gesture g : kAllGestures) {
        const GestureRule &rule = m_params.rules[idx(g)];
        if (!rule.enabled())
            continue;
        auto &d = m_detectors[idx(g)];
        if (!out.warmedUp) {
            d.watch(m_values[idx(g)]);
            continue;
        }
        if (d.update(m_values[idx(g)], frame.timeMs, gapOver)) {
            fired.push_back(g);
            const double margin = m_values[idx(g)] / std::max(1e-9, rule.threshold);
            if (!winner || margin > best) {
                winner = g;
                best = margin;
            }
        }
    }
    if (winner) {
        const GestureRule &rule = m_params.rules[idx(*winner)];
        m_lastCommand = frame.timeMs;
        switch (rule.action) {
        case Action::Recentre:
            m_pointer.recentre();
            break;
        case Action::PausePointer:
            m_pointer.setPaused(!m_pointer.paused());
            break;
        default:
            break;
        }
        out.commands.push_back({*winner, rule.action, m_values[idx(*winner)]});
    }

    if (m_params.pointer) {
        bool frozen = false;
        for (Gesture g : kAllGestures) {
            const GestureRule &rule = m_params.rules[idx(g)];
            if (rule.enabled() && (m_detectors[idx(g)].rising() ||
                                   m_values[idx(g)] >= m_params.freezeFraction * rule.threshold))
                frozen = true;
        }
        out.pointer = m_pointer.update(m_measures, frame.timeMs, frozen);
    } else {
        m_pointer.skipFrame();
    }
    return out;
}

} // namespace quadrobot::facegesture
