// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/report/analysis.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QSet>

#include <algorithm>
#include <cmath>
#include <map>

namespace quadrobot::report {

double studentT975(int dof) {
    // Two-sided 95% critical values; beyond 30 degrees of freedom the normal 1.96 is within 2%.
    static const double kTable[] = {0,     12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365,
                                    2.306, 2.262,  2.228, 2.201, 2.179, 2.160, 2.145, 2.131,
                                    2.120, 2.110,  2.101, 2.093, 2.086, 2.080, 2.074, 2.069,
                                    2.064, 2.060,  2.056, 2.052, 2.048, 2.045, 2.042};
    if (dof <= 0)
        return 0;
    if (dof <= 30)
        return kTable[dof];
    if (dof <= 60)
        return 2.000;
    if (dof <= 120)
        return 1.980;
    return 1.960;
}

Summary Summary::of(QList<double> values) {
    Summary s;
    s.n = static_cast<int>(values.size());
    if (s.n == 0)
        return s;
    double sum = 0;
    for (double v : values)
        sum += v;
    s.mean = sum / s.n;
    if (s.n > 1) {
        double ss = 0;
        for (double v : values)
            ss += (v - s.mean) * (v - s.mean);
        s.stdDev = std::sqrt(ss / (s.n - 1));
        s.ci95 = studentT975(s.n - 1) * s.stdDev / std::sqrt(double(s.n));
    }
    std::sort(values.begin(), values.end());
    s.median = s.n % 2 ? values[s.n / 2] : 0.5 * (values[s.n / 2 - 1] + values[s.n / 2]);
    return s;
}

std::optional<QList<TaskSpec>> TaskSpec::parse(const QByteArray &json, QString *error) {
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &pe);
    if (pe.error != QJsonParseError::NoError) {
        *error = QStringLiteral("task file: %1 at offset %2").arg(pe.errorString()).arg(pe.offset);
        return std::nullopt;
    }
    const QJsonArray array = doc.isArray() ? doc.array() : doc.object().value(QLatin1String("tasks")).toArray();
    if (array.isEmpty()) {
        *error = QStringLiteral("task file: expected {\"tasks\": [...]} with at least one task");
        return std::nullopt;
    }
    QList<TaskSpec> tasks;
    for (qsizetype i = 0; i < array.size(); ++i) {
        const QJsonObject o = array.at(i).toObject();
        TaskSpec t;
        t.name = o.value(QLatin1String("name")).toString();
        QJsonObject start = o.value(QLatin1String("start")).toObject();
        QJsonObject target = o.value(QLatin1String("target")).toObject();
        t.startType = start.take(QLatin1String("type")).toString();
        t.targetType = target.take(QLatin1String("type")).toString();
        t.startFields = start;
        t.targetFields = target;
        t.timeoutS = o.value(QLatin1String("timeout")).toDouble(600);
        if (t.name.isEmpty() || t.startType.isEmpty() || t.targetType.isEmpty()) {
            *error = QStringLiteral("task %1: needs \"name\", \"start\": {\"type\": ...} and "
                                    "\"target\": {\"type\": ...}")
                         .arg(i + 1);
            return std::nullopt;
        }
        tasks.append(t);
    }
    return tasks;
}

bool TaskSpec::matches(const Event &e, bool target) const {
    if (e.type != (target ? targetType : startType))
        return false;
    const QJsonObject &want = target ? targetFields : startFields;
    for (auto it = want.begin(); it != want.end(); ++it) {
        QString key = it.key();
        const bool contains = key.endsWith(QLatin1Char('~'));
        if (contains)
            key.chop(1);
        const QByteArray latin = key.toLatin1();
        const EventField *have = e.find(QLatin1String(latin));
        if (!have)
            return false;
        if (contains) {
            if (!have->text.contains(it.value().toString()))
                return false;
        } else if (it.value().isDouble()) {
            if (!have->isNumber || have->number != it.value().toDouble())
                return false;
        } else if (have->text != it.value().toVariant().toString()) {
            return false;
        }
    }
    return true;
}

namespace {

bool isCorrection(const Event &e) {
    if (e.type == QLatin1String("undo"))
        return true;
    if (e.type != QLatin1String("item_selected"))
        return false;
    const QString item = e.str("item");
    return item == QLatin1String("Delete") || item == QLatin1String("Undo");
}

struct SessionView {
    const Session *session;
    QMap<QString, QString> pluginOf;   ///< device -> plugin
    QMap<QString, QString> screenType; ///< screen -> type
    QString combination;
};

SessionView view(const Session &s) {
    SessionView v{&s, {}, {}, {}};
    QSet<QString> plugins;
    for (const Event &e : s.events) {
        if (e.type == QLatin1String("command_received")) {
            v.pluginOf.insert(e.str("device"), e.str("plugin"));
            plugins.insert(e.str("plugin").isEmpty() ? e.str("device") : e.str("plugin"));
        } else if (e.type == QLatin1String("screen_shown")) {
            v.screenType.insert(e.str("screen"), e.str("screen_type"));
        }
    }
    QStringList names(plugins.begin(), plugins.end());
    names.sort();
    v.combination = names.isEmpty() ? QStringLiteral("none") : names.join(QLatin1Char('+'));
    return v;
}

} // namespace

