// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <deque>
#include <vector>

namespace quadrobot::speech {

/// Cuts a 16 kHz sample stream into utterances at silence-to-speech and speech-to-silence
/// transitions (thesis 3.5.5) with a frame-energy detector over an adaptive noise floor.
/// Used where the recogniser has no voice-activity detector of its own (GoogleSpeech).
class UtteranceSegmenter {
public:
    struct Params {
        double minSpeechDb = -45.0;  ///< dBFS a frame must exceed to be speech at all
        double aboveFloorDb = 12.0;  ///< ... and its margin over the tracked noise floor, dB
        int onsetMs = 30;            ///< speech this long starts an utterance
        int hangoverMs = 300;        ///< silence this long ends it
        int prerollMs = 200;         ///< audio kept before the onset (soft consonants)
        int maxUtteranceMs = 8000;   ///< cut here (short command utterances only)
    };
    struct Utterance {
        std::int64_t startSample = 0; ///< stream position of the first sample
        std::int64_t endSample = 0;   ///< stream position after the last speech frame
        std::vector<std::int16_t> samples;
    };

    UtteranceSegmenter() : UtteranceSegmenter(Params{}) {}
    explicit UtteranceSegmenter(Params params);

    /// Feeds samples; returns the utterances that ended inside them.
    std::vector<Utterance> process(const std::int16_t *samples, std::size_t count);
    /// Ends the stream: returns a pending utterance, if any.
    std::vector<Utterance> flush();
    bool inSpeech() const { return m_inSpeech; }

private:
    void processFrame(const std::int16_t *frame, std::vector<Utterance> *out);

    Params m_p;
    std::vector<std::int16_t> m_partial;  ///< samples of an incomplete frame
    std::deque<std::int16_t> m_preroll;
    std::int64_t m_position = 0;
    double m_floorDb = -90.0;
    bool m_floorInit = false;
    bool m_inSpeech = false;
    int m_speechRun = 0;
    int m_silenceRun = 0;
    Utterance m_current;
};

} // namespace quadrobot::speech
