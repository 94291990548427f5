// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/core/screenshots.h"

#include "quadrobot/plugin/eventlog.h"
#include "quadrobot/plugin/log.h"

#include <QDir>
#include <QImage>
#include <QQuickWindow>
#include <QTimer>

namespace quadrobot {
namespace {
// The view updates on the next frame after the event; 120 ms is a few frames at 60 Hz and
// still well before the next scripted command (>= 300 ms apart in the demo).
constexpr int kSettleMs = 120;
} // namespace

ScreenshotRecorder::ScreenshotRecorder(QQuickWindow *window, QString directory, QObject *parent)
    : QObject(parent), m_window(window), m_dir(std::move(directory)) {
    QDir().mkpath(m_dir);
    m_observer = EventLog::addObserver([this](const QJsonObject &e) {
        const QString type = e.value(QLatin1String("type")).toString();
        if (type != QLatin1String("screen_shown") && type != QLatin1String("item_selected") &&
            type != QLatin1String("item_current") && type != QLatin1String("answer"))
            return;
        QMetaObject::invokeMethod(this, "onEvent", Qt::QueuedConnection, Q_ARG(QString, type),
                                  Q_ARG(QString, e.value(QLatin1String("screen")).toString()),
                                  Q_ARG(qint64, e.value(QLatin1String("seq")).toInteger()));
    });
}

ScreenshotRecorder::~ScreenshotRecorder() { EventLog::removeObserver(m_observer); }

void ScreenshotRecorder::onEvent(const QString &type, const QString &screen, qint64 seq) {
    const QString name = QStringLiteral("%1-%2-%3").arg(seq, 4, 10, QLatin1Char('0')).arg(type, screen);
    QTimer::singleShot(kSettleMs, this, [this, name] { save(name); });
}

QString ScreenshotRecorder::save(const QString &name) {
    if (!m_window)
        return {};
    const QImage image = m_window->grabWindow();
    const QString path = QDir(m_dir).filePath(name + QStringLiteral(".png"));
    if (image.isNull() || !image.save(path)) {
        log::get("core.screenshots")->warn("cannot save screenshot {}", path.toStdString());
        return {};
    }
    ++m_saved;
    return path;
}

} // namespace quadrobot
