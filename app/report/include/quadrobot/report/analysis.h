// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/report/eventlogreader.h"

#include <QJsonObject>
#include <QList>
#include <QMap>
#include <QString>
#include <QStringList>

#include <optional>

namespace quadrobot::report {

/// Mean, sample standard deviation and the half-width of the 95% confidence interval of the
/// mean (Student's t), as in thesis tables A.1-A.2.
struct Summary {
    int n = 0;
    double mean = 0;
    double stdDev = 0;
    double ci95 = 0;
    double median = 0;
    static Summary of(QList<double> values);
};

/// Two-sided 97.5% quantile of Student's t with \a dof degrees of freedom.
double studentT975(int dof);

struct DeviceStats {
    QString profile;
    QString device;  ///< instance id
    QString plugin;
    int commands = 0;
    double minutes = 0; ///< session time in which the device was configured
    QMap<QString, int> byCommand;
    int selections = 0; ///< selections this device triggered
    double commandsPerMinute() const { return minutes > 0 ? commands / minutes : 0; }
};

/// Selections grouped by the set of devices that were used in the session.
struct CombinationStats {
    QString profile;
    QString combination; ///< "AutoScroll+KeySwitch" (plugin names, sorted)
    QList<double> secondsPerSelection;
    int selections = 0;
    int errors = 0; ///< selections undone or corrected within the window
    int sessions = 0;
    double errorRate() const { return selections > 0 ? double(errors) / selections : 0; }
};

/// A task: a start event and a target event (task file, docs/report.md).
struct TaskSpec {
    QString name;
    QString startType;
    QJsonObject startFields;
    QString targetType;
    QJsonObject targetFields; ///< "key": exact match; "key~": the field contains the text
    double timeoutS = 600;
    static std::optional<QList<TaskSpec>> parse(const QByteArray &json, QString *error);
    bool matches(const Event &e, bool target) const;
};

struct TaskAttempt {
    QString task;
    QString profile;
    QString session;
    QString combination;
    double seconds = 0;
    int actions = 0; ///< commands forwarded during the attempt
    int errors = 0;  ///< wrong selections and undos during the attempt
    bool completed = false;
};

struct TextStats {
    QString profile;
    QString combination;
    int characters = 0;       ///< characters that ended up typed
    int keySelections = 0;    ///< key presses on text screens
    int predictionsChosen = 0;
    double typingMinutes = 0;
    double charactersPerMinute() const { return typingMinutes > 0 ? characters / typingMinutes : 0; }
    /// 1 - selections / characters (share of characters the patient did not have to select).
    double keystrokeSavings() const {
        return characters > 0 ? 1.0 - double(keySelections) / characters : 0;
    }
};

struct HealthEntry {
    QString profile;
    QString session;
    QDateTime time;
    QString device;
    QString health;
    QString message;
    double durationS = -1; ///< until the next change of that device (-1: until the end)
    /// While this device was down (lost, unavailable, poor_signal): the other devices whose
    /// commands reached the screen — the fallback the patient actually took (sorted).
    QStringList fallbackDevices;
};

struct Recommendation {
    QString profile;
    QString combination;
    double secondsPerCorrectSelection = 0;
    QString reason;
};

struct Report {
    int sessions = 0;
    int events = 0;
    int corruptLines = 0;
    QStringList rejected; ///< "file: why"
    QList<DeviceStats> devices;
    QList<CombinationStats> combinations;
    QList<TaskAttempt> attempts;
    QMap<QString, Summary> taskTime;   ///< "profile|task|combination" -> seconds
    QMap<QString, Summary> taskErrors; ///< same keys -> errors per attempt
    QList<TextStats> text;
    QMap<QString, int> phrases;        ///< typed phrases -> times
    QList<HealthEntry> health;
    QList<Recommendation> recommendations;
};

struct AnalysisOptions {
    double correctionWindowS = 5.0; ///< an undo/Back/Delete this soon after a selection marks it an error
    int minimumSelections = 5;      ///< combinations with fewer are not recommended
};

Report analyze(const QList<Session> &sessions, const QList<TaskSpec> &tasks,
               const AnalysisOptions &options = {});

} // namespace quadrobot::report
