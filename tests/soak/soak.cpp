// SPDX-License-Identifier: GPL-3.0-or-later
// quadrobot-soak: runs the real quadrobot executable (offscreen) with the shipped screens for
// a configurable time while simulated devices feed it random but valid input at their real
// rates, and checks what a patient relying on it for hours needs:
//  - no crash: the process runs until its --duration and exits 0;
//  - no stall: AutoScroll steps every second through the GUI thread (fuser, screen, event
//    log); a gap of more than kStallMs in the event stream is a stall;
//  - memory: resident size sampled every 5 s; the growth after warm-up (least-squares slope)
//    stays below --max-growth-mb-per-hour (0: report only);
//  - every command in the event log: each deliberate MindWave attention rise and each
//    EyeTribe blink the simulators produce is one selectCurrent command_received, and every
//    command_received is followed by a command_forwarded or command_suppressed;
//  - logs rotated and intact: with small rotation sizes the session log and the event stream
//    rotate; every line of every session log file is a whole timestamped line; the event
//    stream's files are at most the kept count, each ends on a whole line, every line is
//    valid JSON and seq runs without a gap across the files, and the analyst's reader
//    (quadrobot-report) reads them as one session.
//   quadrobot-soak [--minutes N] [--warmup MIN] [--max-growth-mb-per-hour MB] [--keep DIR]
//                  [--wrapper "heaptrack -o FILE"]
#include "faketrackerserver.h"
#include "ptypair.h"
#include "quadrobot/report/eventlogreader.h"
#include "thinkgearbytes.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRandomGenerator>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTimer>

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <vector>

