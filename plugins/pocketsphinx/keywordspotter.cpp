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
// Audio kept for the verifier: the keyword, the silence before it and the longest utterance
// it waits for (maxUtteranceMs) fit in 4 s.
constexpr std::size_t kHistorySamples = 4 * kSampleRate;
// Silence before the keyword given to the verifier: the language model decodes a word best
// with some silence on both sides, and the first pass's start may be a few frames late.
constexpr std::int64_t kVerifyPrerollSamples = kSampleRate / 5; // 200 ms
// Audio after the last loud frame given to the verifier: the release of a final stop
// consonant ("nex-t") is quiet and lasts up to ~80 ms.
constexpr std::int64_t kVerifyTailSamples = kSampleRate / 10; // 100 ms
// The first pass aligns a keyword's start up to ~25 frames after the energy onset
// (measured on the benchmark's clean clips: onset 165, aligned 181..190): more speech
// than that before it means other words came first.
constexpr std::int64_t kLeadFrames = 30;
// Speech this long (frames) after the first pass's keyword end is another word, not the
// keyword's own fading end (measured: the aligned end is up to ~15 frames early).
constexpr std::int64_t kTrailFrames = 25;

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
    if (m_lm)
        ps_free(m_lm);
}

QString KeywordSpotter::defaultAcousticModel() {
    return QStringLiteral(QUADROBOT_POCKETSPHINX_MODELDIR "/en-us/en-us");
}

QString KeywordSpotter::defaultDictionary() {
    return QStringLiteral(QUADROBOT_POCKETSPHINX_MODELDIR "/en-us/cmudict-en-us.dict");
}

QString KeywordSpotter::defaultLanguageModel() {
    return QStringLiteral(QUADROBOT_POCKETSPHINX_MODELDIR "/en-us/en-us.lm.bin");
}

bool KeywordSpotter::addPronunciations(ps_decoder_s *ps, QString *error) {
    for (auto it = m_config.pronunciations.cbegin(); it != m_config.pronunciations.cend(); ++it) {
        const QByteArray word = it.key().toLower().toUtf8();
        const QByteArray phones = it.value().simplified().toUpper().toUtf8();
        char *known = ps_lookup_word(ps, word.constData());
        if (known) {
            ckd_free(known);
            continue; // the dictionary already has it
        }
        // update = TRUE: the verifier's language model learns the word as well (as a
        // unigram), otherwise it could never decode an added keyword.
        if (ps_add_word(ps, word.constData(), phones.constData(), TRUE) < 0) {
            *error = QStringLiteral("pronunciations: \"%1\": \"%2\" are not phones of this model")
                         .arg(it.key(), it.value());
            return false;
        }
    }
    return true;
}

bool KeywordSpotter::open(const Config &config, QString *error) {
    silencePocketSphinxLog();
    if (m_ps) {
        ps_free(m_ps);
        m_ps = nullptr;
    }
    if (m_lm) {
        ps_free(m_lm);
        m_lm = nullptr;
    }
    m_pending.reset();
    m_config = config;
    const QString hmm = config.acousticModel.isEmpty() ? defaultAcousticModel() : config.acousticModel;
    const QString dict = config.dictionary.isEmpty() ? defaultDictionary() : config.dictionary;
    const QString lm = config.languageModel.isEmpty() ? defaultLanguageModel() : config.languageModel;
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
    if (config.verify && !QFileInfo(lm).isFile()) {
        *error = QStringLiteral("%1: no such language model (install pocketsphinx-en-us)").arg(lm);
        return false;
    }
    const QByteArray hmmPath = QFile::encodeName(hmm);
    const QByteArray dictPath = QFile::encodeName(dict);
    const QByteArray lmPath = QFile::encodeName(lm);
    const QByteArray delay = QByteArray::number(config.reportDelayFrames);
    // -remove_silence no: the keyphrase search sees every frame, so its frame numbers are
    // stream time (needed to fire at the keyword's end) and no word onset is clipped by
    // the silence detector. -dither with a fixed seed: files contain digital zeros, and the
    // same file must always give the same commands.
    cmd_ln_t *cmd = cmd_ln_init(nullptr, ps_args(), TRUE, "-hmm", hmmPath.constData(), "-dict",
                                dictPath.constData(), "-remove_silence", "no", "-dither", "yes",
                                "-seed", "1", "-kws_delay", delay.constData(), nullptr);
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
    if (!addPronunciations(m_ps, error))
        return false;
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
    if (config.verify) {
        // The verifier decodes a short utterance from the silence before the keyword to the
        // silence after it; -remove_silence no keeps its frames aligned with the samples
        // given to it (keyword_end_ms comes from this alignment).
        cmd_ln_t *lmCmd = cmd_ln_init(nullptr, ps_args(), TRUE, "-hmm", hmmPath.constData(),
                                      "-dict", dictPath.constData(), "-lm", lmPath.constData(),
                                      "-remove_silence", "no", "-dither", "yes", "-seed", "1",
                                      nullptr);
        m_lm = lmCmd ? ps_init(lmCmd) : nullptr;
        if (lmCmd)
            cmd_ln_free_r(lmCmd);
        if (!m_lm) {
            *error = QStringLiteral("%1: PocketSphinx could not load this language model").arg(lm);
            return false;
        }
        if (!addPronunciations(m_lm, error))
            return false;
    }
    m_position = 0;
    m_uttStartSample = 0;
    m_frames = 0;
    m_floorInit = false;
    m_partialFrame.clear();
    m_speechFrames.assign(kHistoryFrames, false);
    m_history.clear();
    m_historyStart = 0;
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
        // PocketSphinx 5prealpha's keyphrase search numbers its frames from the decoder's
        // first utterance, not from the current one: a restart does not reset them (measured:
        // after a restart at frame 218 the next keyword came back as frames 410..432 with the
        // stream at frame 458). Adding the utterance start counted it twice, which put
        // keyword_end_ms too late after the first detection and made the isolation check look
        // at frames not yet heard.
        const std::int64_t startFrame = sf;
        // Without the second pass: the keyword must open an utterance (see beginVerification
        // for why the energy onset, not the aligned start, is checked).
        if (!m_config.verify && m_config.isolationMs > 0) {
            const std::int64_t onset = onsetOf(ef);
            if (onset < startFrame - kLeadFrames || !silentBefore(onset + 3))
                continue; // inside running speech: part of a sentence, not a command
        }
        Detection d;
        d.keyword = k;
        d.keywordEndSample = static_cast<std::int64_t>(ef + 1) * kFrameSamples;
        d.reportedSample = m_position;
        d.keywordStartSample = startFrame * kFrameSamples;
        out.push_back(d);
    }
    return out;
}

