// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/report/analysis.h"

#include <QString>

namespace quadrobot::report {

/// Writes report.html, the CSV tables (devices.csv, combinations.csv, task_attempts.csv,
/// tasks.csv, text.csv, phrases.csv, health.csv) and the charts (PNG, rendered with Qt
/// Charts) into \a outDir. Needs a QApplication (the charts are widgets rendered offscreen).
bool writeReport(const Report &report, const QString &outDir, QString *error);

/// One CSV field, quoted when needed (RFC 4180).
QString csvField(const QString &value);

} // namespace quadrobot::report
