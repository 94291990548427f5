// SPDX-License-Identifier: GPL-3.0-or-later
#include "audiosource.h"

#include "audiofile.h"

#include <QAudioDevice>
#include <QAudioFormat>
#include <QAudioSource>
#include <QMediaDevices>

#include <algorithm>
#include <cstring>

namespace quadrobot::speech {

AudioSource::~AudioSource() = default;

void AudioSource::deliver(std::vector<std::int16_t> samples) {
    if (samples.empty())
        return;
    m_position += static_cast<std::int64_t>(samples.size());
    emit samplesReady(samples);
}

BufferAudioSource::BufferAudioSource(std::vector<std::int16_t> samples, bool realtime, int blockMs,
                                     QObject *parent)
    : AudioSource(parent), m_samples(std::move(samples)), m_realtime(realtime),
      m_blockSamples(static_cast<std::size_t>(std::max(1, blockMs)) * kSampleRate / 1000) {
    m_timer.setTimerType(Qt::PreciseTimer);
    m_timer.setInterval(std::max(1, blockMs / 2));
    connect(&m_timer, &QTimer::timeout, this, &BufferAudioSource::deliverDue);
}

void BufferAudioSource::start() {
    m_stopped = false;
    if (m_realtime) {
        m_clock.start();
        m_timer.start();
        return;
    }
    // As fast as the consumer can take it: one synchronous pass.
    while (!m_stopped && m_next < m_samples.size()) {
        const std::size_t n = std::min(m_blockSamples, m_samples.size() - m_next);
        deliver({m_samples.begin() + static_cast<std::ptrdiff_t>(m_next),
                 m_samples.begin() + static_cast<std::ptrdiff_t>(m_next + n)});
        m_next += n;
    }
    if (!m_stopped)
        emit finished();
}

void BufferAudioSource::stop() {
    m_stopped = true;
    m_timer.stop();
}

void BufferAudioSource::deliverDue() {
    // Deliver whole blocks whose last sample has "been spoken" by now; the clock, not the
    // timer count, decides, so a late timer does not make the stream drift.
    const auto due = static_cast<std::size_t>(m_clock.nsecsElapsed() / 1000 * kSampleRate / 1000000);
    while (m_next < m_samples.size() && m_next + m_blockSamples <= due) {
        const std::size_t n = std::min(m_blockSamples, m_samples.size() - m_next);
        deliver({m_samples.begin() + static_cast<std::ptrdiff_t>(m_next),
                 m_samples.begin() + static_cast<std::ptrdiff_t>(m_next + n)});
        m_next += n;
    }
    if (m_next >= m_samples.size()) {
        m_timer.stop();
        emit finished();
    }
}

MicrophoneAudioSource::MicrophoneAudioSource(QString deviceName, QObject *parent)
    : AudioSource(parent), m_deviceName(std::move(deviceName)) {}

MicrophoneAudioSource::~MicrophoneAudioSource() { stop(); }

namespace {

QAudioFormat speechFormat() {
    QAudioFormat format;
    format.setSampleRate(kSampleRate);
    format.setChannelCount(1);
    format.setSampleFormat(QAudioFormat::Int16);
    return format;
}

QAudioDevice pickDevice(const QString &name) {
    if (name.isEmpty())
        return QMediaDevices::defaultAudioInput();
    for (const QAudioDevice &d : QMediaDevices::audioInputs()) {
        if (d.description().contains(name, Qt::CaseInsensitive))
            return d;
    }
    return {};
}

} // namespace

QString MicrophoneAudioSource::findDevice(const QString &deviceName, QString *why) {
    const QAudioDevice device = pickDevice(deviceName);
    if (device.isNull()) {
        *why = deviceName.isEmpty()
                   ? QStringLiteral("no microphone found (no audio capture device on this "
                                    "computer)")
                   : QStringLiteral("no microphone named \"%1\"").arg(deviceName);
        return {};
    }
    if (!device.isFormatSupported(speechFormat())) {
        *why = QStringLiteral("the microphone \"%1\" cannot record 16 kHz mono 16-bit audio")
                   .arg(device.description());
        return {};
    }
    return device.description();
}

void MicrophoneAudioSource::start() {
    const QAudioDevice device = pickDevice(m_deviceName);
    QString why;
    if (findDevice(m_deviceName, &why).isEmpty()) {
        emit failed(why);
        return;
    }
    m_audio = std::make_unique<QAudioSource>(device, speechFormat());
    // 100 ms of buffer: small enough not to add latency, large enough that a busy shared CPU
    // does not drop samples.
    m_audio->setBufferSize(kSampleRate / 10 * 2);
    connect(m_audio.get(), &QAudioSource::stateChanged, this, [this](QAudio::State state) {
        if (state == QAudio::StoppedState && m_audio && m_audio->error() != QAudio::NoError)
            emit failed(QStringLiteral("the microphone stopped delivering audio (error %1)")
                            .arg(static_cast<int>(m_audio->error())));
    });
    m_io = m_audio->start();
    if (!m_io) {
        emit failed(QStringLiteral("cannot open the microphone \"%1\"").arg(device.description()));
        return;
    }
    connect(m_io, &QIODevice::readyRead, this, &MicrophoneAudioSource::readAvailable);
}

void MicrophoneAudioSource::stop() {
    if (m_audio)
        m_audio->stop();
    m_io = nullptr;
}

void MicrophoneAudioSource::readAvailable() {
    if (!m_io)
        return;
    const QByteArray bytes = m_io->readAll();
    std::vector<std::int16_t> samples(static_cast<std::size_t>(bytes.size()) / 2);
    std::memcpy(samples.data(), bytes.constData(), samples.size() * 2);
    deliver(std::move(samples));
}

} // namespace quadrobot::speech
