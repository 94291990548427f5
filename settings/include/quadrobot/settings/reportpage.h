// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/settings/configmodel.h"

#include <QWidget>

#include <functional>

class QLabel;
class QPushButton;

namespace quadrobot::settings {

/// "Report": makes the analyst's usage report (docs/report.md) from the selected profile's
/// session logs and opens it (issue 13). The logs are the configuration's <logging dir>, or
/// the app's default folder; the report goes to "<config folder>/report/".
class ReportPage : public QWidget {
    Q_OBJECT
public:
    explicit ReportPage(ConfigModel *model, QWidget *parent = nullptr);

    /// The folder whose events-*.jsonl are read (re-read from the model each time).
    QString logDirectory() const;
    QString reportDirectory() const;
    /// Builds the report; returns report.html's path, or empty with the reason shown.
    QString makeReport();
    /// How a finished report is shown; default QDesktopServices::openUrl (tests replace it).
    void setOpener(std::function<void(const QString &path)> opener) { m_opener = std::move(opener); }

private:
    void refresh();

    ConfigModel *m_model;
    QLabel *m_where = nullptr;
    QLabel *m_status = nullptr;
    QPushButton *m_make = nullptr;
    QPushButton *m_open = nullptr;
    std::function<void(const QString &)> m_opener;
};

} // namespace quadrobot::settings
