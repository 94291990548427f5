// SPDX-License-Identifier: GPL-3.0-or-later
// quadrobot-speech-bench [--keywords K] [--thresholds T] [--sweep -40,-30,...]
//                        [--background-voices N] [--report-delay MS] [--data DIR]
// The PocketSphinx benchmark (issue 6): keyword hit rate, false commands per minute of
// non-keyword speech, latency from the end of the keyword to the command (median, p95) and
// CPU share of one core, on speech synthesised now with espeak-ng plus the real recordings.
#include "benchcorpus.h"
#include "pocketsphinxparams.h"
#include "spottereval.h"

#include "audiofile.h"

#include <QCommandLineParser>
#include <QCoreApplication>

#include <cstdio>

using namespace quadrobot;
using namespace quadrobot::speech;

namespace {

struct Row {
    QString label;
    SpotterScore kw;
    SpotterScore bg;
    double bgMinutes = 0;
    double cpuShare = 0;
};

std::optional<Row> measure(const KeywordSpotter::Config &config, const corpus::BenchCorpus &c,
                           const QString &label, QString *error) {
    Row row;
    row.label = label;
    KeywordSpotter a;
    if (!a.open(config, error))
        return std::nullopt;
    const SpotterRun kwRun = runSpotter(a, c.keywords.samples);
    row.kw = scoreRun(c.keywords, kwRun);
    KeywordSpotter b;
    if (!b.open(config, error))
        return std::nullopt;
    const SpotterRun bgRun = runSpotter(b, c.background.samples);
    row.bg = scoreRun(c.background, bgRun);
    row.bgMinutes = c.background.minutes();
    row.cpuShare = (kwRun.cpuSeconds + bgRun.cpuSeconds) / (kwRun.audioSeconds + bgRun.audioSeconds);
    return row;
}

void printRow(const Row &r) {
    QStringList perKw;
    for (auto it = r.kw.keywordsPerKeyword.cbegin(); it != r.kw.keywordsPerKeyword.cend(); ++it)
        perKw << QStringLiteral("%1 %2/%3").arg(it.key()).arg(r.kw.hitsPerKeyword.value(it.key())).arg(it.value());
    std::printf("| %s | %d/%d = %.1f%% (%s) | %d in %.2f min = %.2f/min | %d | %.0f | %.0f | %.1f%% |\n",
                qPrintable(r.label), r.kw.hits, r.kw.keywords, 100.0 * r.kw.hitRate(),
                qPrintable(perKw.join(QStringLiteral(", "))), r.bg.falseCommands, r.bgMinutes,
                r.bg.falseCommands / r.bgMinutes, r.kw.falseCommands,
                percentile(r.kw.latenciesMs, 50), percentile(r.kw.latenciesMs, 95),
                100.0 * r.cpuShare);
    std::fflush(stdout);
}

} // namespace

