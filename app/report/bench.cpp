// SPDX-License-Identifier: GPL-3.0-or-later
// quadrobot-report-bench [--events N] [--sessions N]: writes N synthetic but realistic events
// (the mix of a scanning session: commands, item changes, selections, screens, health) into
// event-stream files, then times reading and analysing them (target: 1e6 events <= 5 s).
#include "quadrobot/report/analysis.h"
#include "quadrobot/report/eventlogreader.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QTemporaryDir>

#include <sys/resource.h>

#include <cstdio>

namespace {
/// CPU seconds of this process (user + system): comparable on a shared, loaded machine.
double cpuSeconds() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           double(u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e6;
}
} // namespace

int main(int argc, char *argv[]) {
    QCoreApplication app(argc, argv);
    long events = 1000000;
    int sessions = 20;
    for (int i = 1; i + 1 < argc; ++i) {
        if (QByteArray(argv[i]) == "--events")
            events = QByteArray(argv[i + 1]).toLong();
        if (QByteArray(argv[i]) == "--sessions")
            sessions = QByteArray(argv[i + 1]).toInt();
    }
    QTemporaryDir dir;
    QElapsedTimer t;
    t.start();
    const long perSession = events / sessions;
    for (int s = 0; s < sessions; ++s) {
        QFile f(dir.filePath(QStringLiteral("p%1/events-%2.jsonl").arg(s % 3).arg(s)));
        QDir().mkpath(QFileInfo(f).absolutePath());
        f.open(QIODevice::WriteOnly);
        long ms = 0;
        for (long i = 0; i < perSession;) {
            // One scan step: received, forwarded, current; every 12th step a selection.
            const char *dev = (i / 7) % 2 ? "keyboard" : "scan";
            const char *plugin = (i / 7) % 2 ? "KeySwitch" : "AutoScroll";
            const bool select = (i / 3) % 12 == 11;
            const char *cmd = select ? "selectCurrent" : "moveForward";
            ms += 250;
            f.write(QStringLiteral("{\"command\":\"%1\",\"device\":\"%2\",\"ms\":%3,\"plugin\":\"%4\",\"seq\":%5,\"t\":\"2026-12-13T10:00:00.000Z\",\"type\":\"command_received\",\"v\":1}\n"
                                   "{\"command\":\"%1\",\"device\":\"%2\",\"ms\":%3,\"plugin\":\"%4\",\"seq\":%6,\"t\":\"2026-12-13T10:00:00.000Z\",\"type\":\"command_forwarded\",\"v\":1}\n"
                                   "{\"index\":%7,\"item\":\"Cell %7\",\"ms\":%3,\"screen\":\"main\",\"seq\":%8,\"t\":\"2026-12-13T10:00:00.000Z\",\"type\":\"%9\",\"v\":1}\n")
                        .arg(QLatin1String(cmd), QLatin1String(dev))
                        .arg(ms)
                        .arg(QLatin1String(plugin))
                        .arg(i)
                        .arg(i + 1)
                        .arg((i / 3) % 16)
                        .arg(i + 2)
                        .arg(select ? QStringLiteral("item_selected") : QStringLiteral("item_current"))
                        .toUtf8());
            i += 3;
        }
    }
    const double writeS = t.elapsed() / 1000.0;
    t.restart();
    double cpu0 = cpuSeconds();
    const auto logs = quadrobot::report::readLogs({dir.path()});
    const double readS = t.elapsed() / 1000.0;
    const double readCpu = cpuSeconds() - cpu0;
    t.restart();
    cpu0 = cpuSeconds();
    const auto report = quadrobot::report::analyze(logs, {});
    const double analyseS = t.elapsed() / 1000.0;
    const double analyseCpu = cpuSeconds() - cpu0;
    std::printf("| %-28s | %12s |\n|%s|%s|\n", "measure", "value", "------------------------------", "--------------");
    std::printf("| %-28s | %12d |\n", "events read", report.events);
    std::printf("| %-28s | %12d |\n", "sessions", report.sessions);
    std::printf("| %-28s | %12.2f |\n", "generate files (s)", writeS);
    std::printf("| %-28s | %12.2f |\n", "read + parse (s)", readS);
    std::printf("| %-28s | %12.2f |\n", "analyse (s)", analyseS);
    std::printf("| %-28s | %12.2f |\n", "read + analyse (s)", readS + analyseS);
    std::printf("| %-28s | %12.2f |\n", "read + analyse, CPU (s)", readCpu + analyseCpu);
    std::printf("| %-28s | %12.0f |\n", "events per wall second", report.events / (readS + analyseS));
    return 0;
}
