// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "objectlistmodel.h"
#include "tableframe.h"
#include "projectorlink.h"

#include "quadrobot/plugin/icontrolhandler.h"
#include "quadrobot/threadwakeup.h"
#include "quadrobot/vision/object_tracker.h"
#include "quadrobot/vision/rgbd_source.h"
#include "quadrobot/vision/rgbd_source_factory.h"
#include "quadrobot/vision/tabletop_detector.h"

#include <QElapsedTimer>
#include <QThread>
#include <QTimer>
#include <QVariantMap>

#include <deque>
#include <memory>
#include <mutex>

namespace quadrobot::plugins {

/// What the worker hands to the GUI thread after each frame.
struct ObjectFrame {
    bool ok = false;
    QString error;                   ///< why the frame gave no detection (ok == false)
    double timestamp = 0;            ///< frame time, s
    std::vector<ObjectEntry> objects; ///< tracked objects (ids stable across frames)
    vision::StageTimings timings;
    bool endOfSource = false;
};

/// Runs source -> TabletopDetector -> ObjectTracker on its own thread (thesis 3.5.9: "the
/// list is updated dynamically each time a new camera image has been processed"). The next
/// frame is grabbed only when the previous one is done, so a slow frame delays the list but
/// never queues work or blocks the GUI.
class ObjectPipelineWorker : public QObject {
    Q_OBJECT
public:
    /// \a wakeup: woken (from the worker's thread) when frames are waiting in takeFrames().
    ObjectPipelineWorker(std::unique_ptr<vision::RgbdSource> source,
                         vision::TabletopDetector::Params detectorParams,
                         std::vector<vision::ObjectModel> models, int periodMs,
                         ThreadWakeup *wakeup);
    ~ObjectPipelineWorker() override;

public slots:
    void begin();
    /// Stops for good: closes the timer and the source. Runs in the worker's thread.
    void halt();

    /// The frames done since the last call, oldest first (any thread; the handler calls it
    /// when its wakeup fires).
    std::deque<ObjectFrame> takeFrames();

private:
    void step();
    /// Hands \a frame to the GUI thread under m_framesMutex and an eventfd wake-up, not as a
    /// queued signal argument: Qt copies such an argument in the emitting thread after
    /// anything we could annotate, and orders the copy (and its posted event) with a futex
    /// TSan cannot see (docs/reliability.md "ThreadSanitizer", rows 16, 18).
    void post(ObjectFrame frame);

    ThreadWakeup *m_wakeup;
    std::mutex m_framesMutex;
    std::deque<ObjectFrame> m_frames; ///< under m_framesMutex

    std::unique_ptr<vision::RgbdSource> m_source;
    vision::TabletopDetector m_detector;
    vision::ObjectTracker m_tracker;
    /// The last table plane found: a frame without one (a hand over the table) keeps it, the
    /// table has not moved.
    std::optional<TableFrame> m_table;
    std::vector<vision::ObjectModel> m_models; ///< described in begin(), on the worker thread
    int m_periodMs;
    QTimer *m_timer = nullptr;
    bool m_stopped = false;
};

/// The ObjectHandler component (thesis 3.5.9). A controlHandler-kind plugin so that the
/// existing PluginCatalog / HandlerManager create, configure and start it like any device;
/// it emits no navigation commands itself. Screens get the list model through the
/// `objects` property (HandlerManager::handler(id)->property("objects")); selecting a row
/// logs an `object_selected` event and emits objectSelected() for the caregiver view and
/// external systems (a robotic arm controller).
class ObjectHandler : public IControlHandler {
    Q_OBJECT
    Q_PROPERTY(QAbstractItemModel *objects READ objects CONSTANT)
    Q_PROPERTY(QVariantMap selectedObject READ selectedObject NOTIFY objectSelected)
    Q_PROPERTY(QString lastError READ lastError NOTIFY lastErrorChanged)
    Q_PROPERTY(QString projectorStatus READ projectorStatus NOTIFY projectorStatusChanged)
public:
    struct Params {
        QString source;          ///< .pcd file (repeated) or folder of .pcd frames; stereo pairs
        bool loop = true;        ///< replay a sequence forever
        /// Which source and its own options (type, stereo calibration and devices, OpenNI2
        /// device); `source` and `loop` above fill its path and loop.
        vision::RgbdSourceConfig sourceConfig;
        int periodMs = 100;      ///< wait between frames (10 fps camera rate)
        QString modelFolder;     ///< CAD models (.pcd / .obj); empty: shapes only
        vision::TabletopDetector::Params detector;
        ProjectorLink::Params projector; ///< highlights (thesis 4.1.3); off without calibration
    };

    explicit ObjectHandler(Params params, QObject *parent = nullptr);
    ~ObjectHandler() override;

    void start() override;
    /// Stops the worker thread and waits for it (also done by the destructor).
    void stop();

    QAbstractItemModel *objects() { return &m_model; }
    ObjectListModel &model() { return m_model; }
    QVariantMap selectedObject() const { return m_selected; }
    QString lastError() const { return m_lastError; }
    int framesProcessed() const { return m_frames; }
    const vision::StageTimings &lastTimings() const { return m_lastTimings; }
    /// Whether the projector highlights objects, or why not ("Projector not calibrated ...").
    QString projectorStatus() const { return m_projector.status(); }
    const ProjectorLink &projector() const { return m_projector; }

    /// Selects the object in \a row of the model: logs it and publishes it.
    Q_INVOKABLE bool selectObject(int row);

signals:
    void objectSelected(const QVariantMap &object);
    void objectsUpdated(int count);
    void lastErrorChanged(const QString &error);
    void projectorStatusChanged(const QString &status);

private:
    /// Opens the source and starts the worker; a missing camera is retried (m_reopen).
    void openSource();
    void onFrame(const ObjectFrame &frame);
    void highlightCurrentRow();

    Params m_params;
    ObjectListModel m_model;
    ProjectorLink m_projector;
    void takeWorkerFrames();

    /// The worker's frames are waiting (declared before m_thread: it outlives the thread).
    ThreadWakeup m_workerFrames{[this] { takeWorkerFrames(); }};
    QThread m_thread;
    ObjectPipelineWorker *m_worker = nullptr;
    QTimer m_reopen; ///< retries a camera that was not there at start (plugged in later)
    QVariantMap m_selected;
    QString m_lastError;
    int m_frames = 0;
    vision::StageTimings m_lastTimings;
};

} // namespace quadrobot::plugins

Q_DECLARE_METATYPE(quadrobot::plugins::ObjectFrame)
