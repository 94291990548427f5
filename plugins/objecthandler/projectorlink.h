// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "objectlistmodel.h"

#include <QObject>
#include <QString>

#include <memory>

namespace quadrobot::vision {
class ProjectorWindow;
}

namespace quadrobot::plugins {

/// The ObjectHandler's projector (thesis 4.1.3): loads the camera-projector calibration,
/// opens the projector window and hands it the tracked objects and the current one. Without
/// a usable calibration or projector it stays off and says why in status(); the object list
/// does not depend on it.
class ProjectorLink : public QObject {
    Q_OBJECT
public:
    struct Params {
        QString calibration;  ///< calibration file (quadrobot-calibrate --out); empty: off
        int monitor = 1;      ///< projector's monitor (0 = primary display)
        bool animate = true;  ///< pulse the current object's highlight (thesis 5.3.2)
        /// Mesh list (config/models/meshes.txt) for classified objects; empty: their boxes.
        QString meshes;
        QString modelFolder; ///< the classifier's model clouds, anchoring the meshes
    };

    explicit ProjectorLink(Params params, QObject *parent = nullptr);
    ~ProjectorLink() override;

    /// Loads the calibration and opens the window; false when the projector stays off.
    bool start();
    void stop();
    bool calibrated() const { return m_calibrated; }
    bool active() const { return m_window != nullptr; }
    /// One sentence for the patient's screen and the log, e.g. "Projector not calibrated".
    QString status() const { return m_status; }

    /// The latest tracked objects (camera frame, m); returns at once.
    void showObjects(const std::vector<ObjectEntry> &objects);
    /// Highlights the object with track id \a id (-1: none).
    void setCurrentId(int id);
    int currentId() const { return m_currentId; }

signals:
    void statusChanged(const QString &status);

private:
    void push();

    Params m_params;
    bool m_calibrated = false;
    QString m_status;
    std::unique_ptr<vision::ProjectorWindow> m_window;
    std::vector<vision::DetectedObject> m_objects;
    int m_currentId = -1;
};

} // namespace quadrobot::plugins
