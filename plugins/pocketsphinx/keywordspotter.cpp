// SPDX-License-Identifier: GPL-3.0-or-later
#include "keywordspotter.h"

#include "audiofile.h"

#include <QFileInfo>
#include <QRegularExpression>
#include <QTemporaryFile>

#include <pocketsphinx.h>
#include <sphinxbase/err.h>

#include <algorithm>
#include <cmath>
#include <mutex>

namespace quadrobot::speech {

namespace {

// The keyphrase search restarts after this much audio without a keyword, so its phone-loop
// history and frame counters stay small during hours of listening.
constexpr std::int64_t kRestartSamples = 30LL * kSampleRate;
constexpr int kFrameSamples = kSampleRate / 100; // PocketSphinx frames are 10 ms
// Speech flags kept for the isolation check: 5 s covers any keyword plus its pause.
constexpr std::size_t kHistoryFrames = 500;
// A frame is speech when it is this far above the tracked noise floor (dB) and above an
// absolute level (dBFS): the same rule as the utterance segmenter.
constexpr double kAboveFloorDb = 12.0;
constexpr double kMinSpeechDb = -45.0;

void silencePocketSphinxLog() {
    // PocketSphinx logs every configuration value and per-utterance statistics to stderr;
    // our own logger reports what matters.
    static std::once_flag once;
    std::call_once(once, [] { err_set_logfp(nullptr); });
}

} // namespace

KeywordSpotter::KeywordSpotter() = default;

KeywordSpotter::~KeywordSpotter() {
    if (m_ps)
        ps_free(m_ps);
}

QString KeywordSpotter::defaultAcousticModel() {
    return QStringLiteral(QUADROBOT_POCKETSPHINX_MODELDIR "/en-us/en-us");
}

QString KeywordSpotter::defaultDictionary() {
    return QStringLiteral(QUADROBOT_POCKETSPHINX_MODELDIR "/en-us/cmudict-en-us.dict");
}

bool KeywordSpotter::open(const Config &config, QString *error) {
    silencePocketSphinxLog();
    m_config = config;
    const QString hmm = config.acousticModel.isEmpty() ? defaultAcousticModel() : config.acousticModel;
    const QString dict = config.dictionary.isEmpty() ? defaultDictionary() : config.dictionary;
    if (!QFileInfo::exists(hmm + QStringLiteral("/mdef"))) {
        *error = QStringLiteral("%1: not a PocketSphinx acoustic model (no mdef; install "
                                "pocketsphinx-en-us)")
                     .arg(hmm);
        return false;
    }
    if (!QFileInfo(dict).isFile()) {
        *error = QStringLiteral("%1: no such pronunciation dictionary").arg(dict);
        return false;
    }
    const QByteArray hmmPath = QFile::encodeName(hmm);
    const QByteArray dictPath = QFile::encodeName(dict);
    const QByteArray delay = QByteArray::number(config.reportDelayFrames);
    // -remove_silence no: the keyphrase search sees every frame, so its frame numbers are
    // stream time (needed to fire at the keyword's end) and no word onset is clipped by
    // the silence detector.
    cmd_ln_t *cmd = cmd_ln_init(nullptr, ps_args(), TRUE, "-hmm", hmmPath.constData(), "-dict",
                                dictPath.constData(), "-remove_silence", "no", "-dither", "yes", "-seed", "1",
                                "-kws_delay", delay.constData(), nullptr);
    if (!cmd) {
        *error = QStringLiteral("PocketSphinx refused its configuration");
        return false;
    }
    m_ps = ps_init(cmd);
    cmd_ln_free_r(cmd);
    if (!m_ps) {
        *error = QStringLiteral("%1: PocketSphinx could not load this model").arg(hmm);
        return false;
    }
    for (auto it = config.pronunciations.cbegin(); it != config.pronunciations.cend(); ++it) {
        const QByteArray word = it.key().toLower().toUtf8();
        const QByteArray phones = it.value().simplified().toUpper().toUtf8();
        char *known = ps_lookup_word(m_ps, word.constData());
        if (known) {
            ckd_free(known);
            continue; // the dictionary already has it
        }
        if (ps_add_word(m_ps, word.constData(), phones.constData(), FALSE) < 0) {
            *error = QStringLiteral("pronunciations: \"%1\": \"%2\" are not phones of this model")
                         .arg(it.key(), it.value());
            return false;
        }
    }
    QTemporaryFile kws;
    if (!kws.open()) {
        *error = QStringLiteral("cannot write the keyword list: %1").arg(kws.errorString());
        return false;
    }
    for (const Keyword &k : config.keywords.keywords()) {
        for (const QString &w : k.phrase.split(QLatin1Char(' '))) {
            char *known = ps_lookup_word(m_ps, w.toUtf8().constData());
            if (!known) {
                *error = QStringLiteral("keyword \"%1\": \"%2\" is not in the dictionary; give "
                                        "its phones in \"pronunciations\" (e.g. %2=N EH K S T)")
                             .arg(k.phrase, w);
                return false;
            }
            ckd_free(known);
        }
        // The keyword-list file format: "phrase /1e-20/" per line.
        kws.write(QStringLiteral("%1 /1e%2/\n").arg(k.phrase).arg(k.thresholdExponent).toUtf8());
    }
    kws.flush();
    if (ps_set_kws(m_ps, "keywords", QFile::encodeName(kws.fileName()).constData()) < 0 ||
        ps_set_search(m_ps, "keywords") < 0) {
        *error = QStringLiteral("PocketSphinx refused the keyword list");
        return false;
    }
    m_position = 0;
    m_uttStartSample = 0;
    m_frames = 0;
    m_floorInit = false;
    m_partialFrame.clear();
    m_speechFrames.assign(kHistoryFrames, false);
    ps_start_utt(m_ps);
    return true;
}

void KeywordSpotter::restartUtterance() {
    ps_end_utt(m_ps);
    ps_start_utt(m_ps);
    m_uttStartSample = m_position;
}

void KeywordSpotter::trackEnergy(const std::int16_t *samples, std::size_t count) {
    for (std::size_t i = 0; i < count; ++i) {
        m_partialFrame.push_back(samples[i]);
        if (m_partialFrame.size() < kFrameSamples)
            continue;
        double e = 0;
        for (std::int16_t v : m_partialFrame)
            e += static_cast<double>(v) * v;
        m_partialFrame.clear();
        const double db = 20.0 * std::log10(std::max(std::sqrt(e / kFrameSamples) / 32768.0, 1e-6));
        // Floor: drops to quiet frames at once, rises 0.05 dB per frame (5 dB/s).
        if (!m_floorInit || db < m_floorDb) {
            m_floorDb = db;
            m_floorInit = true;
        } else {
            m_floorDb = std::min(db, m_floorDb + 0.05);
        }
        m_speechFrames[static_cast<std::size_t>(m_frames) % kHistoryFrames] =
            db > kMinSpeechDb && db > m_floorDb + kAboveFloorDb;
        ++m_frames;
    }
}

bool KeywordSpotter::silentBefore(std::int64_t startFrame) const {
    const std::int64_t span = m_config.isolationMs / 10;
    // Three frames of slack: the decoder's keyword start may sit a little early or late.
    const std::int64_t to = startFrame - 3;
    const std::int64_t from = std::max<std::int64_t>(0, to - span);
    for (std::int64_t f = from; f < to; ++f) {
        if (f < m_frames - static_cast<std::int64_t>(kHistoryFrames) || f >= m_frames)
            continue;
        if (m_speechFrames[static_cast<std::size_t>(f) % kHistoryFrames])
            return false;
    }
    return true;
}

std::vector<KeywordSpotter::Detection> KeywordSpotter::collect() {
    std::vector<Detection> out;
    if (!ps_get_hyp(m_ps, nullptr))
        return out;
    for (ps_seg_t *seg = ps_seg_iter(m_ps); seg; seg = ps_seg_next(seg)) {
        // Alternative pronunciations come back as "next(2)"; the keyword is "next".
        QString word = QString::fromUtf8(ps_seg_word(seg));
        static const QRegularExpression kAlternative(QStringLiteral("\\(\\d+\\)"));
        word.remove(kAlternative);
        const Keyword *k = m_config.keywords.find(word);
        if (!k)
            continue;
        int sf = 0;
        int ef = 0;
        ps_seg_frames(seg, &sf, &ef);
        const std::int64_t startFrame = m_uttStartSample / kFrameSamples + sf;
        if (m_config.isolationMs > 0 && !silentBefore(startFrame))
            continue; // inside running speech: part of a sentence, not a command
        Detection d;
        d.keyword = k;
        d.keywordEndSample = m_uttStartSample + static_cast<std::int64_t>(ef + 1) * kFrameSamples;
        d.reportedSample = m_position;
        out.push_back(d);
    }
    return out;
}

std::vector<KeywordSpotter::Detection> KeywordSpotter::process(const std::int16_t *samples,
                                                               std::size_t count) {
    if (!m_ps || count == 0)
        return {};
    trackEnergy(samples, count);
    ps_process_raw(m_ps, samples, count, FALSE, FALSE);
    m_position += static_cast<std::int64_t>(count);
    const char *hyp = ps_get_hyp(m_ps, nullptr);
    const bool anyDetection = hyp && *hyp;
    auto found = collect();
    // A detection, accepted or not, is consumed: restarting the search keeps it from being
    // reported again with the next block (PocketSphinx's own continuous keyword loop does
    // the same).
    if (anyDetection || m_position - m_uttStartSample > kRestartSamples)
        restartUtterance();
    return found;
}

std::vector<KeywordSpotter::Detection> KeywordSpotter::finish() {
    if (!m_ps)
        return {};
    ps_end_utt(m_ps);
    auto found = collect();
    ps_start_utt(m_ps);
    m_uttStartSample = m_position;
    return found;
}

} // namespace quadrobot::speech
