// SPDX-License-Identifier: GPL-3.0-or-later
// quadrobot-predict-bench: prediction latency per keystroke (issue 4: p99 <= 10 ms). Replays
// a corpus letter by letter through TextHandler::predictionsFor(), exactly what the
// TextInput screen triggers on every key, and prints a latency table per engine.
#include "corpus.h"
#include "texthandler.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QTemporaryDir>

#include <algorithm>
#include <chrono>
#include <cstdio>

using namespace quadrobot::textpred;

int main(int argc, char **argv) {
    QCoreApplication app(argc, argv);
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Per-keystroke prediction latency."));
    parser.addHelpOption();
    parser.addOption({QStringLiteral("corpus"), QStringLiteral("Text to type."),
                      QStringLiteral("FILE")});
    parser.addOption({QStringLiteral("model-dir"), QStringLiteral("Folder of topic models."),
                      QStringLiteral("DIR")});
    parser.addOption({QStringLiteral("topic"), QStringLiteral("Topic model."),
                      QStringLiteral("NAME"), QStringLiteral("medical")});
    parser.addOption({QStringLiteral("predictions"), QStringLiteral("Words offered."),
                      QStringLiteral("N"), QStringLiteral("3")});
    parser.process(app);
    QString error;
    const auto corpus = readCorpus(parser.value(QStringLiteral("corpus")), &error);
    if (!corpus) {
        std::fprintf(stderr, "quadrobot-predict-bench: %s\n", qPrintable(error));
        return 1;
    }
    QTemporaryDir learning;
    std::printf("| engine | keystrokes | mean ms | p50 ms | p90 ms | p99 ms | max ms |\n"
                "|---|---|---|---|---|---|---|\n");
    for (const char *engine : {"quadrobot", "presage"}) {
        TextHandlerConfig config;
        config.engine = QString::fromLatin1(engine);
        config.modelDir = parser.value(QStringLiteral("model-dir"));
        config.topic = parser.value(QStringLiteral("topic"));
        config.predictions = parser.value(QStringLiteral("predictions")).toInt();
        config.learningDir = learning.path();
        TextHandler handler(config);
        if (!handler.isAvailable()) {
            std::fprintf(stderr, "%s: %s\n", engine, qPrintable(handler.unavailableReason()));
            return 1;
        }
        std::vector<double> ms;
        for (const auto &sentence : *corpus) {
            QString text;
            for (const auto &word : sentence) {
                for (const QChar c : toQString(word) + QLatin1Char(' ')) {
                    text.append(c);
                    const auto t0 = std::chrono::steady_clock::now();
                    const QStringList p = handler.predictionsFor(text);
                    const auto t1 = std::chrono::steady_clock::now();
                    ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
                    (void)p;
                }
            }
        }
        std::sort(ms.begin(), ms.end());
        auto q = [&](double f) {
            return ms[std::min(ms.size() - 1, static_cast<std::size_t>(f * ms.size()))];
        };
        double sum = 0.0;
        for (const double v : ms)
            sum += v;
        std::printf("| %s | %zu | %.3f | %.3f | %.3f | %.3f | %.3f |\n", engine, ms.size(),
                    sum / ms.size(), q(0.5), q(0.9), q(0.99), ms.back());
    }
    return 0;
}
