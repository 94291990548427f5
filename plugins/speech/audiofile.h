// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>

#include <cstdint>
#include <optional>
#include <vector>

namespace quadrobot::speech {

/// The one sample format of the speech front end: 16 kHz, 16-bit signed, mono. PocketSphinx's
/// en-us model and Google's LINEAR16 request both take it without conversion.
inline constexpr int kSampleRate = 16000;

/// Reads a WAV (or any format libsndfile knows) or a headerless ".raw" file (16 kHz 16-bit LE
/// mono, the PocketSphinx test format). Multi-channel audio is mixed down to mono. Returns
/// nothing and sets *error ("FILE: ...") when the file is missing, malformed, empty or not
/// sampled at 16 kHz.
std::optional<std::vector<std::int16_t>> readAudioFile(const QString &path, QString *error);

/// Writes 16 kHz mono 16-bit PCM as a WAV file.
bool writeWavFile(const QString &path, const std::vector<std::int16_t> &samples, QString *error);

/// Writes 16 kHz mono 16-bit PCM as a new WAV file, atomically: the file appears complete or
/// not at all (written beside it, then renamed). An existing \a path is never replaced: then,
/// as on any other failure, it returns false with *error ("FILE: ...") and writes nothing.
bool writeNewWavFile(const QString &path, const std::vector<std::int16_t> &samples,
                     QString *error);

/// Milliseconds of audio in \a samples samples at kSampleRate.
inline double samplesToMs(std::int64_t samples) {
    return static_cast<double>(samples) * 1000.0 / kSampleRate;
}

} // namespace quadrobot::speech
