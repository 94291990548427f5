// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/settings/reportpage.h"

#include "quadrobot/core/sessionlog.h"
#include "quadrobot/report/analysis.h"
#include "quadrobot/report/eventlogreader.h"
#include "quadrobot/report/reportwriter.h"

#include <QDesktopServices>
#include <QDir>
#include <QFileInfo>
#include <QLabel>
#include <QPushButton>
#include <QUrl>
#include <QVBoxLayout>

namespace quadrobot::settings {

ReportPage::ReportPage(ConfigModel *model, QWidget *parent)
    : QWidget(parent), m_model(model),
      m_opener([](const QString &path) { QDesktopServices::openUrl(QUrl::fromLocalFile(path)); }) {
    auto *layout = new QVBoxLayout(this);
    auto *intro = new QLabel(tr("The usage report shows, per device and device combination, "
                                "commands per minute, time per selection and corrections, "
                                "task times, text entry and device health — from this "
                                "patient's session logs."),
                             this);
    intro->setWordWrap(true);
    layout->addWidget(intro);
    m_where = new QLabel(this);
    m_where->setObjectName(QStringLiteral("reportWhere"));
    m_where->setWordWrap(true);
    layout->addWidget(m_where);
    m_make = new QPushButton(tr("&Make and open the report"), this);
    m_make->setObjectName(QStringLiteral("makeReport"));
    layout->addWidget(m_make);
    m_open = new QPushButton(tr("&Open the latest report"), this);
    m_open->setObjectName(QStringLiteral("openReport"));
    layout->addWidget(m_open);
    m_status = new QLabel(this);
    m_status->setObjectName(QStringLiteral("reportStatus"));
    m_status->setWordWrap(true);
    layout->addWidget(m_status);
    layout->addStretch(1);
    connect(m_make, &QPushButton::clicked, this, [this] {
        const QString html = makeReport();
        if (!html.isEmpty())
            m_opener(html);
    });
    connect(m_open, &QPushButton::clicked, this, [this] {
        const QString html = QDir(reportDirectory()).filePath(QStringLiteral("report.html"));
        if (QFileInfo::exists(html))
            m_opener(html);
        else
            m_status->setText(tr("There is no report yet: make one first."));
    });
    refresh();
}

QString ReportPage::logDirectory() const {
    const QString configured = m_model->attribute(QStringLiteral("logging"), QStringLiteral("dir"));
    if (configured.isEmpty())
        return SessionLog::defaultDirectory();
    return QDir::isAbsolutePath(configured) ? configured
                                             : QDir(m_model->baseDir()).absoluteFilePath(configured);
}

QString ReportPage::reportDirectory() const {
    return QDir(m_model->baseDir()).absoluteFilePath(QStringLiteral("report"));
}

void ReportPage::refresh() {
    m_where->setText(tr("Logs: %1\nReport: %2").arg(logDirectory(), reportDirectory()));
}

QString ReportPage::makeReport() {
    refresh();
    const auto sessions = report::readLogs({logDirectory()});
    if (sessions.isEmpty()) {
        m_status->setText(tr("No session logs in %1 yet.").arg(logDirectory()));
        return {};
    }
    const auto result = report::analyze(sessions, {});
    QString error;
    if (!report::writeReport(result, reportDirectory(), &error)) {
        m_status->setText(tr("The report could not be written: %1").arg(error));
        return {};
    }
    m_status->setText(tr("Report of %1 sessions (%2 events) written to %3")
                          .arg(result.sessions)
                          .arg(result.events)
                          .arg(reportDirectory()));
    return QDir(reportDirectory()).filePath(QStringLiteral("report.html"));
}

} // namespace quadrobot::settings