namespace {

using quadrobot::testing::eSensePacket;
using quadrobot::testing::rawPacket;

/// AutoScroll steps every 1000 ms; five missed steps is a frozen GUI thread, not jitter
/// from a loaded 2-core CI machine (whose scheduler delays stay below 100 ms, docs/devices.md).
constexpr qint64 kStallMs = 5000;
/// MindWave: attention rises above 70 at most every 6-10 s, far beyond the 2 s refractory
/// time, so each rise must give exactly one command.
constexpr int kAttentionThreshold = 70;
/// Rotation size for the soak: the smallest the app accepts. The session log grows by about
/// 1.5 KiB a minute in this setup (health changes, selections; commands go to the event
/// stream), so it rotates every few minutes.
constexpr int kRotateBytes = 4096;
/// Runs shorter than this are not expected to fill one rotation.
constexpr double kRotationExpectedMinutes = 5.0;
/// Event stream rotation for the soak: the eye tracker's 30 Hz cursor commands write ~12 KB
/// a second, so 256 KiB rotates about every 20 s: ~30 times in the CI run, never twice
/// between two 500 ms polls. Keeping 4 parts makes the oldest ones go within the first two
/// minutes, so the bound on the file count is exercised too.
constexpr int kEventRotateBytes = 256 * 1024;
constexpr int kEventRotateFiles = 4;
/// Runs shorter than this are not expected to rotate the event stream more than the kept
/// count (4 x 256 KiB at ~12 KB/s).
constexpr double kEventRotationExpectedMinutes = 2.0;

/// The inode of \a path (0 if it does not exist): tells the live reader that the event
/// stream was rotated under its name.
ino_t inodeOf(const QString &path) {
    struct stat st {};
    return ::stat(QFile::encodeName(path).constData(), &st) == 0 ? st.st_ino : 0;
}

struct Sample {
    double minutes;
    double rssMb;
};

double rssMb(qint64 pid) {
    QFile status(QStringLiteral("/proc/%1/status").arg(pid));
    if (!status.open(QIODevice::ReadOnly))
        return -1;
    for (const QByteArray &line : status.readAll().split('\n')) {
        if (line.startsWith("VmRSS:"))
            return line.mid(6).trimmed().split(' ').first().toDouble() / 1024.0;
    }
    return -1;
}

/// Least-squares slope of RSS over time, MB per hour.
double slopeMbPerHour(const std::vector<Sample> &samples) {
    if (samples.size() < 3)
        return 0;
    double mx = 0, my = 0;
    for (const auto &s : samples) {
        mx += s.minutes;
        my += s.rssMb;
    }
    mx /= double(samples.size());
    my /= double(samples.size());
    double num = 0, den = 0;
    for (const auto &s : samples) {
        num += (s.minutes - mx) * (s.rssMb - my);
        den += (s.minutes - mx) * (s.minutes - mx);
    }
    return den > 0 ? num / den * 60.0 : 0;
}

QString configFor(const QString &ptyPath, quint16 trackerPort) {
    // The shipped configuration's screens, lists, layouts and word prediction, with the
    // simulated devices as its handlers.
    QFile shipped(QStringLiteral(QUADROBOT_SOURCE_DIR "/config/quadrobot.xml"));
    if (!shipped.open(QIODevice::ReadOnly))
        return {};
    QString text = QString::fromUtf8(shipped.readAll());
    const QString handlers = QStringLiteral(R"(<handlers>
        <handler plugin="AutoScroll" id="heartbeat"><param name="interval" value="1000"/></handler>
        <handler plugin="MindWave" id="eeg">
            <param name="port" value="%1"/><param name="baud" value="57600"/>
            <param name="dongle" value="off"/>
            <param name="attentionThreshold" value="%3"/>
            <param name="meditationThreshold" value="100"/>
        </handler>
        <handler plugin="EyeTribe" id="eyes">
            <param name="host" value="127.0.0.1"/><param name="port" value="%2"/>
            <param name="blinkMin" value="100"/><param name="blinkMax" value="600"/>
        </handler>
        <handler plugin="ScriptedInput" id="switch">
            <param name="script" value="soak-switch.txt"/><param name="loop" value="true"/>
        </handler>
    </handlers>)")
                                 .arg(ptyPath)
                                 .arg(trackerPort)
                                 .arg(kAttentionThreshold);
    text.replace(QRegularExpression(QStringLiteral("<handlers>.*</handlers>"),
                                    QRegularExpression::DotMatchesEverythingOption),
                 handlers);
    text.replace(QRegularExpression(QStringLiteral("<logging [^>]*/>")),
                 QStringLiteral(R"(<logging level="debug" viewer="warning,error,critical"/>)"));
    text.replace(QStringLiteral("fullScreen=\"true\""), QStringLiteral("fullScreen=\"false\""));
    return text;
}

bool copyTree(const QString &from, const QString &to) {
    QDir src(from);
    if (!QDir().mkpath(to))
        return false;
    for (const QFileInfo &fi : src.entryInfoList(QDir::Files | QDir::Dirs | QDir::NoDotAndDotDot)) {
        const QString target = QDir(to).filePath(fi.fileName());
        if (fi.isDir()) {
            if (!copyTree(fi.filePath(), target))
                return false;
        } else if (!QFile::copy(fi.filePath(), target)) {
            return false;
        }
    }
    return true;
}

class Soak : public QObject {
public:
    Soak(double minutes, double warmupMinutes, double maxGrowth, QString keep, QString wrapper)
        : m_minutes(minutes)
        , m_warmup(warmupMinutes)
        , m_maxGrowth(maxGrowth)
        , m_keep(std::move(keep))
        , m_wrapper(QProcess::splitCommand(wrapper)) {}

