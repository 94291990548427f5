// SPDX-License-Identifier: GPL-3.0-or-later
// quadrobot-speech-train --config FILE [--handler ID]
//     (--sample KEYWORD=FILE_OR_FOLDER ... | --synthetic) [--background FILE_OR_FOLDER ...]
//     [--dry-run]
// quadrobot-speech-train --config FILE --enrol [--templates FILE]
//     --sample KEYWORD=FILE_OR_FOLDER ... --background FILE_OR_FOLDER ...
// The speech-model tool (thesis 3.5.5 "training tool"): takes labelled recordings of each
// keyword by this user and recordings of the user's ordinary speech, picks per keyword the
// minimum confidence (method verify) or keyphrase threshold (method keyphrase) with the most
// hits and zero false commands, and writes it into the PocketSphinx handler of the
// configuration (atomically, keeping FILE.bak). With --enrol (method enrolled) it keeps the
// recordings themselves as this user's keyword templates (a JSON file, written atomically),
// picks each keyword's maximum DTW distance, and points the handler at the file.
#include "benchcorpus.h"
#include "enrolment.h"
#include "pocketsphinxparams.h"
#include "thresholdtuner.h"

#include "audiofile.h"

#include "quadrobot/core/xmltree.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

#include <cstdio>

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

} // namespace