std::int64_t KeywordSpotter::lastSpeechFrame() const {
    for (std::int64_t f = m_frames - 1; f >= 0 && f >= m_frames - static_cast<std::int64_t>(kHistoryFrames);
         --f) {
        if (m_speechFrames[static_cast<std::size_t>(f) % kHistoryFrames])
            return f;
    }
    return -1;
}

std::int64_t KeywordSpotter::onsetOf(std::int64_t frame) const {
    const std::int64_t bridge = m_config.endSilenceMs / 10;
    const std::int64_t oldest = std::max<std::int64_t>(0, m_frames - static_cast<std::int64_t>(kHistoryFrames));
    std::int64_t onset = std::min(frame, m_frames - 1);
    std::int64_t gap = 0;
    for (std::int64_t f = onset; f >= oldest; --f) {
        if (m_speechFrames[static_cast<std::size_t>(f) % kHistoryFrames]) {
            onset = f;
            gap = 0;
        } else if (++gap > bridge) {
            break;
        }
    }
    return onset;
}

void KeywordSpotter::feedVerifier(std::int64_t upToSample) {
    upToSample = std::min(upToSample, m_position);
    if (upToSample <= m_pending->fedUntil)
        return;
    const auto from = static_cast<std::size_t>(m_pending->fedUntil - m_historyStart);
    const auto n = static_cast<std::size_t>(upToSample - m_pending->fedUntil);
    ps_process_raw(m_lm, m_history.data() + from, n, FALSE, FALSE);
    m_pending->fedUntil = upToSample;
}

void KeywordSpotter::beginVerification(const Detection &candidate, std::int64_t startFrame) {
    Pending p;
    p.detection = candidate;
    p.keywordStartFrame = startFrame;
    p.keywordEndFrame = candidate.keywordEndSample / kFrameSamples;
    // The utterance starts at the energy onset of the speech the keyword is in (the first
    // pass aligns the keyword's start late: its phone loop absorbs the first phone). The
    // keyword must open the utterance: at most kLeadFrames of speech before its aligned start.
    const std::int64_t onset = onsetOf(p.keywordEndFrame);
    if (onset < startFrame - kLeadFrames)
        return; // words before the keyword: part of a sentence
    if (m_config.isolationMs > 0 && !silentBefore(onset + 3))
        return;
    // A little silence before the onset: the language model decodes a word best with
    // silence on both sides.
    p.startSample = std::max(m_historyStart, onset * kFrameSamples - kVerifyPrerollSamples);
    p.fedUntil = p.startSample;
    ps_start_utt(m_lm);
    m_pending = p;
    feedVerifier(m_position);
}