    int run() {
        const QString root = m_keep.isEmpty() ? m_tmp.path() : m_keep;
        m_configDir = QDir(root).filePath(QStringLiteral("config"));
        m_logDir = QDir(root).filePath(QStringLiteral("logs"));
        if (!copyTree(QStringLiteral(QUADROBOT_SOURCE_DIR "/config"), m_configDir))
            return fail("cannot copy config/");
        if (!m_pty.isValid() || !m_tracker.listen())
            return fail("cannot create the simulated devices");
        writeSwitchScript();
        const QString config = QDir(m_configDir).filePath(QStringLiteral("soak.xml"));
        QFile f(config);
        if (!f.open(QIODevice::WriteOnly))
            return fail("cannot write soak.xml");
        f.write(configFor(m_pty.slavePath(), m_tracker.port()).toUtf8());
        f.close();

        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        env.insert(QStringLiteral("QUADROBOT_LOG_ROTATE_BYTES"), QString::number(kRotateBytes));
        env.insert(QStringLiteral("QUADROBOT_EVENT_ROTATE_BYTES"),
                   QString::number(kEventRotateBytes));
        env.insert(QStringLiteral("QUADROBOT_EVENT_ROTATE_FILES"),
                   QString::number(kEventRotateFiles));
        m_app.setProcessEnvironment(env);
        m_app.setProcessChannelMode(QProcess::MergedChannels);
        m_appOutput = QDir(root).filePath(QStringLiteral("app-output.txt"));
        m_app.setStandardOutputFile(m_appOutput);
        const double seconds = m_minutes * 60.0;
        QStringList command{QStringLiteral(QUADROBOT_BINARY_DIR "/bin/quadrobot"),
                            QStringLiteral("--config"),
                            config,
                            QStringLiteral("--log-dir"),
                            m_logDir,
                            QStringLiteral("--duration"),
                            QString::number(seconds, 'f', 1)};
        // A profiler (heaptrack, valgrind) may run the app; its memory is then sampled from
        // the quadrobot process below the wrapper.
        command = m_wrapper + command;
        m_app.start(command.takeFirst(), command);
        if (!m_app.waitForStarted(20000))
            return fail("the app did not start");
        m_pid = m_app.processId();
        std::printf("soak: %.1f min, app pid %lld, logs in %s\n", m_minutes,
                    static_cast<long long>(m_pid), qPrintable(m_logDir));
        std::fflush(stdout);
        m_clock.start();

        QTimer raw, esense, frames, monitor, memory;
        connect(&raw, &QTimer::timeout, this, [this] { sendRaw(); });
        connect(&esense, &QTimer::timeout, this, [this] { sendESense(); });
        connect(&frames, &QTimer::timeout, this, [this] { sendFrame(); });
        connect(&monitor, &QTimer::timeout, this, [this] { readEvents(); });
        connect(&memory, &QTimer::timeout, this, [this] { sampleMemory(); });
        raw.start(20);      // 512 raw samples/s, sent as ~10 packets every 20 ms
        esense.start(1000); // the headset's once-a-second eSense packet
        frames.start(33);   // the tracker's 30 Hz frames
        monitor.start(500);
        memory.start(5000);
        QEventLoop loop;
        connect(&m_app, &QProcess::finished, &loop, &QEventLoop::quit);
        loop.exec();
        readEvents();
        return report();
    }

private:
    int fail(const char *what) {
        std::fprintf(stderr, "soak: FAIL: %s\n", what);
        return 1;
    }

    void writeSwitchScript() {
        // A caregiver's switch pressed at random moments (2-15 s apart), moving or selecting.
        QFile script(QDir(m_configDir).filePath(QStringLiteral("soak-switch.txt")));
        if (!script.open(QIODevice::WriteOnly))
            return;
        auto *rng = QRandomGenerator::global();
        for (int i = 0; i < 40; ++i) {
            const char *command = rng->bounded(3) == 0 ? "selectCurrent" : "moveForward";
            script.write(QStringLiteral("%1 %2\n").arg(rng->bounded(2000, 15000)).arg(
                                                          QLatin1String(command))
                             .toUtf8());
        }
    }

    qint64 nowMs() const { return m_clock.elapsed(); }

    void sendRaw() {
        if (!m_appReady)
            return; // nobody reads the pty yet: its buffer would fill and block us
        QByteArray bytes;
        auto *rng = QRandomGenerator::global();
        for (int i = 0; i < 10; ++i)
            bytes += rawPacket(static_cast<std::int16_t>(rng->bounded(-300, 300)));
        m_pty.write(bytes);
    }

