// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "trackerclient.h"

#include <QObject>
#include <QPointF>
#include <QTimer>

#include <vector>

namespace quadrobot::eyetribe {

/// Drives the Tracker Server's calibration (API "Category Calibration"): start with the
/// point count, then for each point pointstart at its screen position, let the user look
/// at it for the sample time, pointend; the last pointend returns the calibresult. A view
/// shows pointShown(); this class owns the timing.
class CalibrationRun : public QObject {
    Q_OBJECT
public:
    struct Params {
        /// Time a point is shown before sampling starts (ms): the eyes need ~200 ms for a
        /// saccade and settling; 500 ms leaves room for users with slow eye movements.
        int settleMs = 500;
        /// Sampling time per point (ms): the EyeTribe UI allows 500-2000 ms and recommends
        /// about 750 ms as a starting point (documentation, "Point sample time").
        int sampleMs = 750;
    };

    CalibrationRun(TrackerClient &client, Params params, QObject *parent = nullptr);

    /// The usual EyeTribe layout: a rows x cols grid inset by \a margin (fraction of the
    /// screen) on a width x height screen, row by row.
    static std::vector<QPointF> gridPoints(int rows, int cols, double width, double height,
                                           double margin = 0.1);

    /// Starts a calibration over \a points (screen pixels). The API needs at least 7, and
    /// recommends 9 or more. Returns false (and emits failed) if it cannot start.
    bool start(std::vector<QPointF> points);
    void abort();
    bool isRunning() const { return m_running; }

signals:
    /// Show point \a index at \a screenPoint now; sampling starts after the settle time.
    void pointShown(int index, QPointF screenPoint);
    void pointSampled(int index);
    void finished(const quadrobot::eyetribe::CalibrationResult &result);
    void failed(const QString &message);

private:
    void onReply(const TrackerReply &reply);
    void showPoint();
    void fail(const QString &message);

    TrackerClient &m_client;
    Params m_params;
    std::vector<QPointF> m_points;
    int m_index = -1;
    bool m_running = false;
    QTimer m_timer;
    enum class Step { Starting, Settling, Sampling, Ending } m_step = Step::Starting;
};

} // namespace quadrobot::eyetribe
