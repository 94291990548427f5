// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "calibration.h"

#include <QObject>
#include <QPointF>
#include <QString>

#include <memory>

namespace quadrobot::eyetribe {

/// What the QML calibration view (qml/EyeTribeCalibration.qml) binds to: the point to
/// show (window pixels), whether it is being sampled, progress and the result quality.
/// The view only presents; the run's timing lives in CalibrationRun.
class CalibrationController : public QObject {
    Q_OBJECT
    Q_PROPERTY(bool running READ running NOTIFY changed)
    Q_PROPERTY(QPointF point READ point NOTIFY changed)
    Q_PROPERTY(bool sampling READ sampling NOTIFY changed)
    Q_PROPERTY(int pointIndex READ pointIndex NOTIFY changed)
    Q_PROPERTY(int pointCount READ pointCount NOTIFY changed)
    Q_PROPERTY(QString quality READ quality NOTIFY changed)
    Q_PROPERTY(bool succeeded READ succeeded NOTIFY changed)
    Q_PROPERTY(QString message READ message NOTIFY changed)
public:
    CalibrationController(TrackerClient &client, CalibrationRun::Params params,
                          QObject *parent = nullptr);

    /// Starts a rows x cols calibration over a width x height screen (pixels); the points
    /// are reported relative to \a windowOrigin (the view's position on that screen).
    Q_INVOKABLE bool start(int rows, int cols, double width, double height,
                           QPointF windowOrigin = {});
    Q_INVOKABLE void abort();

    bool running() const { return m_run.isRunning(); }
    QPointF point() const { return m_point; }
    bool sampling() const { return m_sampling; }
    int pointIndex() const { return m_index; }
    int pointCount() const { return m_count; }
    QString quality() const { return m_quality; }
    bool succeeded() const { return m_succeeded; }
    QString message() const { return m_message; }

signals:
    void changed();

private:
    CalibrationRun m_run;
    QPointF m_origin;
    QPointF m_point;
    bool m_sampling = false;
    int m_index = -1;
    int m_count = 0;
    QString m_quality;
    bool m_succeeded = false;
    QString m_message;
};

} // namespace quadrobot::eyetribe
