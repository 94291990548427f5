// SPDX-License-Identifier: GPL-3.0-or-later
// quadrobot-speech-train --config FILE [--handler ID]
//     (--sample KEYWORD=FILE_OR_FOLDER ... | --synthetic) [--background FILE_OR_FOLDER ...]
//     [--dry-run]
// quadrobot-speech-train --config FILE --enrol [--templates FILE]
//     --sample KEYWORD=FILE_OR_FOLDER ... --background FILE_OR_FOLDER ...
// quadrobot-speech-train --record KEYWORD=FOLDER ... [--takes N] [--device NAME | --input FILE]
//     [--config FILE [--handler ID]] [--enrol --background FILE_OR_FOLDER ...]
// The speech-model tool (thesis 3.5.5 "training tool"): takes labelled recordings of each
// keyword by this user and recordings of the user's ordinary speech, picks per keyword the
// minimum confidence (method verify) or keyphrase threshold (method keyphrase) with the most
// hits and zero false commands, and writes it into the PocketSphinx handler of the
// configuration (atomically, keeping FILE.bak). With --enrol (method enrolled) it keeps the
// recordings themselves as this user's keyword templates (a JSON file, written atomically),
// picks each keyword's maximum DTW distance, and points the handler at the file.
// With --record it records the takes itself: for each keyword in turn it prompts ("Say
// "next" now — take 3 of 10"), listens to the microphone (default or --device; --input FILE
// reads a recording instead), cuts the audio into utterances with the live plugin's segmenter
// (the handler's settings when --config is given) and writes each usable one as a 16 kHz
// mono WAV file NN.wav into the keyword's folder: the word with 0.5 s of the room before and
// after it, written atomically, numbered after the takes already there (never replaced). It
// says what it did with every utterance: kept as take N, too short, too long, not after a
// pause, more speech right after it, unlike the takes so far (two words?). No microphone: a
// message naming the problem, exit code 1, nothing written. With --enrol as well it then
// enrols from those folders (--config and --background are checked before recording).
#include "benchcorpus.h"
#include "enrolment.h"
#include "pocketsphinxparams.h"
#include "takerecorder.h"
#include "thresholdtuner.h"

#include "audiofile.h"
#include "audiosource.h"

#include "quadrobot/core/config.h"
#include "quadrobot/core/handlerparams.h"
#include "quadrobot/core/xmltree.h"
#include "quadrobot/i18n/language.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QTimer>

#include <cmath>
#include <cstdio>
#include <memory>

using namespace quadrobot;
using namespace quadrobot::speech;