    void sendESense() {
        if (!m_appReady)
            return;
        auto *rng = QRandomGenerator::global();
        // Attention wanders at 20-55 and rises to 80-99 for one packet every 6-10 s: one
        // deliberate rise, one command. Poor signal stays 0 (a good contact).
        int attention = rng->bounded(20, 55);
        if (m_eegConnected && nowMs() >= m_nextRiseMs && nowMs() < endOfInputMs()) {
            attention = rng->bounded(80, 100);
            ++m_attentionRises;
            m_nextRiseMs = nowMs() + rng->bounded(6000, 10000);
        }
        m_pty.write(eSensePacket(0, attention, rng->bounded(10, 50)));
    }

    void sendFrame() {
        auto *rng = QRandomGenerator::global();
        m_frameTime += 33;
        // Gaze wanders over the screen; every 5-9 s the eyes close for 200-400 ms (a blink
        // inside the 100-600 ms window), frames during it are STATE_TRACKING_LOST.
        if (m_blinkUntil > 0 && m_frameTime < m_blinkUntil) {
            m_tracker.sendFrame(m_frameTime, 16, 0, 0);
            return;
        }
        if (m_blinkUntil > 0) {
            m_blinkUntil = 0;
            ++m_blinks;
        }
        if (m_eyesConnected && m_frameTime >= m_nextBlinkFrameTime && nowMs() < endOfInputMs()) {
            m_blinkUntil = m_frameTime + rng->bounded(200, 400);
            m_nextBlinkFrameTime = m_frameTime + rng->bounded(5000, 9000);
            m_tracker.sendFrame(m_frameTime, 16, 0, 0);
            return;
        }
        m_gx = std::clamp(m_gx + rng->bounded(-20, 21), 0.0, 1280.0);
        m_gy = std::clamp(m_gy + rng->bounded(-20, 21), 0.0, 800.0);
        m_tracker.sendFrame(m_frameTime, 7, m_gx, m_gy);
    }

    /// Deliberate input stops 15 s before the app quits so every command sent is recorded.
    qint64 endOfInputMs() const { return static_cast<qint64>(m_minutes * 60000.0) - 15000; }

    /// The quadrobot process: the started one, or (with a wrapper) its descendant of that name.
    qint64 appPid() {
        if (m_wrapper.isEmpty() || m_appPidFound)
            return m_pid;
        std::vector<qint64> todo{m_pid};
        while (!todo.empty()) {
            const qint64 pid = todo.back();
            todo.pop_back();
            QFile comm(QStringLiteral("/proc/%1/comm").arg(pid));
            if (comm.open(QIODevice::ReadOnly) && comm.readAll().trimmed() == "quadrobot") {
                m_pid = pid;
                m_appPidFound = true;
                return pid;
            }
            QFile children(QStringLiteral("/proc/%1/task/%1/children").arg(pid));
            if (children.open(QIODevice::ReadOnly)) {
                for (const QByteArray &c : children.readAll().split(' ')) {
                    if (!c.trimmed().isEmpty())
                        todo.push_back(c.trimmed().toLongLong());
                }
            }
        }
        return m_pid;
    }

    void sampleMemory() {
        // The last seconds are the app shutting down (freeing everything): not a sample of
        // the running app.
        if (nowMs() > static_cast<qint64>(m_minutes * 60000.0) - 5000)
            return;
        const double mb = rssMb(appPid());
        if (mb > 0)
            m_samples.push_back({nowMs() / 60000.0, mb});
    }

    /// Follows the event stream like `tail -F`: the open handle keeps reading the file it
    /// opened after EventLog renamed it to .1, and when the name points at a new file the
    /// rest of the old one is read first, so no line is missed at a rotation.
    void readEvents() {
        if (m_eventsPath.isEmpty()) {
            const QStringList files =
                QDir(m_logDir).entryList({QStringLiteral("events-*.jsonl")}, QDir::Files);
            if (files.isEmpty())
                return;
            m_eventsPath = QDir(m_logDir).filePath(quadrobot::report::streamPath(files.first()));
        }
        if (!m_eventsFile.isOpen()) {
            m_eventsFile.setFileName(m_eventsPath);
            if (!m_eventsFile.open(QIODevice::ReadOnly))
                return;
            m_eventsInode = inodeOf(m_eventsPath);
        }
        const ino_t current = inodeOf(m_eventsPath);
        consumeEvents(m_eventsFile.readAll());
        if (current != 0 && current != m_eventsInode) {
            ++m_rotationsSeen;
            m_eventsFile.close();
            if (!m_eventsTail.isEmpty()) {
                ++m_badEventLines; // a rotated file must end on a whole line
                m_eventsTail.clear();
            }
            readEvents();
        }
    }

