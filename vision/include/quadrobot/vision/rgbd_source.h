// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace quadrobot::vision {

/// One point of an RGB-D cloud in the camera frame: x right, y down, z forward, metres.
/// Invalid (no depth) points have NaN coordinates. `label` is the per-point ground-truth
/// label when the file carries one (OSD scenes), else 0.
struct RgbdPoint {
    float x = 0.0F;
    float y = 0.0F;
    float z = 0.0F;
    std::uint8_t r = 0;
    std::uint8_t g = 0;
    std::uint8_t b = 0;
    std::uint32_t label = 0;

    bool isValid() const;
};

/// A coloured cloud with a capture time. Organised clouds (height > 1) keep the depth
/// image layout: point (u, v) is points[v * width + u] (thesis 4.1.2, "organized").
struct RgbdFrame {
    std::vector<RgbdPoint> points;
    int width = 0;
    int height = 0;
    double timestamp = 0.0; ///< seconds; from the file name when it has one, else source time
    std::string origin;     ///< file or device it came from, for messages
    bool hasLabels = false; ///< the file had a `label` field

    bool isOrganised() const { return height > 1 && width * height == int(points.size()); }
    std::size_t validCount() const;
};

/// Reads one PCD file (any of the x y z [rgb|rgba] [label] layouts PCL writes, ascii,
/// binary or binary_compressed). Returns nullopt and sets *error ("file: reason") when the
/// file is missing or unreadable. An empty or all-NaN cloud is returned as such.
std::optional<RgbdFrame> loadPcd(const std::filesystem::path &path, std::string *error);

/// Writes \a frame as a binary PCD (x y z rgba [label]); false and *error on failure.
bool savePcd(const std::filesystem::path &path, const RgbdFrame &frame, std::string *error);

/// Seconds since the epoch from a PCL grabber file name "frame_20121214T142255.814212.pcd"
/// (UTC); nullopt when the name has no such stamp.
std::optional<double> timestampFromFileName(const std::string &fileName);

/// Anything that produces frames: PCD files, a PCD sequence, an OpenNI2 camera, the stereo
/// camera. grab() never blocks longer than one frame period.
class RgbdSource {
public:
    virtual ~RgbdSource() = default;
    /// The next frame, or nullopt with *error set (end of a non-looping sequence: error
    /// "end of sequence").
    virtual std::optional<RgbdFrame> grab(std::string *error) = 0;
    /// Human-readable name ("PCD sequence /data/seq (3 frames)").
    virtual std::string describe() const = 0;
};

/// A single PCD file, delivered once or over and over (`repeat`), each time with the
/// current wall-clock time as timestamp (a still scene seen by a fixed camera).
class PcdFileSource : public RgbdSource {
public:
    PcdFileSource(std::filesystem::path path, bool repeat);
    std::optional<RgbdFrame> grab(std::string *error) override;
    std::string describe() const override;

private:
    std::filesystem::path m_path;
    bool m_repeat;
    bool m_done = false;
    std::optional<RgbdFrame> m_cached;
};

/// All *.pcd files of a folder in name order (the grabber names sort by time). Timestamps
/// come from the file names; files without a stamp get `periodSec` spacing after the
/// previous one. With `loop` the sequence restarts, timestamps continuing to increase.
class PcdSequenceSource : public RgbdSource {
public:
    PcdSequenceSource(std::filesystem::path folder, bool loop, double periodSec = 1.0 / 30.0);
    std::optional<RgbdFrame> grab(std::string *error) override;
    std::string describe() const override;
    std::size_t size() const { return m_files.size(); }
    const std::vector<std::filesystem::path> &files() const { return m_files; }

private:
    std::filesystem::path m_folder;
    bool m_loop;
    double m_period;
    std::vector<std::filesystem::path> m_files;
    std::size_t m_next = 0;
    double m_loopOffset = 0.0; ///< added to stamps after each wrap so time increases
    double m_lastStamp = 0.0;
};

/// A source for \a path: a folder becomes a PcdSequenceSource, a .pcd file a
/// PcdFileSource (repeating). nullptr and *error when the path does not exist.
std::unique_ptr<RgbdSource> openRgbdSource(const std::filesystem::path &path, bool loop,
                                           std::string *error);

} // namespace quadrobot::vision
