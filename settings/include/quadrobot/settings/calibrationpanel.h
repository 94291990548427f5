// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QProcess>
#include <QString>
#include <QStringList>
#include <QWidget>

class QComboBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;

namespace quadrobot::settings {

/// "Calibrate the projector" (issue 11: Settings can start the calibration): the options of
/// quadrobot-calibrate (method, capture folders, board, projector, output file), a Run button
/// that starts it as a separate process (QProcess, the GUI never waits), its output as it
/// arrives, and on success calibrated(file) so the page writes the file into the handler's
/// `calibration` parameter. Every field is a labelled, Tab-reachable widget; Run and Stop are
/// buttons (Space / Enter).
class CalibrationPanel : public QWidget {
    Q_OBJECT
public:
    explicit CalibrationPanel(QWidget *parent = nullptr);
    ~CalibrationPanel() override;

    /// The quadrobot-calibrate to run: by default the one next to this program, else PATH.
    void setProgram(const QString &program) { m_program = program; }
    QString program() const { return m_program; }
    /// The command line the current fields give (without the program).
    QStringList arguments() const;
    /// Fills the fields (tests, or a caller that knows the set-up).
    void setFields(const QString &method, const QStringList &captures, const QString &board,
                   const QString &squareMm, const QString &projector, const QString &out,
                   const QStringList &extra = {});
    bool running() const { return m_process.state() != QProcess::NotRunning; }
    /// Everything the process printed so far.
    QString output() const;
    /// One sentence: idle, running, "Calibrated: …", "Calibration failed: …".
    QString status() const;
    QPushButton *runButton() const { return m_run; }

public slots:
    void run();
    void stop();

signals:
    /// quadrobot-calibrate exited 0 and wrote \a file.
    void calibrated(const QString &file);
    void finished(bool ok);

private:
    void appendOutput();
    void onFinished(int exitCode, QProcess::ExitStatus status);
    void setStatus(const QString &text, bool error);

    QString m_program;
    QProcess m_process;
    QComboBox *m_method = nullptr;
    QLineEdit *m_captures = nullptr;
    QLineEdit *m_board = nullptr;
    QLineEdit *m_square = nullptr;
    QLineEdit *m_projector = nullptr;
    QLineEdit *m_out = nullptr;
    QLineEdit *m_extra = nullptr;
    QPushButton *m_run = nullptr;
    QPushButton *m_stop = nullptr;
    QPlainTextEdit *m_log = nullptr;
    QLabel *m_status = nullptr;
};

} // namespace quadrobot::settings
