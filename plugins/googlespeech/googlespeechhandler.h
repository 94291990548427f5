// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "httpposter.h"
#include "keywordtable.h"
#include "utterancesegmenter.h"

#include "quadrobot/plugin/icontrolhandler.h"
#include "quadrobot/threadwakeup.h"

#include <QByteArray>
#include <QQueue>
#include <QThread>
#include <QUrl>

#include <deque>
#include <memory>
#include <mutex>

namespace quadrobot::speech {
class AudioSource;
}

namespace quadrobot::plugins {

class UtteranceWorker;

/// The GoogleSpeech control handler (thesis 3.5.6): cuts the microphone (or file) stream
/// into short utterances, sends each to Google Cloud Speech-to-Text v1 `speech:recognize`
/// and maps the words of the transcript through the same keyword table as PocketSphinx.
/// Without an API key or network it reports Unavailable and does nothing else.
class GoogleSpeechHandler : public IControlHandler {
    Q_OBJECT
public:
    struct Params {
        speech::KeywordTable keywords;
        QString apiKey;       ///< empty: no key (see keyFromEnvironment())
        QUrl endpoint{QStringLiteral("https://speech.googleapis.com")};
        QString languageCode = QStringLiteral("en-US");
        int timeoutMs = 5000; ///< per request
        double minConfidence = 0.0; ///< alternatives below this (0..1) are ignored
        QString audioFile;
        bool realtime = true;
        QString device;
        speech::UtteranceSegmenter::Params segmenter;
    };
    /// The environment variable read when the apiKey parameter is empty.
    static constexpr const char *kKeyVariable = "GOOGLE_SPEECH_API_KEY";

    explicit GoogleSpeechHandler(Params params, QObject *parent = nullptr);
    ~GoogleSpeechHandler() override;

    void start() override;
    int requestsSent() const { return m_sent; }

    /// The JSON body of a `speech:recognize` request for 16 kHz LINEAR16 \a pcm.
    static QByteArray requestBody(const QByteArray &pcm, const QString &languageCode,
                                  const QStringList &phrases);

signals:
    /// One utterance was recognised (\a transcript may be empty: no speech found).
    void transcriptReceived(const QString &transcript, double confidence);
    void streamFinished();

private:
    void enqueue(const QByteArray &pcm, double endMs);
    void sendNext();
    void onReply(const HttpPoster::Result &reply);

    Params m_params;
    void takeWorkerEvents();

    HttpPoster m_network;
    /// The worker's events are waiting (declared before m_thread: it outlives the thread).
    ThreadWakeup m_workerEvents{[this] { takeWorkerEvents(); }};
    QThread m_thread;
    UtteranceWorker *m_worker = nullptr;
    QQueue<QByteArray> m_pending;
    bool m_inFlight = false;
    bool m_sourceFinished = false;
    int m_sent = 0;
};

/// Worker-thread side: audio source -> utterance segmenter -> utterances (PCM bytes).
class UtteranceWorker : public QObject {
    Q_OBJECT
public:
    /// \a wakeup: woken (from this worker's thread) when events are waiting.
    UtteranceWorker(GoogleSpeechHandler::Params params, ThreadWakeup *wakeup);
    ~UtteranceWorker() override;

    /// What the worker tells the handler, in order.
    struct Event {
        enum class Kind { Ready, Failed, Utterance, Finished } kind;
        QString text;   ///< Ready: what is listened to; Failed: why not
        QByteArray pcm; ///< Utterance: 16 kHz LINEAR16 samples
        double endMs = 0; ///< Utterance: where it ends in the stream, ms
    };
    /// The events since the last call, oldest first (any thread; the handler calls it when
    /// its wakeup fires).
    std::deque<Event> takeEvents();

public slots:
    void run();
    /// Closes the audio source; called in the worker's thread when its event loop has ended.
    void closeSource();

private:
    void openSource();
    void emitAll(const std::vector<speech::UtteranceSegmenter::Utterance> &utterances);
    /// Hands \a event to the GUI thread under m_eventsMutex and an eventfd wake-up rather than
    /// as queued signal arguments, which Qt copies in this thread after anything we could
    /// annotate and orders with a futex TSan cannot see (docs/reliability.md
    /// "ThreadSanitizer", rows 11, 18).
    void post(Event event);

    ThreadWakeup *m_wakeup;
    std::mutex m_eventsMutex;
    std::deque<Event> m_events; ///< under m_eventsMutex
    GoogleSpeechHandler::Params m_params;
    speech::UtteranceSegmenter m_segmenter;
    std::unique_ptr<speech::AudioSource> m_source;
};

} // namespace quadrobot::plugins