    void consumeEvents(const QByteArray &chunk) {
        m_eventsTail += chunk;
        const qsizetype lastNl = m_eventsTail.lastIndexOf('\n');
        if (lastNl < 0)
            return;
        const QByteArray whole = m_eventsTail.left(lastNl);
        m_eventsTail.remove(0, lastNl + 1);
        for (const QByteArray &line : whole.split('\n')) {
            if (line.isEmpty())
                continue;
            QJsonParseError error;
            const QJsonObject e = QJsonDocument::fromJson(line, &error).object();
            if (error.error != QJsonParseError::NoError) {
                ++m_badEventLines;
                continue;
            }
            onEvent(e);
        }
    }

    /// After the run: the event stream's files on disk, checked as the analyst gets them.
    struct EventFiles {
        int files = 0;
        qint64 bytes = 0;
        qint64 lines = 0;
        qint64 largest = 0;
        int broken = 0; ///< unparsable lines or a file not ending on a whole line
        int seqGaps = 0;
        qint64 lastSeq = -1;
        qsizetype reportEvents = 0;
        int reportSessions = 0;
        int reportParts = 0;
        int reportCorrupt = 0;
    };

    EventFiles checkEventFiles() const {
        EventFiles r;
        if (m_eventsPath.isEmpty())
            return r;
        for (const QString &path : quadrobot::report::streamFiles(m_eventsPath)) {
            QFile f(path);
            if (!f.open(QIODevice::ReadOnly)) {
                ++r.broken;
                continue;
            }
            const QByteArray all = f.readAll();
            ++r.files;
            r.bytes += all.size();
            r.largest = std::max<qint64>(r.largest, all.size());
            if (!all.isEmpty() && !all.endsWith('\n'))
                ++r.broken;
            for (const QByteArray &line : all.split('\n')) {
                if (line.isEmpty())
                    continue;
                ++r.lines;
                QJsonParseError error;
                const QJsonObject e = QJsonDocument::fromJson(line, &error).object();
                if (error.error != QJsonParseError::NoError) {
                    ++r.broken;
                    continue;
                }
                const qint64 seq = e.value(QStringLiteral("seq")).toInteger(-1);
                if (r.lastSeq >= 0 && seq != r.lastSeq + 1)
                    ++r.seqGaps;
                r.lastSeq = seq;
            }
        }
        const auto sessions = quadrobot::report::readLogs({m_logDir});
        r.reportSessions = static_cast<int>(sessions.size());
        for (const auto &session : sessions) {
            r.reportEvents += session.events.size();
            r.reportParts += session.parts;
            r.reportCorrupt += session.corruptLines;
        }
        return r;
    }