int main(int argc, char *argv[]) {
    QCoreApplication app(argc, argv);
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("PocketSphinx keyword benchmark"));
    parser.addHelpOption();
    const QCommandLineOption kwOpt(QStringLiteral("keywords"), QStringLiteral("keyword=command list"),
                                   QStringLiteral("K"), QStringLiteral("next=moveForward, ok=selectCurrent"));
    const QCommandLineOption thOpt(QStringLiteral("thresholds"), QStringLiteral("keyword=exponent list"),
                                   QStringLiteral("T"), QString());
    const QCommandLineOption sweepOpt(QStringLiteral("sweep"),
                                      QStringLiteral("also run with every keyword at each of these exponents"),
                                      QStringLiteral("LIST"));
    const QCommandLineOption bgOpt(QStringLiteral("background-voices"),
                                   QStringLiteral("voices speaking the conversation"), QStringLiteral("N"),
                                   QStringLiteral("3"));
    const QCommandLineOption delayOpt(QStringLiteral("report-delay"), QStringLiteral("reportDelay in ms"),
                                      QStringLiteral("MS"), QStringLiteral("100"));
    const QCommandLineOption dataOpt(QStringLiteral("data"), QStringLiteral("shared data folder"),
                                     QStringLiteral("DIR"), QStringLiteral(QUADROBOT_SHARED_DATA_DIR));
    const QCommandLineOption isoOpt(QStringLiteral("isolation"), QStringLiteral("isolation in ms"),
                                    QStringLiteral("MS"), QStringLiteral("250"));
    const QCommandLineOption verifyOpt(QStringLiteral("no-verify"),
                                       QStringLiteral("first pass only (keyphrase search)"));
    const QCommandLineOption endOpt(QStringLiteral("end-silence"), QStringLiteral("endSilence in ms"),
                                    QStringLiteral("MS"), QStringLiteral("150"));
    const QCommandLineOption dumpOpt(QStringLiteral("dump"),
                                     QStringLiteral("print every command of the keyword material"));
    parser.addOptions({kwOpt, thOpt, sweepOpt, bgOpt, delayOpt, dataOpt, dumpOpt, isoOpt, verifyOpt,
                       endOpt});
    parser.process(app);

    QString error;
    QString missing;
    if (!corpus::toolsAvailable(&missing)) {
        std::fprintf(stderr, "quadrobot-speech-bench: %s is not installed\n", qPrintable(missing));
        return 1;
    }
    QVariantMap params{{QStringLiteral("keywords"), parser.value(kwOpt)},
                       {QStringLiteral("thresholds"), parser.value(thOpt)},
                       {QStringLiteral("reportDelay"), parser.value(delayOpt).toInt()},
                       {QStringLiteral("isolation"), parser.value(isoOpt).toInt()},
                       {QStringLiteral("verify"), !parser.isSet(verifyOpt)},
                       {QStringLiteral("endSilence"), parser.value(endOpt).toInt()}};
    auto p = plugins::pocketSphinxParams(params, &error);
    if (!p) {
        std::fprintf(stderr, "quadrobot-speech-bench: %s\n", qPrintable(error));
        return 2;
    }
    QStringList phrases;
    for (const auto &k : p->spotter.keywords.keywords())
        phrases << k.phrase;
    std::fprintf(stderr, "synthesising the corpus with espeak-ng and sox...\n");
    auto c = corpus::buildBenchCorpus(phrases, parser.value(dataOpt),
                                      parser.value(bgOpt).toInt(), &error);
    if (!c) {
        std::fprintf(stderr, "quadrobot-speech-bench: %s\n", qPrintable(error));
        return 1;
    }
    std::printf("keyword material: %.2f min, %zu keywords; non-keyword material: %.2f min\n\n",
                c->keywords.minutes(), c->keywords.marks.size() - 1, c->background.minutes());
    std::printf("| thresholds | hits | false commands (non-keyword speech) | false (keyword "
                "material) | latency median ms | latency p95 ms | CPU of one core |\n");
    std::printf("|---|---|---|---|---|---|---|\n");
    if (parser.isSet(dumpOpt)) {
        KeywordSpotter s;
        if (s.open(p->spotter, &error)) {
            for (const auto &m : c->keywords.marks)
                std::printf("mark %-5s %8.0f .. %8.0f ms\n", qPrintable(m.phrase), samplesToMs(m.begin),
                            samplesToMs(m.end));
            for (const auto &f : runSpotter(s, c->keywords.samples).fired)
                std::printf("fired %-5s %8.0f ms\n", qPrintable(f.phrase), samplesToMs(f.reportedSample));
        }
    }
    auto row = measure(p->spotter, *c, p->spotter.keywords.thresholdsText(), &error);
    if (!row) {
        std::fprintf(stderr, "quadrobot-speech-bench: %s\n", qPrintable(error));
        return 1;
    }
    printRow(*row);
    if (parser.isSet(sweepOpt)) {
        for (const QString &e : parser.value(sweepOpt).split(QLatin1Char(','), Qt::SkipEmptyParts)) {
            auto config = p->spotter;
            for (const QString &ph : phrases)
                config.keywords.setThreshold(ph, e.toDouble());
            auto r = measure(config, *c, config.keywords.thresholdsText(), &error);
            if (r)
                printRow(*r);
        }
    }
    return 0;
}
