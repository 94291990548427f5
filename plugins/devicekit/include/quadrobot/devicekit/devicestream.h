// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>
#include <QVariantMap>

#include <cstdint>

namespace quadrobot::devicekit {

/// How a replayed device stream is paced.
enum class ReplayTiming {
    Original, ///< every chunk at its recorded time after the replay started (a live re-run)
    Fast,     ///< as fast as the decoders take it, with the recorded times as their clock
};

/// The recording / replay switches every device plugin reads from its parameters
/// ("record", "recordLimit", "replay", "replayTiming"; docs/report.md "Device streams").
struct DeviceStreamOptions {
    bool record = false;
    /// Largest recording file in bytes. EyeTribe, the busiest stream, records about
    /// 16 KB/s (the 75 s LincolnPsychTech session at 30 frames/s gives 1.2 MB), MindWave
    /// 5.5 KB/s (docs/report.md): 128 MiB holds over two hours of eye tracking, longer than
    /// any session of thesis 5.2, and three devices cannot fill a small disk.
    std::int64_t recordLimitBytes = std::int64_t{128} * 1024 * 1024;
    QString replayFile; ///< non-empty: read this recording instead of opening the device
    ReplayTiming replayTiming = ReplayTiming::Original;

    bool replaying() const { return !replayFile.isEmpty(); }

    /// Reads the switches from a plugin's typed parameters (missing ones keep their default;
    /// recordLimit is in MiB).
    static DeviceStreamOptions fromParams(const QVariantMap &params);
};

/// The recording file format: JSON lines, the first one the header
///   {"format":"quadrobot-device-stream","v":1,"device":"MindWave","instance":"eeg",...}
/// then one object per transport event with "ms" since the recording started:
///   {"ms":12,"open":"/dev/ttyUSB0 at 57600 bit/s"}   transport opened / connected
///   {"ms":15,"b64":"qqoEgAIA..."}                      bytes received (binary streams)
///   {"ms":15,"text":"{\"category\":...}\n"}            bytes received (UTF-8 streams)
///   {"ms":900,"lost":"no data for 3 s"}               transport closed or failed
///   {"ms":...,"end":"size limit of 128 MiB reached"}  nothing more was recorded
inline constexpr char kStreamFormat[] = "quadrobot-device-stream";
inline constexpr int kStreamFormatVersion = 1;

/// "events-20261213-101500-123.jsonl" → "<same folder>/devices-20261213-101500-123-<id>.jsonl":
/// the recording file of device instance \a instanceId next to the session's event stream.
/// Empty when \a eventLogPath is empty (no session log folder).
QString recordingPathFor(const QString &eventLogPath, const QString &instanceId);

} // namespace quadrobot::devicekit