    void onEvent(const QJsonObject &e) {
        const QString type = e.value(QStringLiteral("type")).toString();
        const QString device = e.value(QStringLiteral("device")).toString();
        const qint64 seq = e.value(QStringLiteral("seq")).toInteger(-1);
        if (m_lastSeq >= 0 && seq != m_lastSeq + 1)
            ++m_seqGaps;
        m_lastSeq = seq;
        const qint64 ms = e.value(QStringLiteral("ms")).toInteger();
        if (m_lastEventMs >= 0)
            m_longestEventGapMs = std::max(m_longestEventGapMs, ms - m_lastEventMs);
        m_lastEventMs = ms;
        m_lastEventAtMs = nowMs();
        ++m_events;
        const QString command = e.value(QStringLiteral("command")).toString();
        if (type == QLatin1String("screen_shown")) {
            m_appReady = true; // handlers start right after the first screen
        } else if (type == QLatin1String("device_health")) {
            const bool connected = e.value(QStringLiteral("health")).toString() ==
                                   QLatin1String("connected");
            if (device == QLatin1String("eeg"))
                m_eegConnected = connected;
            else if (device == QLatin1String("eyes"))
                m_eyesConnected = connected;
            if (!connected && m_appReady)
                std::printf("soak: %s health %s: %s\n", qPrintable(device),
                            qPrintable(e.value(QStringLiteral("health")).toString()),
                            qPrintable(e.value(QStringLiteral("message")).toString()));
        } else if (type == QLatin1String("command_received")) {
            ++m_received;
            ++m_pending;
            ++m_byDevice[device];
            if (command == QLatin1String("selectCurrent")) {
                if (device == QLatin1String("eeg"))
                    ++m_eegSelects;
                else if (device == QLatin1String("eyes"))
                    ++m_eyeSelects;
            }
        } else if (type == QLatin1String("command_forwarded") ||
                   type == QLatin1String("command_suppressed")) {
            --m_pending;
        } else if (type == QLatin1String("item_selected")) {
            ++m_selections;
        }
    }

    bool logsIntact(int *files, int *lines) {
        static const QRegularExpression stamp(
            QStringLiteral("^\\d{4}-\\d\\d-\\d\\dT\\d\\d:\\d\\d:\\d\\d\\.\\d{3}[+-]\\d\\d:\\d\\d \\["));
        bool ok = true;
        for (const QString &name :
             QDir(m_logDir).entryList({QStringLiteral("session-*.log")}, QDir::Files)) {
            ++*files;
            QFile f(QDir(m_logDir).filePath(name));
            if (!f.open(QIODevice::ReadOnly))
                return false;
            const QList<QByteArray> all = f.readAll().split('\n');
            for (int i = 0; i < all.size(); ++i) {
                if (all[i].isEmpty())
                    continue;
                ++*lines;
                // Continuation lines of a multi-line message are indented or start without
                // a timestamp only when the previous line carried one.
                if (!stamp.match(QString::fromUtf8(all[i])).hasMatch() && !all[i].startsWith(' ')) {
                    std::printf("soak: malformed log line in %s: %s\n", qPrintable(name),
                                all[i].left(120).constData());
                    ok = false;
                }
            }
        }
        return ok;
    }

    // The app's own last words (a sanitizer report, a fatal log line) say why it failed; the
    // temporary folder holding them is gone when the soak ends.
    void printAppOutputTail() const {
        QFile out(m_appOutput);
        if (!out.open(QIODevice::ReadOnly)) {
            std::printf("soak:      (no app output in %s)\n", qPrintable(m_appOutput));
            return;
        }
        const QList<QByteArray> lines = out.readAll().split('\n');
        constexpr qsizetype kTail = 80;
        const qsizetype from = std::max<qsizetype>(0, lines.size() - kTail);
        std::printf("soak:      last %lld lines of the app's output:\n",
                    static_cast<long long>(lines.size() - from));
        for (qsizetype i = from; i < lines.size(); ++i)
            std::printf("soak:      | %s\n", lines[i].constData());
    }