namespace {

// Silence between samples in the assembled streams: more than the decoder's 1 s match
// window, so one sample's command is never credited to the next.
constexpr int kGapMs = 1200;

QStringList audioFiles(const QString &path) {
    const QFileInfo info(path);
    if (!info.isDir())
        return {path};
    QStringList out;
    for (const QFileInfo &f : QDir(path).entryInfoList(
             {QStringLiteral("*.wav"), QStringLiteral("*.raw")}, QDir::Files, QDir::Name))
        out << f.filePath();
    return out;
}

int fail(const QString &message) {
    std::fprintf(stderr, "quadrobot-speech-train: %s\n", qPrintable(message));
    return 1;
}

// The most takes one run records per keyword: more than any enrolment needs (8–12), few
// enough that a typing slip ("--takes 100") is caught.
constexpr int kMaxTakes = 99;
// The takes enrolment asks for (docs/speech.md: "record each keyword 8–12 times").
constexpr int kDefaultTakes = 10;

QString minutesSeconds(double seconds) {
    // In tenths first, so that 59.96 s is 1:00.0, not 0:60.0.
    const auto tenths = static_cast<long long>(std::llround(seconds * 10));
    return QStringLiteral("%1:%2")
        .arg(tenths / 600)
        .arg(static_cast<double>(tenths % 600) / 10.0, 4, 'f', 1, QLatin1Char('0'));
}

void prompt(const TakeRecorder &r) {
    if (const auto *t = r.current())
        std::printf("Say \"%s\" now — take %d of %d\n", qPrintable(t->phrase), r.currentTake(),
                    r.takes());
    std::fflush(stdout);
}

void report(const TakeRecorder &r, const KeywordSpotter::Config &c, const TakeRecorder::Event &e) {
    using K = TakeRecorder::Event::Kind;
    const QString at = minutesSeconds(e.atSeconds);
    switch (e.kind) {
    case K::Kept:
        std::printf("  %s  kept as take %d of %d: %s (%.2f s of speech, %.2f s of room before, "
                    "%.2f s after)\n",
                    qPrintable(at), e.take, r.takes(), qPrintable(e.file), e.speechMs / 1000,
                    e.beforeMs / 1000, e.afterMs / 1000);
        break;
    case K::TooShort:
        std::printf("  %s  too short (%.2f s of speech; a command has at least %.2f s): not "
                    "kept, say it again\n",
                    qPrintable(at), e.speechMs / 1000, c.minSpeechMs / 1000.0);
        break;
    case K::TooLong:
        std::printf("  %s  too long (%.2f s of speech without a pause; a command has at most "
                    "%.2f s): not kept, say the word alone\n",
                    qPrintable(at), e.speechMs / 1000, c.maxUtteranceMs / 1000.0);
        break;
    case K::NotIsolated:
        std::printf("  %s  not after a pause (less than %.2f s of quiet before it): not kept, "
                    "wait a moment and say it again\n",
                    qPrintable(at), c.isolationMs / 1000.0);
        break;
    case K::UnlikeOthers:
        std::printf(
            "  %s  %.2f s of speech, unlike the takes so far (median %.2f s): two words, or "
            "part of one? Not kept, say it again\n",
            qPrintable(at), e.speechMs / 1000, e.medianMs / 1000);
        break;
    case K::NoPauseAfter:
        std::printf("  %s  more speech within %.2f s after it: not kept, say the word alone and "
                    "then pause\n",
                    qPrintable(at), c.quietAfterMs / 1000.0);
        break;
    }
    std::fflush(stdout);
}

/// --record: prompts, listens to \a input (a file) or the microphone \a device, writes the
/// takes. Returns the exit code.
int recordTakes(const KeywordSpotter::Config &handler, std::vector<TakeRecorder::Target> targets,
                int takes, const QString &device, const QString &input) {
    QString error;
    std::unique_ptr<AudioSource> source;
    if (!input.isEmpty()) {
        auto samples = readAudioFile(input, &error);
        if (!samples)
            return fail(error);
        std::printf("reading %s (%.1f s) instead of the microphone\n", qPrintable(input),
                    static_cast<double>(samples->size()) / kSampleRate);
        // As fast as it can be cut: a file needs no waiting for the speaker.
        source = std::make_unique<BufferAudioSource>(std::move(*samples), false);
    } else {
        QString why;
        const QString name = MicrophoneAudioSource::findDevice(device, &why);
        if (name.isEmpty())
            return fail(
                QCoreApplication::translate("quadrobot-speech-train",
                                            "cannot record: %1. Nothing was written. Connect a "
                                            "microphone (or name it with --device), or record with "
                                            "arecord -f S16_LE -r 16000 -c 1 and give the file as "
                                            "--input FILE.")
                    .arg(why));
        std::printf("listening to the microphone \"%s\" (Ctrl+C stops; the takes written so "
                    "far are kept)\n",
                    qPrintable(name));
        source = std::make_unique<MicrophoneAudioSource>(device);
    }
    TakeRecorder recorder;
    if (!recorder.open(handler, targets, takes, &error))
        return fail(error);
    for (std::size_t i = 0; i < targets.size(); ++i) {
        if (recorder.nextNumber(i) > 1)
            std::printf("%s: takes up to %02d.wav are there already; new takes from %02d.wav\n",
                        qPrintable(targets[i].folder), recorder.nextNumber(i) - 1,
                        recorder.nextNumber(i));
    }
    std::printf("Each take: wait until the room is quiet, say the word once, then pause.\n");
    prompt(recorder);
    int rc = 0;
    bool ended = false;
    auto handle = [&](const std::optional<std::vector<TakeRecorder::Event>> &events) {
        if (!events) {
            rc = fail(error);
            source->stop();
            QCoreApplication::quit();
            return;
        }
        for (const auto &e : *events) {
            report(recorder, handler, e);
            if (e.kind == TakeRecorder::Event::Kind::Kept)
                prompt(recorder);
        }
        if (recorder.done()) {
            source->stop();
            QCoreApplication::quit();
        }
    };
    QObject::connect(source.get(), &AudioSource::samplesReady,
                     [&](const std::vector<std::int16_t> &samples) {
                         if (!recorder.done() && rc == 0)
                             handle(recorder.process(samples.data(), samples.size(), &error));
                     });
    QObject::connect(source.get(), &AudioSource::finished, [&] {
        ended = true;
        handle(recorder.finish(&error));
        QCoreApplication::quit();
    });
    QObject::connect(source.get(), &AudioSource::failed, [&](const QString &message) {
        rc = fail(QCoreApplication::translate("quadrobot-speech-train", "cannot record: %1")
                      .arg(message));
        QCoreApplication::quit();
    });
    QTimer::singleShot(0, source.get(), [&] { source->start(); });
    QCoreApplication::exec();
    if (rc != 0)
        return rc;
    if (recorder.noisePeaks() > 0)
        std::printf("(%d noise peaks of at most 20 ms ignored)\n", recorder.noisePeaks());
    if (ended && !recorder.done())
        std::printf("the recording ended before every take was made\n");
    for (std::size_t i = 0; i < targets.size(); ++i)
        std::printf("\"%s\": %d of %d takes kept in %s\n", qPrintable(targets[i].phrase),
                    recorder.kept(i), takes, qPrintable(targets[i].folder));
    std::fflush(stdout);
    return 0;
}

} // namespace

