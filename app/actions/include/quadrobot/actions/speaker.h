// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/actions/action.h"

#include <QByteArray>
#include <QObject>
#include <QString>

#include <deque>
#include <memory>
#include <optional>

class QAudioSink;
class QBuffer;

namespace quadrobot::actions {

/// Synthesised speech: 16-bit signed mono samples.
struct Pcm {
    QByteArray samples;   ///< little-endian int16
    int sampleRate = 0;   ///< Hz (espeak-ng: 22050)
    double durationS() const;
    /// Root mean square of the samples, 0..32767.
    double rms() const;
};

/// Text to speech with espeak-ng (thesis use case 3: "Input text ... extended with text to
/// speech"). espeak-ng because it speaks Lithuanian (lt) as well as English, is a Debian
/// package, and renders into memory (AUDIO_OUTPUT_SYNCHRONOUS), so the same path is tested
/// with a WAV file and played through Qt Multimedia. Qt TextToSpeech 6.4 can only play to a
/// speech-dispatcher daemon and cannot render to a buffer (synthesize() came in 6.6).
class SpeechSynthesizer {
public:
    /// Renders \a text with the voice, rate and volume of \a speech. Thread-safe (espeak-ng is
    /// one global engine; calls are serialised). nullopt and *error on an unknown voice.
    static std::optional<Pcm> render(const QString &text, const ActionSettings::Speech &speech,
                                     QString *error);
    /// Writes a RIFF/WAVE PCM file.
    static bool writeWav(const Pcm &pcm, const QString &path, QString *error);
};

/// Speaks texts one after another without blocking the GUI thread: synthesis runs on the
/// global thread pool, playback through QAudioSink (or, with output="file", a WAV file per
/// utterance). spoken(id, ok, message) follows each speak().
class Speaker : public QObject {
    Q_OBJECT
public:
    explicit Speaker(ActionSettings::Speech settings, QObject *parent = nullptr);
    ~Speaker() override;

    void speak(int id, const QString &text);
    const ActionSettings::Speech &settings() const { return m_settings; }

signals:
    void spoken(int id, bool ok, const QString &message);

private:
    struct Job {
        int id = 0;
        QString text;
    };
    void next();
    void rendered(int id, const QString &text, std::optional<Pcm> pcm, const QString &error);
    void play(int id, const Pcm &pcm);
    void finishPlayback(bool ok, const QString &message);

    ActionSettings::Speech m_settings;
    std::deque<Job> m_queue;
    bool m_busy = false;
    int m_playingId = -1;
    int m_fileCounter = 0;
    std::unique_ptr<QAudioSink> m_sink;
    std::unique_ptr<QBuffer> m_buffer;
    QByteArray m_playing;
};

} // namespace quadrobot::actions