    int report() {
        bool ok = true;
        const auto check = [&ok](bool pass, const QString &what) {
            std::printf("soak: %s %s\n", pass ? "ok  " : "FAIL", qPrintable(what));
            ok = ok && pass;
        };
        const double ranMin = nowMs() / 60000.0;
        check(m_app.exitStatus() == QProcess::NormalExit && m_app.exitCode() == 0,
              QStringLiteral("no crash: exit status %1, code %2 after %3 min")
                  .arg(m_app.exitStatus() == QProcess::NormalExit ? "normal" : "CRASH")
                  .arg(m_app.exitCode())
                  .arg(ranMin, 0, 'f', 2));
        if (m_app.exitStatus() != QProcess::NormalExit || m_app.exitCode() != 0)
            printAppOutputTail();
        check(m_longestEventGapMs <= kStallMs,
              QStringLiteral("no stall: longest gap between events %1 ms (limit %2 ms)")
                  .arg(m_longestEventGapMs)
                  .arg(kStallMs));
        check(m_badEventLines == 0 && m_seqGaps == 0,
              QStringLiteral("event stream intact: %1 events, %2 unparsable lines, %3 seq gaps")
                  .arg(m_events)
                  .arg(m_badEventLines)
                  .arg(m_seqGaps));
        check(m_pending == 0,
              QStringLiteral("every command_received forwarded or suppressed: %1 received, "
                             "%2 unanswered")
                  .arg(m_received)
                  .arg(m_pending));
        check(m_eegSelects == m_attentionRises,
              QStringLiteral("MindWave: %1 attention rises sent, %2 selectCurrent recorded")
                  .arg(m_attentionRises)
                  .arg(m_eegSelects));
        check(m_eyeSelects == m_blinks,
              QStringLiteral("EyeTribe: %1 blinks sent, %2 selectCurrent recorded")
                  .arg(m_blinks)
                  .arg(m_eyeSelects));
        QStringList perDevice;
        for (const auto &[device, n] : m_byDevice)
            perDevice.append(QStringLiteral("%1 %2").arg(device).arg(n));
        std::printf("soak: commands by device: %s; items selected: %d\n",
                    qPrintable(perDevice.join(QStringLiteral(", "))), m_selections);

        int files = 0, lines = 0;
        const bool intact = logsIntact(&files, &lines);
        check(intact && (files >= 2 || m_minutes < kRotationExpectedMinutes),
              QStringLiteral("session log rotated and intact: %1 files, %2 lines (rotation at "
                             "%3 KiB)")
                  .arg(files)
                  .arg(lines)
                  .arg(kRotateBytes / 1024));
        const EventFiles ev = checkEventFiles();
        const bool rotationExpected = m_minutes >= kEventRotationExpectedMinutes;
        check(ev.files >= 1 && ev.files <= kEventRotateFiles + 1 && ev.broken == 0 &&
                  ev.seqGaps == 0 && ev.lastSeq == m_lastSeq && ev.largest <= kEventRotateBytes &&
                  (!rotationExpected ||
                   (ev.files == kEventRotateFiles + 1 && m_rotationsSeen > kEventRotateFiles)),
              QStringLiteral("event stream rotated and intact: %1 rotations seen, %2 files kept "
                             "(limit %3), %4 KiB, largest %5 KiB (rotation at %6 KiB), %7 lines, "
                             "%8 broken, %9 seq gaps, ends at seq %10 as read live")
                  .arg(m_rotationsSeen)
                  .arg(ev.files)
                  .arg(kEventRotateFiles + 1)
                  .arg(ev.bytes / 1024)
                  .arg(ev.largest / 1024)
                  .arg(kEventRotateBytes / 1024)
                  .arg(ev.lines)
                  .arg(ev.broken)
                  .arg(ev.seqGaps)
                  .arg(ev.lastSeq));
        check(ev.reportSessions == 1 && ev.reportParts == ev.files && ev.reportEvents == ev.lines &&
                  ev.reportCorrupt == 0,
              QStringLiteral("report reader: %1 session(s) from %2 files, %3 events, %4 corrupt "
                             "lines")
                  .arg(ev.reportSessions)
                  .arg(ev.reportParts)
                  .arg(ev.reportEvents)
                  .arg(ev.reportCorrupt));

        std::vector<Sample> afterWarmup;
        for (const auto &s : m_samples) {
            if (s.minutes >= m_warmup)
                afterWarmup.push_back(s);
        }
        std::printf("soak: memory (minutes, RSS MiB):");
        for (std::size_t i = 0; i < m_samples.size(); i += std::max<std::size_t>(1, m_samples.size() / 12))
            std::printf(" %.1f:%.1f", m_samples[i].minutes, m_samples[i].rssMb);
        std::printf("\n");
        const double slope = slopeMbPerHour(afterWarmup);
        const double first = afterWarmup.empty() ? 0 : afterWarmup.front().rssMb;
        const double last = afterWarmup.empty() ? 0 : afterWarmup.back().rssMb;
        const QString memory = QStringLiteral("memory after %1 min warm-up: %2 -> %3 MiB, slope "
                                              "%4 MiB/h (limit %5)")
                                   .arg(m_warmup)
                                   .arg(first, 0, 'f', 1)
                                   .arg(last, 0, 'f', 1)
                                   .arg(slope, 0, 'f', 2)
                                   .arg(m_maxGrowth > 0 ? QString::number(m_maxGrowth)
                                                        : QStringLiteral("none"));
        check(m_maxGrowth <= 0 || slope < m_maxGrowth, memory);
        std::printf("soak: %s\n", ok ? "PASSED" : "FAILED");
        return ok ? 0 : 1;
    }

