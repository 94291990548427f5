// SPDX-License-Identifier: GPL-3.0-or-later
// Starts the camera-projector calibration from Settings (issue 11; thesis 4.1.1): the tool is
// a separate process so a long solve or a crash cannot freeze or take down Settings.
#include "quadrobot/settings/calibrationpanel.h"

#include <QComboBox>
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QStandardPaths>
#include <QVBoxLayout>

namespace quadrobot::settings {

namespace {
QString defaultProgram() {
    const QString beside = QDir(QCoreApplication::applicationDirPath())
                               .filePath(QStringLiteral("quadrobot-calibrate"));
    if (QFileInfo(beside).isExecutable())
        return beside;
    const QString onPath = QStandardPaths::findExecutable(QStringLiteral("quadrobot-calibrate"));
    return onPath.isEmpty() ? QStringLiteral("quadrobot-calibrate") : onPath;
}
} // namespace

CalibrationPanel::CalibrationPanel(QWidget *parent)
    : QWidget(parent)
    , m_program(defaultProgram()) {
    setObjectName(QStringLiteral("calibrationPanel"));
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    auto *title = new QLabel(tr("<b>Calibrate the projector</b> (quadrobot-calibrate on recorded "
                                "captures; on success the file is set as <i>calibration</i>)"),
                             this);
    title->setWordWrap(true);
    layout->addWidget(title);
    auto *form = new QFormLayout;
    form->setRowWrapPolicy(QFormLayout::WrapLongRows);
    m_method = new QComboBox(this);
    m_method->addItems(
        {QStringLiteral("graycode"), QStringLiteral("dots"), QStringLiteral("randomdots")});
    form->addRow(tr("&Method:"), m_method);
    m_captures = new QLineEdit(this);
    m_captures->setPlaceholderText(tr("capture folders, separated by spaces"));
    form->addRow(tr("&Capture folders:"), m_captures);
    m_board = new QLineEdit(QStringLiteral("9x7"), this);
    form->addRow(tr("&Board (cols x rows):"), m_board);
    m_square = new QLineEdit(QStringLiteral("75"), this);
    form->addRow(tr("S&quare / spacing (mm):"), m_square);
    m_projector = new QLineEdit(QStringLiteral("1024x768"), this);
    form->addRow(tr("&Projector (W x H px):"), m_projector);
    m_out =
        new QLineEdit(QDir::home().filePath(QStringLiteral(".config/quadrobot/procam.yml")), this);
    form->addRow(tr("&Output file:"), m_out);
    m_extra = new QLineEdit(this);
    m_extra->setPlaceholderText(tr("more options, e.g. --graycode-step 2"));
    form->addRow(tr("More opt&ions:"), m_extra);
    layout->addLayout(form);
    auto *buttons = new QHBoxLayout;
    m_run = new QPushButton(tr("&Run calibration"), this);
    m_run->setObjectName(QStringLiteral("runCalibration"));
    m_stop = new QPushButton(tr("S&top"), this);
    m_stop->setEnabled(false);
    buttons->addWidget(m_run);
    buttons->addWidget(m_stop);
    buttons->addStretch();
    layout->addLayout(buttons);
    m_status = new QLabel(tr("Not run yet."), this);
    m_status->setWordWrap(true);
    // Two lines always: inside the page's form a wrapped label was squeezed to one.
    m_status->setMinimumHeight(2 * m_status->fontMetrics().lineSpacing() + 4);
    layout->addWidget(m_status);
    m_log = new QPlainTextEdit(this);
    m_log->setReadOnly(true);
    m_log->setObjectName(QStringLiteral("calibrationOutput"));
    // Monospace: the tool prints matrices in columns.
    m_log->setFont(QFont(QStringLiteral("monospace")));
    m_log->setMinimumHeight(160);
    layout->addWidget(m_log);

    m_process.setProcessChannelMode(QProcess::MergedChannels);
    connect(m_run, &QPushButton::clicked, this, &CalibrationPanel::run);
    connect(m_stop, &QPushButton::clicked, this, &CalibrationPanel::stop);
    connect(&m_process, &QProcess::readyRead, this, &CalibrationPanel::appendOutput);
    connect(&m_process, &QProcess::finished, this, &CalibrationPanel::onFinished);
    connect(&m_process, &QProcess::errorOccurred, this, [this](QProcess::ProcessError e) {
        if (e == QProcess::FailedToStart) {
            setStatus(
                tr("Calibration could not start: %1 (%2)").arg(m_program, m_process.errorString()),
                true);
            m_run->setEnabled(true);
            m_stop->setEnabled(false);
            emit finished(false);
        }
    });
}

CalibrationPanel::~CalibrationPanel() {
    if (running()) {
        m_process.kill();
        m_process.waitForFinished(2000);
    }
}

QStringList CalibrationPanel::arguments() const {
    QStringList args{QStringLiteral("--method"), m_method->currentText(),
                     QStringLiteral("--captures")};
    args += m_captures->text().split(QLatin1Char(' '), Qt::SkipEmptyParts);
    if (m_method->currentText() != QStringLiteral("randomdots"))
        args += {QStringLiteral("--board"), m_board->text().trimmed(),
                 QStringLiteral("--square-mm"), m_square->text().trimmed()};
    args += {QStringLiteral("--projector"), m_projector->text().trimmed(), QStringLiteral("--out"),
             m_out->text().trimmed()};
    args += m_extra->text().split(QLatin1Char(' '), Qt::SkipEmptyParts);
    return args;
}

void CalibrationPanel::setFields(const QString &method, const QStringList &captures,
                                 const QString &board, const QString &squareMm,
                                 const QString &projector, const QString &out,
                                 const QStringList &extra) {
    m_method->setCurrentText(method);
    m_captures->setText(captures.join(QLatin1Char(' ')));
    m_board->setText(board);
    m_square->setText(squareMm);
    m_projector->setText(projector);
    m_out->setText(out);
    m_extra->setText(extra.join(QLatin1Char(' ')));
}

QString CalibrationPanel::output() const {
    return m_log->toPlainText();
}
QString CalibrationPanel::status() const {
    return m_status->text();
}

void CalibrationPanel::run() {
    if (running())
        return;
    const QFileInfo out(m_out->text().trimmed());
    if (!out.fileName().isEmpty())
        QDir().mkpath(out.absolutePath()); // ~/.config/quadrobot may not exist yet
    // The command first, on its own line: the tool's output follows below it.
    m_log->setPlainText(QStringLiteral("$ %1 %2\n").arg(m_program, arguments().join(' ')));
    setStatus(tr("Calibrating…"), false);
    m_run->setEnabled(false);
    m_stop->setEnabled(true);
    m_stop->setFocus(); // the focused Run button is disabled: keep the keyboard on the panel
    m_process.start(m_program, arguments());
}

void CalibrationPanel::stop() {
    if (running())
        m_process.kill();
}

void CalibrationPanel::appendOutput() {
    const QString text = QString::fromLocal8Bit(m_process.readAll());
    m_log->moveCursor(QTextCursor::End);
    m_log->insertPlainText(text);
    m_log->moveCursor(QTextCursor::End);
}

void CalibrationPanel::onFinished(int exitCode, QProcess::ExitStatus exitStatus) {
    appendOutput();
    m_run->setEnabled(true);
    m_stop->setEnabled(false);
    m_run->setFocus();
    const QString file = m_out->text().trimmed();
    if (exitStatus == QProcess::NormalExit && exitCode == 0 && QFileInfo::exists(file)) {
        // The file name only: the full path is the output's last line.
        setStatus(tr("Calibrated: %1 is now this device's calibration file.")
                      .arg(QFileInfo(file).fileName()),
                  false);
        emit calibrated(file);
        emit finished(true);
        return;
    }
    // The tool's last line says why (it names the file, option or folder).
    const QStringList lines = output().split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    const QString why = lines.isEmpty() ? QString() : lines.last();
    setStatus(exitStatus == QProcess::CrashExit
                  ? tr("Calibration stopped.")
                  : tr("Calibration failed (exit %1): %2").arg(exitCode).arg(why),
              true);
    emit finished(false);
}

void CalibrationPanel::setStatus(const QString &text, bool error) {
    m_status->setText(text);
    // Dark red on the light background for failures, as the field messages.
    m_status->setStyleSheet(error ? QStringLiteral("color: #8b0000; font-weight: bold;")
                                  : QString());
}

} // namespace quadrobot::settings
