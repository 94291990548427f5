// SPDX-License-Identifier: GPL-3.0-or-later
#include "benchcorpus.h"

#include "audiofile.h"

#include <QDir>
#include <QFile>
#include <QTextStream>

namespace quadrobot::speech::corpus {

namespace {
// Gaps long enough that the decoder's 1 s match window never spans two keywords.
constexpr int kKeywordGapMs = 1500;
constexpr int kSentenceGapMs = 500;

struct Noise {
    QString colour; ///< sox synth noise type
    double snrDb;
};
// Tuning: pink noise at 15 dB (a quiet room with a fan) and 10 dB (a television in the room).
// Held out: other colours and levels, so that a parameter cannot fit one noise spectrum.
const QList<Noise> kTuningNoise = {{QStringLiteral("pinknoise"), 15.0},
                                   {QStringLiteral("pinknoise"), 10.0}};
const QList<Noise> kHeldOutNoise = {{QStringLiteral("brownnoise"), 12.0},
                                    {QStringLiteral("whitenoise"), 18.0}};

std::vector<std::int16_t> withLeadingSilence(const std::vector<std::int16_t> &clip, int ms) {
    auto padded = std::vector<std::int16_t>(static_cast<std::size_t>(ms) * kSampleRate / 1000, 0);
    padded.insert(padded.end(), clip.begin(), clip.end());
    return padded;
}
} // namespace

std::optional<BenchCorpus> buildBenchCorpus(const QStringList &phrases,
                                            const QString &sharedDataDir, int backgroundVoices,
                                            QString *error, CorpusSet set) {
    BenchCorpus c;
    const bool heldOut = set == CorpusSet::HeldOut;
    const auto voices = heldOut ? heldOutVoices() : standardVoices();
    const auto &noises = heldOut ? kHeldOutNoise : kTuningNoise;
    for (const Voice &v : voices) {
        for (const QString &phrase : phrases) {
            auto clip = synthesize(phrase, v, error);
            if (!clip)
                return std::nullopt;
            c.keywords.append(*clip, phrase, kKeywordGapMs);
            // The noise goes on through the pause before the word, as a fan or a television
            // in the room does: the detector must find the word in noise, not at the moment
            // the noise starts.
            const auto padded = withLeadingSilence(*clip, kKeywordGapMs);
            for (const Noise &n : noises) {
                auto noisy = addNoise(padded, n.snrDb, error, n.colour);
                if (!noisy)
                    return std::nullopt;
                c.keywords.append(*noisy, phrase, 0, speechEnd(padded));
            }
        }
    }
    c.keywords.append(std::vector<std::int16_t>(kSampleRate, 0), {}, 0);
    const int nv = std::min<int>(backgroundVoices, static_cast<int>(voices.size()));
    const QStringList sentences = heldOut ? heldOutSentences() : conversationSentences();
    for (int i = 0; i < nv; ++i) {
        for (const QString &s : sentences) {
            auto clip = synthesize(s, voices[i], error);
            if (!clip)
                return std::nullopt;
            c.background.append(*clip, {}, kSentenceGapMs);
            const auto padded = withLeadingSilence(*clip, kSentenceGapMs);
            auto noisy = addNoise(padded, noises[0].snrDb, error, noises[0].colour);
            if (!noisy)
                return std::nullopt;
            c.background.append(*noisy, {}, 0, speechEnd(padded));
        }
    }
    if (set == CorpusSet::Tuning)
        return c;
    for (const QString &path : realNonKeywordRecordings(sharedDataDir)) {
        auto clip = readAudioFile(path, error);
        if (!clip)
            return std::nullopt;
        c.background.append(*clip, {}, kSentenceGapMs);
    }
    return c;
}

bool saveStream(const Stream &s, const QString &base, QString *error) {
    if (!writeWavFile(base + QStringLiteral(".wav"), s.samples, error))
        return false;
    QFile f(base + QStringLiteral(".marks"));
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate)) {
        *error = QStringLiteral("%1: %2").arg(f.fileName(), f.errorString());
        return false;
    }
    QTextStream out(&f);
    for (const auto &m : s.marks)
        out << (m.phrase.isEmpty() ? QStringLiteral("-")
                                   : QString(m.phrase).replace(QLatin1Char(' '), QLatin1Char('_')))
            << ' ' << m.begin << ' ' << m.end << '\n';
    return true;
}

std::optional<Stream> loadStream(const QString &base, QString *error) {
    QFile f(base + QStringLiteral(".marks"));
    if (!f.open(QIODevice::ReadOnly))
        return std::nullopt;
    auto samples = readAudioFile(base + QStringLiteral(".wav"), error);
    if (!samples)
        return std::nullopt;
    Stream s;
    s.samples = std::move(*samples);
    QTextStream in(&f);
    while (!in.atEnd()) {
        const QStringList parts = in.readLine().split(QLatin1Char(' '), Qt::SkipEmptyParts);
        if (parts.size() != 3)
            continue;
        Stream::Mark m;
        m.phrase = parts[0] == QLatin1String("-")
                       ? QString()
                       : QString(parts[0]).replace(QLatin1Char('_'), QLatin1Char(' '));
        m.begin = parts[1].toLongLong();
        m.end = parts[2].toLongLong();
        s.marks.push_back(m);
    }
    return s;
}

std::optional<BenchCorpus> cachedBenchCorpus(const QStringList &phrases,
                                             const QString &sharedDataDir, int backgroundVoices,
                                             CorpusSet set, const QString &cacheDir,
                                             QString *error) {
    if (cacheDir.isEmpty())
        return buildBenchCorpus(phrases, sharedDataDir, backgroundVoices, error, set);
    const QString key = QStringLiteral("%1-%2-%3")
                            .arg(QStringList(phrases)
                                     .join(QLatin1Char('+'))
                                     .replace(QLatin1Char(' '), QLatin1Char('_')))
                            .arg(static_cast<int>(set))
                            .arg(backgroundVoices);
    const QString base = QDir(cacheDir).filePath(key);
    QString ignored;
    auto kw = loadStream(base + QStringLiteral("-keywords"), &ignored);
    auto bg = loadStream(base + QStringLiteral("-background"), &ignored);
    if (kw && bg)
        return BenchCorpus{std::move(*kw), std::move(*bg)};
    auto c = buildBenchCorpus(phrases, sharedDataDir, backgroundVoices, error, set);
    if (!c)
        return std::nullopt;
    QDir().mkpath(cacheDir);
    if (!saveStream(c->keywords, base + QStringLiteral("-keywords"), error) ||
        !saveStream(c->background, base + QStringLiteral("-background"), error))
        return std::nullopt;
    return c;
}

} // namespace quadrobot::speech::corpus
