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
#include <ctime>

using namespace quadrobot::textpred;

int main(int argc, char **argv) {
    QCoreApplication app(argc, argv);
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Per-keystroke prediction latency."));
    parser.addHelpOption();
    parser.addOption(
        {QStringLiteral("corpus"), QStringLiteral("Text to type."), QStringLiteral("FILE")});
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
    std::printf("| engine | clock | keystrokes | mean ms | p50 ms | p90 ms | p99 ms | max ms |\n"
                "|---|---|---|---|---|---|---|---|\n");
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
        std::vector<double> cpu;
        for (const auto &sentence : *corpus) {
            QString text;
            for (const auto &word : sentence) {
                for (const QChar c : toQString(word) + QLatin1Char(' ')) {
                    text.append(c);
                    timespec c0{};
                    timespec c1{};
                    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c0);
                    const auto t0 = std::chrono::steady_clock::now();
                    const QStringList p = handler.predictionsFor(text);
                    const auto t1 = std::chrono::steady_clock::now();
                    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c1);
                    ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
                    cpu.push_back(static_cast<double>(c1.tv_sec - c0.tv_sec) * 1e3 +
                                  static_cast<double>(c1.tv_nsec - c0.tv_nsec) / 1e6);
                    (void)p;
                }
            }
        }
        // Wall time is what the patient waits; thread CPU time is the predictor's own cost,
        // without the other processes sharing this machine's two cores.
        for (auto [clock, v] : {std::pair{"wall", &ms}, std::pair{"cpu", &cpu}}) {
            std::sort(v->begin(), v->end());
            auto q = [&](double f) {
                return (*v)[std::min(v->size() - 1, static_cast<std::size_t>(f * v->size()))];
            };
            double sum = 0.0;
            for (const double x : *v)
                sum += x;
            std::printf("| %s | %s | %zu | %.3f | %.3f | %.3f | %.3f | %.3f |\n", engine, clock,
                        v->size(), sum / static_cast<double>(v->size()), q(0.5), q(0.9), q(0.99),
                        v->back());
        }
    }
    return 0;
}