std::vector<KeywordSpotter::Detection>
KeywordSpotter::advanceVerification(const std::int16_t *, std::size_t, bool endOfStream) {
    std::vector<Detection> out;
    if (!m_pending)
        return out;
    const std::int64_t last = lastSpeechFrame();
    // The verifier hears speech plus a short tail, not the whole pause: in the pause the
    // language model would invent short words ("you", "if") from breath and noise.
    feedVerifier((last + 1) * kFrameSamples + kVerifyTailSamples);
    const std::int64_t silentFrames = m_frames - 1 - last;
    const bool pastKeyword = m_frames > m_pending->keywordEndFrame;
    if (endOfStream || (pastKeyword && silentFrames * 10 >= m_config.endSilenceMs)) {
        // The keyword must close the utterance too: speech going on well after the keyword's
        // aligned end is a sentence that starts with a keyword-like sound.
        const bool endsWithKeyword = last <= m_pending->keywordEndFrame + kTrailFrames;
        if (!endsWithKeyword) {
            ps_end_utt(m_lm);
            m_pending.reset();
            return out;
        }
        if (auto d = finishVerification())
            out.push_back(*d);
        return out;
    }
    if ((m_frames - m_pending->keywordStartFrame) * 10 > m_config.maxUtteranceMs) {
        // Still speaking long after the keyword began: a sentence, not a command.
        ps_end_utt(m_lm);
        m_pending.reset();
    }
    return out;
}

std::optional<KeywordSpotter::Detection> KeywordSpotter::finishVerification() {
    Pending p = *m_pending;
    m_pending.reset();
    ps_end_utt(m_lm);
    if (!ps_get_hyp(m_lm, nullptr))
        return std::nullopt;
    static const QRegularExpression kAlternative(QStringLiteral("\\(\\d+\\)"));
    const QStringList expected = p.detection.keyword->phrase.split(QLatin1Char(' '));
    QStringList words;
    int lastEndFrame = -1;
    for (ps_seg_t *seg = ps_seg_iter(m_lm); seg; seg = ps_seg_next(seg)) {
        QString word = QString::fromUtf8(ps_seg_word(seg));
        // Fillers: <s>, </s>, <sil>, [NOISE], [BREATH]...: not words.
        if (word.startsWith(QLatin1Char('<')) || word.startsWith(QLatin1Char('[')))
            continue;
        word.remove(kAlternative);
        words << word;
        int sf = 0;
        int ef = 0;
        ps_seg_frames(seg, &sf, &ef);
        lastEndFrame = ef;
    }
    if (words.size() != expected.size())
        return std::nullopt; // silence only, or extra words: not the keyword on its own
    for (qsizetype i = 0; i < words.size(); ++i) {
        if (words[i] == expected[i])
            continue;
        // Homophones count ("okay" for the keyword "ok": both OW K EY): the keyword is a
        // sound, the language model only picks the commoner spelling.
        char *a = ps_lookup_word(m_lm, words[i].toUtf8().constData());
        char *b = ps_lookup_word(m_lm, expected[i].toUtf8().constData());
        const bool same = a && b && qstrcmp(a, b) == 0;
        ckd_free(a);
        ckd_free(b);
        if (!same)
            return std::nullopt;
    }
    Detection d = p.detection;
    d.keywordEndSample = p.startSample + static_cast<std::int64_t>(lastEndFrame + 1) * kFrameSamples;
    d.reportedSample = m_position;
    return d;
}

std::vector<KeywordSpotter::Detection> KeywordSpotter::process(const std::int16_t *samples,
                                                               std::size_t count) {
    if (!m_ps || count == 0)
        return {};
    trackEnergy(samples, count);
    ps_process_raw(m_ps, samples, count, FALSE, FALSE);
    m_position += static_cast<std::int64_t>(count);
    if (m_lm) {
        m_history.insert(m_history.end(), samples, samples + count);
        if (m_history.size() > 2 * kHistorySamples) {
            const std::size_t drop = m_history.size() - kHistorySamples;
            m_history.erase(m_history.begin(), m_history.begin() + static_cast<std::ptrdiff_t>(drop));
            m_historyStart += static_cast<std::int64_t>(drop);
        }
    }
    const char *hyp = ps_get_hyp(m_ps, nullptr);
    const bool anyDetection = hyp && *hyp;
    auto found = collect();
    // A detection, accepted or not, is consumed: restarting the search keeps it from being
    // reported again with the next block (PocketSphinx's own continuous keyword loop does
    // the same).
    if (anyDetection || m_position - m_uttStartSample > kRestartSamples)
        restartUtterance();
    if (!m_lm)
        return found;
    auto out = advanceVerification(samples, count, false);
    // While one candidate is being verified, later detections belong to the same utterance:
    // if it holds more than the keyword the verifier rejects it, and none of them is a
    // command said on its own.
    for (const Detection &d : found) {
        if (!m_pending)
            beginVerification(d, d.keywordStartSample / kFrameSamples);
    }
    return out;
}

std::vector<KeywordSpotter::Detection> KeywordSpotter::finish() {
    if (!m_ps)
        return {};
    ps_end_utt(m_ps);
    auto found = collect();
    ps_start_utt(m_ps);
    m_uttStartSample = m_position;
    if (!m_lm)
        return found;
    for (const Detection &d : found) {
        if (!m_pending)
            beginVerification(d, d.keywordStartSample / kFrameSamples);
    }
    return advanceVerification(nullptr, 0, true);
}

} // namespace quadrobot::speech
