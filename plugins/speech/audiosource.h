// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>

#include <cstdint>
#include <memory>
#include <vector>

class QAudioSource;
class QIODevice;

namespace quadrobot::speech {

/// A stream of 16 kHz mono 16-bit samples (thesis 3.5.5: "the speech recognizer library
/// continuously records sounds from the microphone"). Lives on the speech worker thread;
/// consumers in the same thread connect directly to samplesReady().
class AudioSource : public QObject {
    Q_OBJECT
public:
    using QObject::QObject;
    ~AudioSource() override;
    /// Starts delivering samples; problems arrive as failed().
    virtual void start() = 0;
    virtual void stop() = 0;
    /// Samples delivered so far (the stream clock, 1 sample = 1/16 ms).
    std::int64_t position() const { return m_position; }

signals:
    /// \a samples follow the previous block without a gap.
    void samplesReady(const std::vector<std::int16_t> &samples);
    /// The stream ended (end of file); a microphone never finishes by itself.
    void finished();
    /// The source cannot deliver (no microphone, device lost); \a message is for people.
    void failed(const QString &message);

protected:
    void deliver(std::vector<std::int16_t> samples);

private:
    std::int64_t m_position = 0;
};

/// Plays samples from memory (a WAV/raw file, a synthesised test stream) in blocks of
/// \a blockMs, either at the pace of real time (replay, latency tests) or as fast as the
/// consumer takes them (checking recordings).
class BufferAudioSource : public AudioSource {
    Q_OBJECT
public:
    BufferAudioSource(std::vector<std::int16_t> samples, bool realtime, int blockMs = 20,
                      QObject *parent = nullptr);
    void start() override;
    void stop() override;

private:
    void deliverDue();

    std::vector<std::int16_t> m_samples;
    bool m_realtime;
    std::size_t m_blockSamples;
    std::size_t m_next = 0;
    QTimer m_timer;
    QElapsedTimer m_clock;
    bool m_stopped = false;
};

/// The default (or a named) capture device through Qt Multimedia, 16 kHz mono 16-bit.
class MicrophoneAudioSource : public AudioSource {
    Q_OBJECT
public:
    /// \a deviceName: empty for the system default, else part of the device description.
    explicit MicrophoneAudioSource(QString deviceName, QObject *parent = nullptr);
    ~MicrophoneAudioSource() override;
    void start() override;
    void stop() override;

    /// The description of the capture device that would be used, or empty (and *why says
    /// why, e.g. "no microphone found") when there is none.
    static QString findDevice(const QString &deviceName, QString *why);

private:
    void readAvailable();

    QString m_deviceName;
    std::unique_ptr<QAudioSource> m_audio;
    QIODevice *m_io = nullptr;
};

} // namespace quadrobot::speech