Report analyze(const QList<Session> &sessions, const QList<TaskSpec> &tasks,
               const AnalysisOptions &options) {
    Report r;
    std::map<QString, DeviceStats> devices;           // profile|device
    std::map<QString, CombinationStats> combinations; // profile|combination
    std::map<QString, QList<double>> taskTimes, taskErrors;
    std::map<QString, TextStats> text;

    for (const Session &s : sessions) {
        if (!s.rejected.isEmpty()) {
            r.rejected.append(QStringLiteral("%1: %2").arg(s.file, s.rejected));
            continue;
        }
        ++r.sessions;
        r.events += static_cast<int>(s.events.size());
        r.corruptLines += s.corruptLines;
        const SessionView v = view(s);
        const double minutes = s.durationMs / 60000.0;

        // Devices.
        for (auto it = v.pluginOf.begin(); it != v.pluginOf.end(); ++it) {
            DeviceStats &d = devices[s.profile + QLatin1Char('|') + it.key()];
            d.profile = s.profile;
            d.device = it.key();
            d.plugin = it.value();
            d.minutes += minutes;
        }
        CombinationStats &c = combinations[s.profile + QLatin1Char('|') + v.combination];
        c.profile = s.profile;
        c.combination = v.combination;
        ++c.sessions;

        QString lastSelectDevice;
        qint64 lastMark = -1; // the later of the previous selection and the last screen shown
        QList<qint64> selectionTimes;
        QList<qint64> correctionTimes;
        for (const Event &e : s.events) {
            if (e.type == QLatin1String("command_received")) {
                DeviceStats &d = devices[s.profile + QLatin1Char('|') + e.str("device")];
                ++d.commands;
                ++d.byCommand[e.str("command")];
            } else if (e.type == QLatin1String("command_forwarded") &&
                       e.str("command") == QLatin1String("selectCurrent")) {
                lastSelectDevice = e.str("device");
            } else if (e.type == QLatin1String("screen_shown")) {
                // A freshly shown screen restarts the clock: time spent idle between tasks
                // is not time the patient needed to make the next selection.
                lastMark = e.ms;
            }
            if (isCorrection(e))
                correctionTimes.append(e.ms);
            if (e.type == QLatin1String("item_selected") && !isCorrection(e)) {
                ++c.selections;
                selectionTimes.append(e.ms);
                if (lastMark >= 0)
                    c.secondsPerSelection.append((e.ms - lastMark) / 1000.0);
                lastMark = e.ms;
                if (!lastSelectDevice.isEmpty())
                    ++devices[s.profile + QLatin1Char('|') + lastSelectDevice].selections;
            }
        }
        // A selection followed by an undo/Delete within the window was a mistake.
        const qint64 window = static_cast<qint64>(options.correctionWindowS * 1000);
        for (qint64 t : selectionTimes) {
            const bool corrected = std::any_of(correctionTimes.begin(), correctionTimes.end(),
                                               [&](qint64 u) { return u > t && u - t <= window; });
            if (corrected)
                ++c.errors;
        }

        // Tasks.
        for (const TaskSpec &task : tasks) {
            bool active = false;
            TaskAttempt a;
            qint64 startMs = 0;
            auto finish = [&](bool completed, qint64 endMs) {
                a.completed = completed;
                a.seconds = (endMs - startMs) / 1000.0;
                r.attempts.append(a);
                if (completed) {
                    const QString key = s.profile + QLatin1Char('|') + task.name + QLatin1Char('|') + v.combination;
                    taskTimes[key].append(a.seconds);
                    taskErrors[key].append(a.errors);
                }
                active = false;
            };
            for (const Event &e : s.events) {
                if (active && (e.ms - startMs) / 1000.0 > task.timeoutS)
                    finish(false, e.ms);
                if (!active) {
                    if (task.matches(e, false)) {
                        active = true;
                        startMs = e.ms;
                        a = TaskAttempt{task.name, s.profile, s.file, v.combination, 0, 0, 0, false};
                    }
                    continue;
                }
                if (e.type == QLatin1String("command_forwarded"))
                    ++a.actions;
                if (task.matches(e, true)) {
                    finish(true, e.ms);
                    continue;
                }
                // For a selection task every other selection is a wrong one (thesis 5.2);
                // for typing, the key presses are the work and only corrections count.
                const bool selectionTask = task.targetType == QLatin1String("item_selected");
                if (isCorrection(e) || (selectionTask && e.type == QLatin1String("item_selected")))
                    ++a.errors;
            }
            if (active)
                finish(false, s.events.isEmpty() ? startMs : s.events.last().ms);
        }

        // Text entry.
        TextStats &t = text[s.profile + QLatin1Char('|') + v.combination];
        t.profile = s.profile;
        t.combination = v.combination;
        QString current;
        qint64 firstText = -1, lastText = -1;
        auto commitPhrase = [&](const QString &phrase) {
            const QString p = phrase.simplified();
            if (p.isEmpty())
                return;
            t.characters += static_cast<int>(p.size());
            ++r.phrases[p];
        };
        for (const Event &e : s.events) {
            if (e.type == QLatin1String("text_changed")) {
                const QString now = e.str("text");
                if (now.isEmpty() && !current.isEmpty())
                    commitPhrase(current);
                current = now;
                if (firstText < 0)
                    firstText = e.ms;
                lastText = e.ms;
            } else if (e.type == QLatin1String("prediction_chosen")) {
                ++t.predictionsChosen;
            } else if (e.type == QLatin1String("item_selected") &&
                       v.screenType.value(e.str("screen")) == QLatin1String("TextInput")) {
                ++t.keySelections;
            }
        }
        commitPhrase(current);
        if (firstText >= 0)
            t.typingMinutes += (lastText - firstText) / 60000.0;

        // Device health timeline, and the fallbacks taken: thesis 5.2.2 has the patient
        // change devices when one fails; which device carried on is read from the commands
        // forwarded while another one was down (lost, unavailable, poor_signal).
        const auto firstHealthEntry = r.health.size();
        QMap<QString, int> lastIndex;
        QMap<QString, qsizetype> downEntry; // device -> its open "down" entry in r.health
        for (const Event &e : s.events) {
            if (e.type == QLatin1String("command_forwarded")) {
                const QString from = e.str("device");
                for (auto it = downEntry.cbegin(); it != downEntry.cend(); ++it) {
                    QStringList &used = r.health[it.value()].fallbackDevices;
                    if (it.key() != from && !used.contains(from))
                        used.append(from);
                }
                continue;
            }
            const bool isHealth = e.type == QLatin1String("device_health");
            if (!isHealth && !e.type.endsWith(QLatin1String("fallback")))
                continue;
            HealthEntry h{s.profile, s.file, e.time(), e.str("device"),
                          isHealth ? e.str("health") : e.type, e.str("message"), -1, {}};
            if (lastIndex.contains(h.device)) {
                HealthEntry &prev = r.health[lastIndex.value(h.device)];
                prev.durationS = prev.time.msecsTo(e.time()) / 1000.0;
            }
            lastIndex.insert(h.device, static_cast<int>(r.health.size()));
            downEntry.remove(h.device);
            if (isHealth && (h.health == QLatin1String("lost") ||
                             h.health == QLatin1String("unavailable") ||
                             h.health == QLatin1String("poor_signal")))
                downEntry.insert(h.device, r.health.size());
            r.health.append(h);
        }
        for (auto i = firstHealthEntry; i < r.health.size(); ++i)
            r.health[i].fallbackDevices.sort();
    }

    for (auto &[k, d] : devices)
        r.devices.append(d);
    for (auto &[k, c] : combinations)
        r.combinations.append(c);
    for (auto &[k, v] : taskTimes)
        r.taskTime.insert(k, Summary::of(v));
    for (auto &[k, v] : taskErrors)
        r.taskErrors.insert(k, Summary::of(v));
    for (auto &[k, t] : text) {
        if (t.characters > 0 || t.keySelections > 0)
            r.text.append(t);
    }

    // Thesis 5.2.2 suggests choosing each user's most efficient device set from data: the
    // expected time per *correct* selection, mean time / (1 - error rate), ranks them.
    QMap<QString, Recommendation> best;
    for (const CombinationStats &c : r.combinations) {
        if (c.selections < options.minimumSelections || c.errorRate() >= 1.0)
            continue;
        const Summary s = Summary::of(c.secondsPerSelection);
        if (s.n == 0)
            continue;
        const double perCorrect = s.mean / (1.0 - c.errorRate());
        auto it = best.find(c.profile);
        if (it == best.end() || perCorrect < it->secondsPerCorrectSelection) {
            best.insert(c.profile, Recommendation{
                c.profile, c.combination, perCorrect,
                QStringLiteral("%1 s per selection, %2% corrected, over %3 selections")
                    .arg(s.mean, 0, 'f', 2)
                    .arg(100.0 * c.errorRate(), 0, 'f', 1)
                    .arg(c.selections)});
        }
    }
    r.recommendations = best.values();
    return r;
}

} // namespace quadrobot::report