int main(int argc, char *argv[]) {
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationVersion(QStringLiteral(QUADROBOT_VERSION));
    quadrobot::i18n::installSystemLanguage(); // --help and messages
    QCommandLineParser parser;
    parser.setApplicationDescription(QCoreApplication::translate(
        "quadrobot-speech-train",
        "Choose PocketSphinx keyword thresholds from this user's recordings and write them "
        "into the configuration."));
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption configOpt(
        QStringLiteral("config"),
        QCoreApplication::translate("quadrobot-speech-train", "configuration file"),
        QStringLiteral("FILE"));
    const QCommandLineOption handlerOpt(
        QStringLiteral("handler"),
        QCoreApplication::translate("quadrobot-speech-train",
                                    "id of the PocketSphinx handler (default: the first)"),
        QStringLiteral("ID"));
    const QCommandLineOption sampleOpt(
        QStringLiteral("sample"),
        QCoreApplication::translate("quadrobot-speech-train",
                                    "recordings of one keyword, one utterance per file"),
        QStringLiteral("KEYWORD=PATH"));
    const QCommandLineOption bgOpt(
        QStringLiteral("background"),
        QCoreApplication::translate("quadrobot-speech-train",
                                    "recordings of the user's non-keyword speech"),
        QStringLiteral("PATH"));
    const QCommandLineOption synthOpt(
        QStringLiteral("synthetic"),
        QCoreApplication::translate("quadrobot-speech-train",
                                    "no recordings yet: use espeak-ng voices and the "
                                    "shared real recordings"));
    const QCommandLineOption dataOpt(
        QStringLiteral("data"),
        QCoreApplication::translate("quadrobot-speech-train", "shared data folder (--synthetic)"),
        QStringLiteral("DIR"), qEnvironmentVariable("QUADROBOT_SHARED_DATA_DIR"));
    const QCommandLineOption cacheOpt(
        QStringLiteral("cache"),
        QCoreApplication::translate("quadrobot-speech-train",
                                    "--synthetic: reuse the corpus the bench kept in DIR"),
        QStringLiteral("DIR"));
    const QCommandLineOption enrolOpt(
        QStringLiteral("enrol"),
        QCoreApplication::translate(
            "quadrobot-speech-train",
            "method enrolled: keep the samples as this user's keyword templates"));
    const QCommandLineOption templatesOpt(
        QStringLiteral("templates"),
        QCoreApplication::translate(
            "quadrobot-speech-train",
            "--enrol: template file to write (default: beside the configuration, "
            "<handler id>-templates.json)"),
        QStringLiteral("FILE"));
    const QCommandLineOption dryOpt(
        QStringLiteral("dry-run"),
        QCoreApplication::translate("quadrobot-speech-train", "print, do not write"));
    const QCommandLineOption recordOpt(
        QStringLiteral("record"),
        QCoreApplication::translate("quadrobot-speech-train",
                                    "record takes of a keyword from the microphone into FOLDER "
                                    "(NN.wav, after the takes already there)"),
        QStringLiteral("KEYWORD=FOLDER"));
    const QCommandLineOption takesOpt(
        QStringLiteral("takes"),
        QCoreApplication::translate("quadrobot-speech-train",
                                    "--record: takes per keyword (1..99)"),
        QStringLiteral("N"), QString::number(kDefaultTakes));
    const QCommandLineOption deviceOpt(
        QStringLiteral("device"),
        QCoreApplication::translate(
            "quadrobot-speech-train",
            "--record: part of the microphone's name (default: the system's)"),
        QStringLiteral("NAME"));
    const QCommandLineOption inputOpt(
        QStringLiteral("input"),
        QCoreApplication::translate(
            "quadrobot-speech-train",
            "--record: cut the takes from this recording (WAV, or 16 kHz raw) "
            "instead of the microphone"),
        QStringLiteral("FILE"));
    parser.addOptions({configOpt, handlerOpt, sampleOpt, bgOpt, synthOpt, dataOpt, dryOpt, cacheOpt,
                       enrolOpt, templatesOpt, recordOpt, takesOpt, deviceOpt, inputOpt});
    parser.process(app);
    const bool recording = parser.isSet(recordOpt);
    const bool enrolling = parser.isSet(enrolOpt);
    if (!recording && !parser.isSet(configOpt))
        return fail(QCoreApplication::translate("quadrobot-speech-train", "give --config FILE"));
    if (!recording && (parser.isSet(inputOpt) || parser.isSet(deviceOpt) || parser.isSet(takesOpt)))
        return fail(QCoreApplication::translate("quadrobot-speech-train",
                                                "--input, --device and --takes go with --record "
                                                "KEYWORD=FOLDER"));
    if (recording) {
        // Everything that would stop the run after the recording is checked before it: the
        // user should not say the keywords twenty times for nothing.
        if (parser.isSet(synthOpt))
            return fail(QCoreApplication::translate(
                "quadrobot-speech-train", "--record records this user; it does not go with "
                                          "--synthetic"));
        if (enrolling && !parser.isSet(configOpt))
            return fail(QCoreApplication::translate(
                "quadrobot-speech-train", "--enrol needs --config FILE (the configuration to "
                                          "enrol into)"));
        if (enrolling && !parser.isSet(bgOpt))
            return fail(QCoreApplication::translate(
                "quadrobot-speech-train", "--enrol needs the user's ordinary speech (--background "
                                          "PATH), without it no maximum can be shown to be safe; "
                                          "record it first (docs/speech.md)"));
        if (parser.isSet(inputOpt) && parser.isSet(deviceOpt))
            return fail(QCoreApplication::translate(
                "quadrobot-speech-train", "give --input FILE or --device NAME, not both"));
    }

    const QString path = parser.value(configOpt);
    std::optional<XmlDocument> doc;
    XmlNode *handler = nullptr;
    std::optional<plugins::PocketSphinxHandler::Params> hp;
    QString error;
    if (!parser.isSet(configOpt)) {
        // --record alone: the plugin's own defaults cut the takes.
        hp = plugins::pocketSphinxParams(
            {{QStringLiteral("keywords"), QStringLiteral("next=moveForward, ok=selectCurrent")}},
            &error);
        if (!hp)
            return fail(error);
    } else {
        // Refused now, not after the enrolment: the result is written only as a configuration
        // the app loads (saveCheckedConfig), so one the app would refuse is named first.
        if (const ConfigLoadResult check = loadAppConfig(path); !check.config)
            return fail(check.errors.isEmpty() ? path : check.errors.first().toString());
        ConfigError xmlError;
        doc = XmlDocument::load(path, &xmlError);
        if (!doc)
            return fail(xmlError.toString());
        handler = findHandlerElement(*doc, QStringLiteral("PocketSphinx"),
                                     parser.isSet(handlerOpt) ? parser.value(handlerOpt)
                                                              : QString());
        if (!handler)
            return fail(QCoreApplication::translate("quadrobot-speech-train",
                                                    "%1: no PocketSphinx handler%2")
                            .arg(path, parser.isSet(handlerOpt)
                                           ? QCoreApplication::translate("quadrobot-speech-train",
                                                                         " with id \"%1\"")
                                                 .arg(parser.value(handlerOpt))
                                           : QString()));
        // The handler's parameters over the plugin defaults, as the app would use them.
        QVariantMap params{
            {QStringLiteral("keywords"), QStringLiteral("next=moveForward, ok=selectCurrent")}};
        params.insert(handlerParameterValues(*handler));
        hp = plugins::pocketSphinxParams(params, &error);
        if (!hp)
            return fail(QStringLiteral("%1: %2").arg(handler->where.toString(), error));
    }

    QStringList samples = parser.values(sampleOpt);
    if (recording) {
        bool ok = false;
        const int takes = parser.value(takesOpt).toInt(&ok);
        if (!ok || takes < 1 || takes > kMaxTakes)
            return fail(
                QCoreApplication::translate("quadrobot-speech-train",
                                            "--takes %1: give a number of takes from 1 to %2")
                    .arg(parser.value(takesOpt))
                    .arg(kMaxTakes));
        std::vector<TakeRecorder::Target> targets;
        for (const QString &r : parser.values(recordOpt)) {
            const qsizetype eq = r.indexOf(QLatin1Char('='));
            const QString phrase = normalizeWords(r.left(eq));
            if (eq <= 0 || phrase.isEmpty() || r.mid(eq + 1).isEmpty())
                return fail(QCoreApplication::translate("quadrobot-speech-train",
                                                        "--record %1: give KEYWORD=FOLDER")
                                .arg(r));
            // Without a configuration any word can be recorded; with one, only the handler's
            // keywords, so that the takes can be enrolled.
            if (doc && !hp->spotter.keywords.find(phrase))
                return fail(QCoreApplication::translate(
                                "quadrobot-speech-train",
                                "--record %1: \"%2\" is not a keyword of the handler")
                                .arg(r, phrase));
            targets.push_back({phrase, r.mid(eq + 1)});
        }
        const int rc = recordTakes(hp->spotter, targets, takes, parser.value(deviceOpt),
                                   parser.value(inputOpt));
        if (rc != 0 || !enrolling) {
            if (rc == 0)
                std::printf("next: record the user's ordinary speech and enrol "
                            "(docs/speech.md, \"How a therapist enrols a user\")\n");
            return rc;
        }
        std::printf("\nenrolling from the takes\n");
        samples += parser.values(recordOpt);
    }

    corpus::Stream keywordStream;
    corpus::Stream background;
    if (enrolling && parser.isSet(synthOpt))
        return fail(QCoreApplication::translate(
            "quadrobot-speech-train", "--enrol needs this user's own recordings (--sample, "
                                      "--background), not --synthetic"));
    if (parser.isSet(synthOpt)) {
        QStringList phrases;
        for (const auto &k : hp->spotter.keywords.keywords())
            phrases << k.phrase;
        if (parser.value(dataOpt).isEmpty())
            return fail(QStringLiteral("--synthetic needs the shared data folder: --data DIR "
                                       "or $QUADROBOT_SHARED_DATA_DIR"));
        std::fprintf(stderr, "synthesising samples with espeak-ng...\n");
        // The tuning material only: the held-out voices and the real recordings judge the
        // result (quadrobot-speech-bench --set heldout).
        auto c =
            corpus::cachedBenchCorpus(phrases, parser.value(dataOpt), 3, corpus::CorpusSet::Tuning,
                                      parser.value(cacheOpt), &error);
        if (!c)
            return fail(error);
        keywordStream = c->keywords;
        background = c->background;
    }
    QMap<QString, QStringList> takeFiles; // per keyword, the file of each take in order
    for (const QString &s : samples) {
        const qsizetype eq = s.indexOf(QLatin1Char('='));
        const QString phrase = normalizeWords(s.left(eq));
        if (eq <= 0 || !hp->spotter.keywords.find(phrase))
            return fail(
                QCoreApplication::translate("quadrobot-speech-train",
                                            "--sample %1: \"%2\" is not a keyword of the handler")
                    .arg(s, phrase));
        for (const QString &f : audioFiles(s.mid(eq + 1))) {
            auto clip = readAudioFile(f, &error);
            if (!clip)
                return fail(error);
            keywordStream.append(*clip, phrase, kGapMs);
            takeFiles[phrase] << f;
        }
    }
    for (const QString &b : parser.values(bgOpt)) {
        for (const QString &f : audioFiles(b)) {
            auto clip = readAudioFile(f, &error);
            if (!clip)
                return fail(error);
            background.append(*clip, {}, kGapMs);
        }
    }
    if (keywordStream.marks.empty())
        return fail(QCoreApplication::translate(
            "quadrobot-speech-train", "no keyword samples (--sample KEYWORD=PATH or --synthetic)"));
    if (background.marks.empty())
        return fail(QCoreApplication::translate(
            "quadrobot-speech-train", "no non-keyword speech (--background PATH): without it no "
                                      "threshold can be shown to be safe"));
    keywordStream.append(std::vector<std::int16_t>(kSampleRate, 0), {}, 0);

    std::printf("%zu keyword samples (%.1f min), %.1f min of non-keyword speech\n\n",
                keywordStream.marks.size() - 1, keywordStream.minutes(), background.minutes());
    QString paramName;
    QString paramValue;
    QVariantMap extraParams;
    if (enrolling) {
        std::vector<int> groups; // every recording is its own take
        for (std::size_t i = 0; i < keywordStream.marks.size(); ++i)
            groups.push_back(static_cast<int>(i));
        auto e = enrol(hp->spotter, keywordStream, groups, background, &error);
        if (!e)
            return fail(error);
        std::printf("| keyword | recordings | cut as one utterance | heard leave-one-out | "
                    "farthest of them | nearest non-keyword | chosen maximum | hits at it "
                    "|\n|---|---|---|---|---|---|---|---|\n");
        for (auto it = e->perKeyword.cbegin(); it != e->perKeyword.cend(); ++it)
            std::printf("| %s | %d | %d | %d | %.3f | %.3f | %.3f | %d |\n", qPrintable(it.key()),
                        it->samples, it->cut, it->heard, it->farthestHit, it->nearestFalse,
                        e->maxDistance.value(it.key()), it->hits);
        std::printf("\n%d utterances in the non-keyword speech\n", e->backgroundUtterances);
        for (const QString &w : e->warnings)
            std::printf("warning: %s\n", qPrintable(w));
        // Which takes to record again, and which keywords need more (issue 22).
        const QStringList advice = takeAdvice(e->review, [&](const QString &phrase, int take) {
            const QStringList &files = takeFiles[phrase];
            return take >= 1 && take <= files.size() ? files[take - 1] : QString();
        });
        std::printf("\n%s\n",
                    qPrintable(advice.isEmpty()
                                   ? QCoreApplication::translate(
                                         "quadrobot-speech-train",
                                         "Every take sounds like the other takes of its keyword.")
                                   : QCoreApplication::translate(
                                         "quadrobot-speech-train",
                                         "Takes to check (listen to them; record again, "
                                         "then enrol again):")));
        for (const QString &a : advice)
            std::printf("  %s\n", qPrintable(a));
        const QString id = handler->attribute(QStringLiteral("id"));
        const QString templatesPath =
            parser.isSet(templatesOpt)
                ? QFileInfo(parser.value(templatesOpt)).absoluteFilePath()
                : QFileInfo(path).absoluteDir().filePath(
                      QStringLiteral("%1-templates.json")
                          .arg(id.isEmpty() ? QStringLiteral("speech") : id));
        paramName = QStringLiteral("maxDistance");
        paramValue = plugins::maxDistanceText(e->maxDistance);
        extraParams.insert(QStringLiteral("method"), QStringLiteral("enrolled"));
        extraParams.insert(QStringLiteral("templates"), templatesPath);
        std::printf("chosen: %s\n", qPrintable(paramValue));
        if (parser.isSet(dryOpt))
            return 0;
        if (!e->templates->save(templatesPath, &error))
            return fail(error);
        std::printf("wrote %s\n", qPrintable(templatesPath));
    } else if (hp->spotter.method == KeywordSpotter::Method::Verify) {
        auto choice = chooseConfidence(hp->spotter, keywordStream, background, &error);
        if (!choice)
            return fail(error);
        std::printf("| keyword | samples | heard as the keyword | best false command | chosen "
                    "minimum | hits at it |\n|---|---|---|---|---|---|\n");
        for (auto it = choice->perKeyword.cbegin(); it != choice->perKeyword.cend(); ++it)
            std::printf("| %s | %d | %d | %.3f | %.3f | %d |\n", qPrintable(it.key()), it->samples,
                        it->heardAtAll, it->worstFalse, choice->chosen.value(it.key()), it->hits);
        paramName = QStringLiteral("confidence");
        paramValue = plugins::confidenceText(choice->chosen);
        std::printf("\nchosen: %s\nverified: %d/%d keyword hits, %d false commands on the "
                    "keyword samples, %d on the non-keyword speech\n",
                    qPrintable(paramValue), choice->verifyKeywords.hits,
                    choice->verifyKeywords.keywords, choice->verifyKeywords.falseCommands,
                    choice->verifyBackground.falseCommands);
        for (auto it = choice->perKeyword.cbegin(); it != choice->perKeyword.cend(); ++it) {
            if (it->hits == 0)
                std::printf("warning: \"%s\": no sample scores above the user's other speech; "
                            "consider a longer keyword\n",
                            qPrintable(it.key()));
        }
    } else {
        const auto grid = defaultThresholdGrid();
        auto choice = chooseThresholds(hp->spotter, keywordStream, background, grid, &error);
        if (!choice)
            return fail(error);
        std::printf("| exponent |");
        for (const auto &k : hp->spotter.keywords.keywords())
            std::printf(" %s hits / false |", qPrintable(k.phrase));
        std::printf("\n|---|");
        for (qsizetype i = 0; i < hp->spotter.keywords.keywords().size(); ++i)
            std::printf("---|");
        std::printf("\n");
        for (const auto &t : choice->trials) {
            std::printf("| %g |", t.exponent);
            for (const auto &k : hp->spotter.keywords.keywords())
                std::printf(" %d / %d |", t.hits.value(k.phrase), t.falseCommands.value(k.phrase));
            std::printf("\n");
        }
        paramName = QStringLiteral("thresholds");
        paramValue = choice->chosen.thresholdsText();
        std::printf("\nchosen: %s\nverified: %d/%d keyword hits, %d false commands on the keyword "
                    "samples, %d on the non-keyword speech\n",
                    qPrintable(paramValue), choice->verifyKeywords.hits,
                    choice->verifyKeywords.keywords, choice->verifyKeywords.falseCommands,
                    choice->verifyBackground.falseCommands);
        for (const QString &u : choice->unsafe)
            std::printf("warning: \"%s\" gave false commands at every threshold; it is set to the "
                        "strictest one, consider a longer keyword\n",
                        qPrintable(u));
    }
    if (parser.isSet(dryOpt))
        return 0;

    extraParams.insert(paramName, paramValue);
    applyHandlerParameters(*handler, extraParams);
    if (!saveCheckedConfig(*doc, path, &error))
        return fail(error);
    std::printf("wrote %s (previous version: %s.bak)\n", qPrintable(path), qPrintable(path));
    return 0;
}
