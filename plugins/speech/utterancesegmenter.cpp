// SPDX-License-Identifier: GPL-3.0-or-later
#include "utterancesegmenter.h"

#include "audiofile.h"

#include <algorithm>
#include <cmath>

namespace quadrobot::speech {

namespace {
// 10 ms frames: the frame rate of the speech recognisers themselves (100 frames/s).
constexpr int kFrameSamples = kSampleRate / 100;
constexpr int kFrameMs = 10;
} // namespace

UtteranceSegmenter::UtteranceSegmenter(Params params) : m_p(params) {}

std::vector<UtteranceSegmenter::Utterance> UtteranceSegmenter::process(const std::int16_t *samples,
                                                                       std::size_t count) {
    std::vector<Utterance> out;
    for (std::size_t i = 0; i < count; ++i) {
        m_partial.push_back(samples[i]);
        if (m_partial.size() == kFrameSamples) {
            processFrame(m_partial.data(), &out);
            m_partial.clear();
        }
    }
    return out;
}

std::vector<UtteranceSegmenter::Utterance> UtteranceSegmenter::flush() {
    std::vector<Utterance> out;
    if (m_inSpeech && !m_current.samples.empty())
        out.push_back(std::move(m_current));
    m_current = {};
    m_inSpeech = false;
    return out;
}

void UtteranceSegmenter::processFrame(const std::int16_t *frame, std::vector<Utterance> *out) {
    double energy = 0;
    for (int i = 0; i < kFrameSamples; ++i)
        energy += static_cast<double>(frame[i]) * frame[i];
    const double rms = std::sqrt(energy / kFrameSamples) / 32768.0;
    const double db = 20.0 * std::log10(std::max(rms, 1e-6));
    // Noise floor: follows quiet frames down at once and rises slowly (0.05 dB a frame,
    // 5 dB/s) so that a long word does not become the floor.
    if (!m_floorInit) {
        m_floorDb = db;
        m_floorInit = true;
    } else if (db < m_floorDb) {
        m_floorDb = db;
    } else if (!m_inSpeech) {
        m_floorDb = std::min(db, m_floorDb + 0.05);
    }
    const bool speech = db > m_p.minSpeechDb && db > m_floorDb + m_p.aboveFloorDb;
    const std::int64_t frameStart = m_position;
    m_position += kFrameSamples;

    if (!m_inSpeech) {
        m_speechRun = speech ? m_speechRun + 1 : 0;
        if (m_speechRun * kFrameMs >= m_p.onsetMs) {
            m_inSpeech = true;
            m_silenceRun = 0;
            m_current = {};
            m_current.samples.assign(m_preroll.begin(), m_preroll.end());
            m_current.startSample = frameStart + kFrameSamples -
                                    static_cast<std::int64_t>(m_current.samples.size());
            m_current.samples.insert(m_current.samples.end(), frame, frame + kFrameSamples);
            m_current.endSample = m_position;
            m_preroll.clear();
            return;
        }
        m_preroll.insert(m_preroll.end(), frame, frame + kFrameSamples);
        const auto keep = static_cast<std::size_t>(m_p.prerollMs * kSampleRate / 1000);
        while (m_preroll.size() > keep)
            m_preroll.pop_front();
        return;
    }
    m_current.samples.insert(m_current.samples.end(), frame, frame + kFrameSamples);
    if (speech) {
        m_silenceRun = 0;
        m_current.endSample = m_position;
    } else {
        ++m_silenceRun;
    }
    const bool tooLong = samplesToMs(m_position - m_current.startSample) >= m_p.maxUtteranceMs;
    if (m_silenceRun * kFrameMs >= m_p.hangoverMs || tooLong) {
        out->push_back(std::move(m_current));
        m_current = {};
        m_inSpeech = false;
        m_speechRun = 0;
    }
}

} // namespace quadrobot::speech
