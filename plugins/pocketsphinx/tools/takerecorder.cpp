// SPDX-License-Identifier: GPL-3.0-or-later
#include "takerecorder.h"

#include "audiofile.h"

#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>

#include <algorithm>

namespace quadrobot::speech {

namespace {

// Room kept before and after the word in a take (at least the isolation pause, 300 ms), as the
// enrolment instructions always asked of arecord takes ("a pause of at least half a second
// before and after the word"). enrol() hears each take from its first sample, so the pause
// before the word is what its segmenter's noise floor and isolation check see; the pause
// after lets the word's utterance end inside the file.
constexpr int kPauseMs = 500;
// An utterance of at most this much speech is a noise peak or a click, not something the user
// said (the spotter's quietBefore() lets 2 such frames pass in the pause before a word).
constexpr std::int64_t kPeakSamples = 2 * kSampleRate / 100; // 20 ms
// A take whose speech is more than this factor longer than the median of the takes kept so
// far (or shorter by it) is not one more take of the same word: two words said without a pause
// the segmenter bridges ("next", 120 ms, "next": 1.10 s against 0.40..0.49 s, 2.2 x), or part
// of it. A deliberately slow take is well inside: espeak-ng at 0.75 x rate is ~1.3 x the habit.
constexpr double kUnlikeFactor = 1.8;
// Takes needed before the comparison: the median of fewer is one take's own length.
constexpr std::size_t kUnlikeAfter = 2;

// Audio kept for cutting takes: the longest utterance (maxUtterance 1200 ms) with its pauses,
// plus the time the decision waits for, fits with room to spare.
constexpr std::int64_t kKeepSamples = 10LL * kSampleRate;

std::int64_t msToSamples(int ms) {
    return static_cast<std::int64_t>(ms) * kSampleRate / 1000;
}

int highestTake(const QString &folder) {
    static const QRegularExpression kTake(QStringLiteral("^(\\d+)\\.wav$"),
                                          QRegularExpression::CaseInsensitiveOption);
    int highest = 0;
    for (const QString &name : QDir(folder).entryList(QDir::Files)) {
        const auto m = kTake.match(name);
        if (m.hasMatch())
            highest = std::max(highest, m.captured(1).toInt());
    }
    return highest;
}

} // namespace

bool TakeRecorder::open(const KeywordSpotter::Config &handler, std::vector<Target> targets,
                        int takes, QString *error) {
    m_config = handler;
    m_config.method = KeywordSpotter::Method::Enrolled;
    m_config.collectOnly = true;
    m_config.templates.reset();
    m_config.templatesFile.clear();
    if (!m_spotter.open(m_config, error))
        return false;
    m_targets = std::move(targets);
    m_next.clear();
    for (const Target &t : m_targets)
        m_next.push_back(highestTake(t.folder) + 1);
    m_keptOf.assign(m_targets.size(), 0);
    m_keptMs.clear();
    m_target = 0;
    m_kept = 0;
    m_takes = std::max(1, takes);
    m_before = msToSamples(std::max(kPauseMs, m_config.isolationMs));
    m_after = msToSamples(std::max(kPauseMs, m_config.quietAfterMs));
    m_audio.clear();
    m_audioStart = 0;
    m_position = 0;
    m_lastSpeechEnd = 0;
    m_pending.reset();
    m_noisePeaks = 0;
    return true;
}

const TakeRecorder::Target *TakeRecorder::current() const {
    return m_target < m_targets.size() ? &m_targets[m_target] : nullptr;
}

TakeRecorder::Event TakeRecorder::eventAt(Event::Kind kind, std::int64_t onset,
                                          std::int64_t end) const {
    Event e;
    e.kind = kind;
    e.phrase = current() ? current()->phrase : QString();
    e.atSeconds = static_cast<double>(onset) / kSampleRate;
    e.speechMs = samplesToMs(end - onset);
    return e;
}

std::optional<std::vector<TakeRecorder::Event>>
TakeRecorder::process(const std::int16_t *samples, std::size_t count, QString *error) {
    std::vector<Event> out;
    if (done() || count == 0)
        return out;
    m_audio.insert(m_audio.end(), samples, samples + count);
    if (static_cast<std::int64_t>(m_audio.size()) > 2 * kKeepSamples) {
        const auto drop = static_cast<std::ptrdiff_t>(m_audio.size()) - kKeepSamples;
        m_audio.erase(m_audio.begin(), m_audio.begin() + drop);
        m_audioStart += drop;
    }
    m_position += static_cast<std::int64_t>(count);
    m_spotter.process(samples, count);
    if (!handleSegments(out, error) || !settle(out, false, error))
        return std::nullopt;
    return out;
}

std::optional<std::vector<TakeRecorder::Event>> TakeRecorder::finish(QString *error) {
    std::vector<Event> out;
    if (done())
        return out;
    m_spotter.finish();
    if (!handleSegments(out, error) || !settle(out, true, error))
        return std::nullopt;
    return out;
}

bool TakeRecorder::handleSegments(std::vector<Event> &out, QString *error) {
    // The utterances that ended in this block, in stream order: the ones the live plugin
    // would match (collected) and the ones it would ignore (refused), with its reasons.
    struct Segment {
        std::int64_t onset;
        std::int64_t end;
        std::optional<Event::Kind> refused;
    };
    std::vector<Segment> segments;
    for (const auto &c : m_spotter.takeCollected())
        segments.push_back({c.onsetSample, c.endSample, std::nullopt});
    for (const auto &r : m_spotter.takeRefused()) {
        using R = KeywordSpotter::Refused::Reason;
        segments.push_back({r.onsetSample, r.endSample,
                            r.reason == R::TooShort  ? Event::Kind::TooShort
                            : r.reason == R::TooLong ? Event::Kind::TooLong
                                                     : Event::Kind::NotIsolated});
    }
    std::sort(segments.begin(), segments.end(),
              [](const Segment &a, const Segment &b) { return a.onset < b.onset; });
    for (const Segment &s : segments) {
        if (done())
            return true;
        const bool peak = s.end - s.onset <= kPeakSamples;
        if (m_pending && !peak && m_pending->nextOnset < 0) {
            m_pending->nextOnset = s.onset;
            // Settle the waiting take first: this utterance may have been said too soon after
            // it, and the take's file must end before it.
            if (!settle(out, false, error))
                return false;
        }
        if (peak) {
            ++m_noisePeaks;
            continue;
        }
        if (s.refused) {
            out.push_back(eventAt(*s.refused, s.onset, s.end));
            m_lastSpeechEnd = std::max(m_lastSpeechEnd, s.end);
            continue;
        }
        // The segmenter's isolation check passes at the very start of a stream (nothing was
        // heard before); a take also needs the room before the word, for enrol() to hear it.
        const std::int64_t room = s.onset - std::max(m_lastSpeechEnd, m_audioStart);
        m_lastSpeechEnd = std::max(m_lastSpeechEnd, s.end);
        if (room < msToSamples(m_config.isolationMs)) {
            out.push_back(eventAt(Event::Kind::NotIsolated, s.onset, s.end));
            continue;
        }
        m_pending = Pending{s.onset, s.end, s.onset - std::min(room, m_before), -1};
    }
    return true;
}

bool TakeRecorder::settle(std::vector<Event> &out, bool atEnd, QString *error) {
    if (!m_pending || done())
        return true;
    const Pending p = *m_pending;
    std::int64_t next = p.nextOnset;
    // More speech right after the word: the live plugin drops such a keyword (quietAfter), so
    // it is no take of a command said on its own.
    const std::int64_t open = m_spotter.openOnsetSample();
    if (next < 0 && open >= 0 &&
        m_position - open > kPeakSamples + msToSamples(m_config.endSilenceMs))
        next = open; // more than a noise peak: it outlasted the pause that ends a peak
    if (next >= 0 && next - p.end < msToSamples(m_config.quietAfterMs)) {
        m_pending.reset();
        out.push_back(eventAt(Event::Kind::NoPauseAfter, p.onset, p.end));
        return true;
    }
    // Wait for the whole pause after the word, and for a noise peak in it to be told apart
    // from speech (a peak's utterance ends endSilence after it).
    const std::int64_t to = next >= 0 ? std::min(next, p.end + m_after) : p.end + m_after;
    const std::int64_t decideAt =
        p.end + m_after + msToSamples(m_config.endSilenceMs) + kPeakSamples;
    if (!atEnd && next < 0 && m_position < decideAt)
        return true;
    m_pending.reset();
    if (m_keptMs.size() >= kUnlikeAfter) {
        std::vector<double> sorted = m_keptMs;
        std::sort(sorted.begin(), sorted.end());
        const double median = sorted.size() % 2
                                  ? sorted[sorted.size() / 2]
                                  : (sorted[sorted.size() / 2 - 1] + sorted[sorted.size() / 2]) / 2;
        const double ms = samplesToMs(p.end - p.onset);
        if (ms > median * kUnlikeFactor || ms * kUnlikeFactor < median) {
            Event e = eventAt(Event::Kind::UnlikeOthers, p.onset, p.end);
            e.medianMs = median;
            out.push_back(e);
            return true;
        }
    }
    return writeTake(p, std::min(to, m_position), out, error);
}

bool TakeRecorder::writeTake(const Pending &p, std::int64_t to, std::vector<Event> &out,
                             QString *error) {
    const Target &t = m_targets[m_target];
    const std::int64_t from = std::max(p.from, m_audioStart);
    // A block longer than the kept audio (never with a microphone's 20 ms blocks) may have
    // dropped the take's audio already: nothing to write.
    if (to <= from) {
        *error = QStringLiteral("the take's audio was dropped before it could be written (feed "
                                "the recorder blocks shorter than 10 s)");
        return false;
    }
    const std::vector<std::int16_t> clip(m_audio.begin() + (from - m_audioStart),
                                         m_audio.begin() + (to - m_audioStart));
    if (!QDir().mkpath(t.folder)) {
        *error = QStringLiteral("%1: cannot create the folder").arg(t.folder);
        return false;
    }
    // Two digits as a therapist numbers takes (01..99); a hundredth take gets three.
    QString path;
    QString writeError;
    for (int attempt = 0; attempt < 100; ++attempt) {
        path = QDir(t.folder).filePath(
            QStringLiteral("%1.wav").arg(m_next[m_target]++, 2, 10, QLatin1Char('0')));
        if (writeNewWavFile(path, clip, &writeError))
            break;
        // Another run wrote this number meanwhile: take the next one, never replace it.
        if (!QFileInfo::exists(path)) {
            *error = writeError;
            return false;
        }
        path.clear();
    }
    if (path.isEmpty()) {
        *error = writeError;
        return false;
    }
    Event e = eventAt(Event::Kind::Kept, p.onset, p.end);
    e.take = ++m_kept;
    ++m_keptOf[m_target];
    m_keptMs.push_back(e.speechMs);
    e.file = path;
    e.beforeMs = samplesToMs(p.onset - from);
    e.afterMs = samplesToMs(to - p.end);
    out.push_back(e);
    if (m_kept >= m_takes) {
        ++m_target;
        m_kept = 0;
        m_keptMs.clear();
    }
    return true;
}

} // namespace quadrobot::speech
