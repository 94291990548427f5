// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QObject>
#include <QString>

class QQuickWindow;

namespace quadrobot {

/// Saves a PNG of the window after every screen change, current-item change and selection
/// (for the demo run, the docs and screenshot tests): "<dir>/007-item_selected-main.png".
class ScreenshotRecorder : public QObject {
    Q_OBJECT
public:
    ScreenshotRecorder(QQuickWindow *window, QString directory, QObject *parent = nullptr);
    ~ScreenshotRecorder() override;

    int saved() const { return m_saved; }
    /// Grabs the window now and writes "<dir>/<name>.png". Returns the path or empty.
    QString save(const QString &name);

private slots:
    void onEvent(const QString &type, const QString &screen, qint64 seq);

private:
    QQuickWindow *m_window;
    QString m_dir;
    int m_observer = 0;
    int m_saved = 0;
};

} // namespace quadrobot
