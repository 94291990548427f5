// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/devicekit/devicestream.h"

#include <QByteArray>
#include <QElapsedTimer>
#include <QFile>
#include <QString>

#include <cstdint>
#include <memory>
#include <mutex>

namespace quadrobot::devicekit {

/// Writes a device's raw transport stream (bytes as read from the serial port, socket or
/// HID device, plus open/lost markers) to a timestamped JSON-lines file next to the session
/// log (format: devicestream.h). Thread-safe: the HID reader records from its worker
/// thread. Bounded: once the file would exceed the limit, an "end" line is written and
/// nothing more. Every line is flushed, so a crash loses at most the line being written.
class StreamRecorder {
public:
    struct Header {
        QString device;    ///< plugin name ("MindWave")
        QString instance;  ///< instance id from the configuration ("eeg")
        QString transport; ///< "serial", "tcp", "hid"
        QString source;    ///< port, endpoint or HID match as configured
        bool text = false; ///< the stream is UTF-8 text (EyeTribe JSON): stored readable
    };

    /// Opens \a path for writing (truncating) and writes the header. On failure
    /// isRecording() is false and error() says why.
    StreamRecorder(const QString &path, Header header, std::int64_t limitBytes);
    ~StreamRecorder();
    StreamRecorder(const StreamRecorder &) = delete;
    StreamRecorder &operator=(const StreamRecorder &) = delete;

    /// The recorder for a device instance with recording switched on, placed next to the
    /// current session event stream (EventLog::path()) and announced there with a
    /// "device_recording" event. Null, with a warning in \a log's subsystem, when there is
    /// no session log folder or the file cannot be written: the device works regardless.
    static std::unique_ptr<StreamRecorder> forSession(const QString &logger, Header header,
                                                      std::int64_t limitBytes);

    void recordOpen(const QString &description);
    void recordData(const QByteArray &bytes);
    void recordLost(const QString &reason);

    bool isRecording() const;
    QString path() const { return m_path; }
    QString error() const { return m_error; }
    /// Bytes written to the file so far (header included).
    std::int64_t bytesWritten() const;
    /// True once the size limit stopped the recording.
    bool isTruncated() const;

private:
    void writeLine(const QByteArray &line);

    QString m_path;
    QString m_error;
    Header m_header;
    std::int64_t m_limit;
    mutable std::mutex m_mutex;
    QFile m_file;
    QElapsedTimer m_clock;
    std::int64_t m_written = 0;
    bool m_truncated = false;
};

} // namespace quadrobot::devicekit
