// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/report/reportwriter.h"

#include <QBarCategoryAxis>
#include <QBarSeries>
#include <QBarSet>
#include <QBoxPlotSeries>
#include <QBoxSet>
#include <QChart>
#include <QChartView>
#include <QDir>
#include <QFile>
#include <QSaveFile>
#include <QTextStream>
#include <QValueAxis>

#include <algorithm>

namespace quadrobot::report {
namespace {

QString html(const QString &s) { return s.toHtmlEscaped(); }
QString num(double v, int decimals = 2) { return QString::number(v, 'f', decimals); }

bool writeText(const QString &path, const QString &text, QString *error) {
    QSaveFile f(path);
    if (!f.open(QIODevice::WriteOnly)) {
        *error = QStringLiteral("cannot write %1: %2").arg(path, f.errorString());
        return false;
    }
    f.write(text.toUtf8());
    if (!f.commit()) {
        *error = QStringLiteral("cannot write %1: %2").arg(path, f.errorString());
        return false;
    }
    return true;
}

QString csv(const QStringList &header, const QList<QStringList> &rows) {
    QString out;
    auto line = [&](const QStringList &fields) {
        QStringList q;
        for (const QString &f : fields)
            q.append(csvField(f));
        out += q.join(QLatin1Char(',')) + QLatin1Char('\n');
    };
    line(header);
    for (const auto &r : rows)
        line(r);
    return out;
}

QString table(const QStringList &header, const QList<QStringList> &rows) {
    QString t = QStringLiteral("<table><tr>");
    for (const QString &h : header)
        t += QStringLiteral("<th>%1</th>").arg(html(h));
    t += QStringLiteral("</tr>\n");
    for (const auto &r : rows) {
        t += QStringLiteral("<tr>");
        for (const QString &c : r)
            t += QStringLiteral("<td>%1</td>").arg(html(c));
        t += QStringLiteral("</tr>\n");
    }
    return t + QStringLiteral("</table>\n");
}

double quantile(QList<double> v, double q) {
    if (v.isEmpty())
        return 0;
    std::sort(v.begin(), v.end());
    const double pos = q * (v.size() - 1);
    const auto lo = static_cast<qsizetype>(pos);
    const auto hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (pos - lo) * (v[hi] - v[lo]);
}

QBoxSet *boxSet(const QString &label, const QList<double> &values) {
    auto *set = new QBoxSet(label);
    set->setValue(QBoxSet::LowerExtreme, quantile(values, 0.0));
    set->setValue(QBoxSet::LowerQuartile, quantile(values, 0.25));
    set->setValue(QBoxSet::Median, quantile(values, 0.5));
    set->setValue(QBoxSet::UpperQuartile, quantile(values, 0.75));
    set->setValue(QBoxSet::UpperExtreme, quantile(values, 1.0));
    return set;
}

bool saveChart(QChart *chart, const QString &path) {
    chart->setAnimationOptions(QChart::NoAnimation);
    chart->legend()->setAlignment(Qt::AlignBottom);
    QChartView view(chart);
    view.setRenderHint(QPainter::Antialiasing);
    view.resize(960, 540);
    return view.grab().save(path);
}

} // namespace

QString csvField(const QString &value) {
    if (!value.contains(QLatin1Char(',')) && !value.contains(QLatin1Char('"')) &&
        !value.contains(QLatin1Char('\n')))
        return value;
    QString v = value;
    v.replace(QLatin1Char('"'), QStringLiteral("\"\""));
    return QLatin1Char('"') + v + QLatin1Char('"');
}

bool writeReport(const Report &report, const QString &outDir, QString *error) {
    if (!QDir().mkpath(outDir)) {
        *error = QStringLiteral("cannot create %1").arg(outDir);
        return false;
    }
    const QDir out(outDir);

    const QStringList devHeader{"profile", "device", "plugin", "commands", "commands_per_minute",
                                "selections", "moveForward", "moveBackward", "selectCurrent",
                                "cursorCoordinates"};
    QList<QStringList> devRows;
    for (const auto &d : report.devices)
        devRows.append({d.profile, d.device, d.plugin, QString::number(d.commands),
                        num(d.commandsPerMinute()), QString::number(d.selections),
                        QString::number(d.byCommand.value("moveForward")),
                        QString::number(d.byCommand.value("moveBackward")),
                        QString::number(d.byCommand.value("selectCurrent")),
                        QString::number(d.byCommand.value("cursorCoordinates"))});

    const QStringList combHeader{"profile", "combination", "sessions", "selections",
                                 "mean_s_per_selection", "std_s", "ci95_s", "errors", "error_rate"};
    QList<QStringList> combRows;
    for (const auto &c : report.combinations) {
        const Summary s = Summary::of(c.secondsPerSelection);
        combRows.append({c.profile, c.combination, QString::number(c.sessions),
                         QString::number(c.selections), num(s.mean), num(s.stdDev), num(s.ci95),
                         QString::number(c.errors), num(c.errorRate(), 3)});
    }

    const QStringList attemptHeader{"profile", "task", "combination", "completed", "seconds",
                                    "actions", "errors", "session"};
    QList<QStringList> attemptRows;
    for (const auto &a : report.attempts)
        attemptRows.append({a.profile, a.task, a.combination, a.completed ? "yes" : "no",
                            num(a.seconds), QString::number(a.actions), QString::number(a.errors),
                            a.session});

    const QStringList taskHeader{"profile", "task", "combination", "attempts", "mean_s", "std_s",
                                 "ci95_s", "mean_errors", "std_errors", "ci95_errors"};
    QList<QStringList> taskRows;
    for (auto it = report.taskTime.begin(); it != report.taskTime.end(); ++it) {
        const QStringList k = it.key().split(QLatin1Char('|'));
        const Summary e = report.taskErrors.value(it.key());
        taskRows.append({k.value(0), k.value(1), k.value(2), QString::number(it->n), num(it->mean),
                         num(it->stdDev), num(it->ci95), num(e.mean), num(e.stdDev), num(e.ci95)});
    }

    const QStringList textHeader{"profile", "combination", "characters", "key_selections",
                                 "predictions_chosen", "characters_per_minute", "keystroke_savings"};
    QList<QStringList> textRows;
    for (const auto &t : report.text)
        textRows.append({t.profile, t.combination, QString::number(t.characters),
                         QString::number(t.keySelections), QString::number(t.predictionsChosen),
                         num(t.charactersPerMinute()), num(t.keystrokeSavings(), 3)});

    QList<QPair<QString, int>> phrases;
    for (auto it = report.phrases.begin(); it != report.phrases.end(); ++it)
        phrases.append({it.key(), it.value()});
    std::sort(phrases.begin(), phrases.end(), [](const auto &a, const auto &b) {
        return a.second != b.second ? a.second > b.second : a.first < b.first;
    });
    QList<QStringList> phraseRows;
    for (const auto &p : phrases)
        phraseRows.append({p.first, QString::number(p.second)});

    const QStringList healthHeader{"profile",    "time",    "device",           "health",
                                   "duration_s", "message", "fallback_devices"};
    QList<QStringList> healthRows;
    for (const auto &h : report.health)
        healthRows.append({h.profile, h.time.toString(Qt::ISODateWithMs), h.device, h.health,
                           h.durationS < 0 ? QStringLiteral("until end") : num(h.durationS, 1),
                           h.message, h.fallbackDevices.join(QLatin1Char(' '))});

    const std::pair<const char *, QString> files[] = {
        {"devices.csv", csv(devHeader, devRows)},
        {"combinations.csv", csv(combHeader, combRows)},
        {"task_attempts.csv", csv(attemptHeader, attemptRows)},
        {"tasks.csv", csv(taskHeader, taskRows)},
        {"text.csv", csv(textHeader, textRows)},
        {"phrases.csv", csv({"phrase", "times"}, phraseRows)},
        {"health.csv", csv(healthHeader, healthRows)},
    };
    for (const auto &[name, text] : files) {
        if (!writeText(out.filePath(QLatin1String(name)), text, error))
            return false;
    }

    // Charts.
    QStringList charts;
    {
        auto *chart = new QChart;
        chart->setTitle(QStringLiteral("Time per selection by device combination (s)"));
        auto *series = new QBoxPlotSeries;
        double top = 1;
        for (const auto &c : report.combinations) {
            if (c.secondsPerSelection.isEmpty())
                continue;
            series->append(boxSet(c.profile + QStringLiteral(": ") + c.combination, c.secondsPerSelection));
            top = std::max(top, quantile(c.secondsPerSelection, 1.0));
        }
        chart->addSeries(series);
        chart->createDefaultAxes();
        if (!chart->axes(Qt::Vertical).isEmpty())
            chart->axes(Qt::Vertical).first()->setRange(0, top * 1.1);
        chart->legend()->hide();
        if (saveChart(chart, out.filePath(QStringLiteral("selection_times.png"))))
            charts.append(QStringLiteral("selection_times.png"));
    }
    {
        auto *chart = new QChart;
        chart->setTitle(QStringLiteral("Commands per minute by device"));
        auto *set = new QBarSet(QStringLiteral("commands per minute"));
        QStringList labels;
        double top = 1;
        for (const auto &d : report.devices) {
            *set << d.commandsPerMinute();
            labels << d.profile + QStringLiteral(": ") + d.device;
            top = std::max(top, d.commandsPerMinute());
        }
        auto *series = new QBarSeries;
        series->append(set);
        chart->addSeries(series);
        auto *x = new QBarCategoryAxis;
        x->append(labels);
        chart->addAxis(x, Qt::AlignBottom);
        series->attachAxis(x);
        auto *y = new QValueAxis;
        y->setRange(0, top * 1.1);
        chart->addAxis(y, Qt::AlignLeft);
        series->attachAxis(y);
        chart->legend()->hide();
        if (saveChart(chart, out.filePath(QStringLiteral("commands_per_minute.png"))))
            charts.append(QStringLiteral("commands_per_minute.png"));
    }
    if (!report.taskTime.isEmpty()) {
        auto *chart = new QChart;
        chart->setTitle(QStringLiteral("Task input time per attempt (s)"));
        auto *series = new QBoxPlotSeries;
        QMap<QString, QList<double>> byKey;
        for (const auto &a : report.attempts) {
            if (a.completed)
                byKey[a.profile + QStringLiteral(": ") + a.task + QStringLiteral(" / ") + a.combination].append(a.seconds);
        }
        double top = 1;
        for (auto it = byKey.begin(); it != byKey.end(); ++it) {
            series->append(boxSet(it.key(), it.value()));
            top = std::max(top, quantile(it.value(), 1.0));
        }
        chart->addSeries(series);
        chart->createDefaultAxes();
        if (!chart->axes(Qt::Vertical).isEmpty())
            chart->axes(Qt::Vertical).first()->setRange(0, top * 1.1);
        chart->legend()->hide();
        if (saveChart(chart, out.filePath(QStringLiteral("task_times.png"))))
            charts.append(QStringLiteral("task_times.png"));
    }

    QString page;
    QTextStream s(&page);
    s << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
         "<title>Quadrobot usage report</title><style>"
         "body{font-family:sans-serif;max-width:1100px;margin:2em auto;font-size:17px;color:#111}"
         "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #999;padding:4px 8px;"
         "text-align:left}th{background:#e8e4d8}img{max-width:100%;border:1px solid #ccc}"
         ".warn{background:#fff0f0;border:2px solid #b00020;padding:8px}</style></head><body>\n";
    s << "<h1>Quadrobot usage report</h1>\n";
    s << "<p>" << report.sessions << " sessions, " << report.events << " events";
    if (report.corruptLines > 0)
        s << ", " << report.corruptLines << " damaged lines skipped (a crash mid-write loses at most one line)";
    s << ".</p>\n";
    if (!report.rejected.isEmpty()) {
        s << "<div class=\"warn\"><b>Files not used:</b><ul>";
        for (const QString &r : report.rejected)
            s << "<li>" << html(r) << "</li>";
        s << "</ul></div>\n";
    }
    s << "<h2>Recommendation</h2>\n";
    if (report.recommendations.isEmpty())
        s << "<p>Not enough selections yet to recommend a device configuration.</p>\n";
    for (const auto &r : report.recommendations)
        s << "<p><b>" << html(r.profile) << "</b>: use <b>" << html(r.combination) << "</b> — "
          << num(r.secondsPerCorrectSelection) << " s per correct selection (" << html(r.reason)
          << ").</p>\n";
    s << "<h2>Devices</h2>\n" << table(devHeader, devRows);
    s << "<h2>Device combinations</h2>\n<p>An error is a selection undone (undo, Delete) within "
         "the correction window.</p>\n"
      << table(combHeader, combRows);
    for (const QString &c : charts)
        s << "<p><img src=\"" << c << "\" alt=\"" << c << "\"></p>\n";
    if (!taskRows.isEmpty())
        s << "<h2>Tasks</h2>\n<p>Mean, standard deviation and 95% confidence interval per task, "
             "as in thesis tables A.1–A.2.</p>\n"
          << table(taskHeader, taskRows);
    if (!textRows.isEmpty()) {
        s << "<h2>Text entry</h2>\n" << table(textHeader, textRows);
        phraseRows = phraseRows.mid(0, 20);
        s << "<h3>Most used phrases</h3>\n" << table({"phrase", "times"}, phraseRows);
    }
    s << "<h2>Device health</h2>\n";
    if (healthRows.isEmpty())
        s << "<p>No health changes recorded.</p>\n";
    else
        s << table(healthHeader, healthRows);
    s << "<p>CSV: devices.csv, combinations.csv, task_attempts.csv, tasks.csv, text.csv, "
         "phrases.csv, health.csv.</p>\n</body></html>\n";
    return writeText(out.filePath(QStringLiteral("report.html")), page, error);
}

} // namespace quadrobot::report