int main(int argc, char *argv[]) {
    QCoreApplication app(argc, argv);
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Choose PocketSphinx keyword thresholds from this user's recordings and write them "
        "into the configuration."));
    parser.addHelpOption();
    const QCommandLineOption configOpt(
        QStringLiteral("config"), QStringLiteral("configuration file"), QStringLiteral("FILE"));
    const QCommandLineOption handlerOpt(
        QStringLiteral("handler"),
        QStringLiteral("id of the PocketSphinx handler (default: the first)"),
        QStringLiteral("ID"));
    const QCommandLineOption sampleOpt(
        QStringLiteral("sample"),
        QStringLiteral("recordings of one keyword, one utterance per file"),
        QStringLiteral("KEYWORD=PATH"));
    const QCommandLineOption bgOpt(QStringLiteral("background"),
                                   QStringLiteral("recordings of the user's non-keyword speech"),
                                   QStringLiteral("PATH"));
    const QCommandLineOption synthOpt(
        QStringLiteral("synthetic"),
        QStringLiteral("no recordings yet: use espeak-ng voices and the "
                       "shared real recordings"));
    const QCommandLineOption dataOpt(
        QStringLiteral("data"), QStringLiteral("shared data folder (--synthetic)"),
        QStringLiteral("DIR"), QStringLiteral(QUADROBOT_SHARED_DATA_DIR));
    const QCommandLineOption cacheOpt(
        QStringLiteral("cache"),
        QStringLiteral("--synthetic: reuse the corpus the bench kept in DIR"),
        QStringLiteral("DIR"));
    const QCommandLineOption enrolOpt(
        QStringLiteral("enrol"),
        QStringLiteral("method enrolled: keep the samples as this user's keyword templates"));
    const QCommandLineOption templatesOpt(
        QStringLiteral("templates"),
        QStringLiteral("--enrol: template file to write (default: beside the configuration, "
                       "<handler id>-templates.json)"),
        QStringLiteral("FILE"));
    const QCommandLineOption dryOpt(QStringLiteral("dry-run"),
                                    QStringLiteral("print, do not write"));
    parser.addOptions(
        {configOpt, handlerOpt, sampleOpt, bgOpt, synthOpt, dataOpt, dryOpt, cacheOpt, enrolOpt,
         templatesOpt});
    parser.process(app);
    if (!parser.isSet(configOpt))
        return fail(QStringLiteral("give --config FILE"));

    const QString path = parser.value(configOpt);
    ConfigError xmlError;
    auto doc = XmlDocument::load(path, &xmlError);
    if (!doc)
        return fail(xmlError.toString());
    XmlNode *handlers = doc->root ? doc->root->firstElement(QStringLiteral("handlers")) : nullptr;
    XmlNode *handler = nullptr;
    for (XmlNode *h :
         handlers ? handlers->elements(QStringLiteral("handler")) : std::vector<XmlNode *>{}) {
        if (h->attribute(QStringLiteral("plugin")) != QLatin1String("PocketSphinx"))
            continue;
        if (!parser.isSet(handlerOpt) ||
            h->attribute(QStringLiteral("id")) == parser.value(handlerOpt)) {
            handler = h;
            break;
        }
    }
    if (!handler)
        return fail(
            QStringLiteral("%1: no PocketSphinx handler%2")
                .arg(path, parser.isSet(handlerOpt)
                               ? QStringLiteral(" with id \"%1\"").arg(parser.value(handlerOpt))
                               : QString()));
    // The handler's parameters over the plugin defaults, as the app would use them.
    QVariantMap params{
        {QStringLiteral("keywords"), QStringLiteral("next=moveForward, ok=selectCurrent")}};
    for (XmlNode *p : handler->elements(QStringLiteral("param")))
        params.insert(p->attribute(QStringLiteral("name")), p->attribute(QStringLiteral("value")));
    QString error;
    auto hp = plugins::pocketSphinxParams(params, &error);
    if (!hp)
        return fail(QStringLiteral("%1: %2").arg(handler->where.toString(), error));

    corpus::Stream keywordStream;
    corpus::Stream background;
    const bool enrolling = parser.isSet(enrolOpt);
    if (enrolling && parser.isSet(synthOpt))
        return fail(QStringLiteral("--enrol needs this user's own recordings (--sample, "
                                   "--background), not --synthetic"));
    if (parser.isSet(synthOpt)) {
        QStringList phrases;
        for (const auto &k : hp->spotter.keywords.keywords())
            phrases << k.phrase;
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
    for (const QString &s : parser.values(sampleOpt)) {
        const qsizetype eq = s.indexOf(QLatin1Char('='));
        const QString phrase = normalizeWords(s.left(eq));
        if (eq <= 0 || !hp->spotter.keywords.find(phrase))
            return fail(QStringLiteral("--sample %1: \"%2\" is not a keyword of the handler")
                            .arg(s, phrase));
        for (const QString &f : audioFiles(s.mid(eq + 1))) {
            auto clip = readAudioFile(f, &error);
            if (!clip)
                return fail(error);
            keywordStream.append(*clip, phrase, kGapMs);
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
        return fail(QStringLiteral("no keyword samples (--sample KEYWORD=PATH or --synthetic)"));
    if (background.marks.empty())
        return fail(QStringLiteral("no non-keyword speech (--background PATH): without it no "
                                   "threshold can be shown to be safe"));
    keywordStream.append(std::vector<std::int16_t>(kSampleRate, 0), {}, 0);

    std::printf("%zu keyword samples (%.1f min), %.1f min of non-keyword speech\n\n",
                keywordStream.marks.size() - 1, keywordStream.minutes(), background.minutes());
    QString paramName;
    QString paramValue;
    QMap<QString, QString> extraParams;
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
    for (auto it = extraParams.cbegin(); it != extraParams.cend(); ++it) {
        XmlNode *param = nullptr;
        for (XmlNode *p : handler->elements(QStringLiteral("param"))) {
            if (p->attribute(QStringLiteral("name")) == it.key())
                param = p;
        }
        if (!param) {
            param = handler->appendElement(QStringLiteral("param"));
            param->setAttribute(QStringLiteral("name"), it.key());
        }
        param->setAttribute(QStringLiteral("value"), it.value());
    }
    if (!writeFileAtomically(path, doc->serialize(), true, &error))
        return fail(error);
    std::printf("wrote %s (previous version: %s.bak)\n", qPrintable(path), qPrintable(path));
    return 0;
}