    double m_minutes;
    double m_warmup;
    double m_maxGrowth;
    QString m_keep;
    QStringList m_wrapper;
    bool m_appPidFound = false;
    QTemporaryDir m_tmp;
    QString m_configDir;
    QString m_logDir;
    QString m_appOutput;
    quadrobot::testing::PtyPair m_pty;
    quadrobot::testing::FakeTrackerServer m_tracker;
    QProcess m_app;
    qint64 m_pid = 0;
    QElapsedTimer m_clock;

    bool m_appReady = false;
    bool m_eegConnected = false;
    bool m_eyesConnected = false;
    qint64 m_nextRiseMs = 8000;
    int m_attentionRises = 0;
    qint64 m_frameTime = 100000;
    qint64 m_nextBlinkFrameTime = 100000 + 8000;
    qint64 m_blinkUntil = 0;
    int m_blinks = 0;
    double m_gx = 640, m_gy = 400;

    QString m_eventsPath;
    QFile m_eventsFile;
    ino_t m_eventsInode = 0;
    QByteArray m_eventsTail;
    int m_rotationsSeen = 0;
    qint64 m_events = 0;
    qint64 m_lastSeq = -1;
    qint64 m_lastEventMs = -1;
    qint64 m_lastEventAtMs = -1;
    qint64 m_longestEventGapMs = 0;
    int m_badEventLines = 0;
    int m_seqGaps = 0;
    qint64 m_received = 0;
    qint64 m_pending = 0;
    int m_eegSelects = 0;
    int m_eyeSelects = 0;
    int m_selections = 0;
    std::map<QString, qint64> m_byDevice;
    std::vector<Sample> m_samples;
};

} // namespace

int main(int argc, char **argv) {
    QCoreApplication app(argc, argv);
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Quadrobot soak test (docs/reliability.md)"));
    parser.addHelpOption();
    const QCommandLineOption minutes(QStringLiteral("minutes"), QStringLiteral("Run time."),
                                     QStringLiteral("N"), QStringLiteral("10"));
    // Half the run by default: the first visits to each screen (QML components, glyph
    // caches, the word predictor's learning store) grow memory for the first minutes.
    const QCommandLineOption warmup(QStringLiteral("warmup"),
                                    QStringLiteral("Minutes before memory growth is measured "
                                                   "(default: half the run)."),
                                    QStringLiteral("MIN"));
    const QCommandLineOption growth(QStringLiteral("max-growth-mb-per-hour"),
                                    QStringLiteral("Resident memory growth limit (0: none)."),
                                    QStringLiteral("MB"), QStringLiteral("5"));
    const QCommandLineOption keep(QStringLiteral("keep"),
                                  QStringLiteral("Keep config and logs in DIR."),
                                  QStringLiteral("DIR"));
    const QCommandLineOption wrapper(QStringLiteral("wrapper"),
                                     QStringLiteral("Run the app under this command, e.g. "
                                                    "\"heaptrack -o FILE\" (memory is sampled "
                                                    "from the quadrobot process under it)."),
                                     QStringLiteral("COMMAND"));
    parser.addOptions({minutes, warmup, growth, keep, wrapper});
    parser.process(app);
    const double runMinutes = parser.value(minutes).toDouble();
    Soak soak(runMinutes, parser.isSet(warmup) ? parser.value(warmup).toDouble() : runMinutes / 2.0,
              parser.value(growth).toDouble(), parser.value(keep), parser.value(wrapper));
    return soak.run();
}
