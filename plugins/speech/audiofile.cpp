// SPDX-License-Identifier: GPL-3.0-or-later
#include "audiofile.h"

#include <QDir>
#include <QFileInfo>
#include <QTemporaryFile>

#include <sndfile.h>

#include <memory>

namespace quadrobot::speech {

namespace {

struct SndFileCloser {
    void operator()(SNDFILE *f) const { sf_close(f); }
};

} // namespace

std::optional<std::vector<std::int16_t>> readAudioFile(const QString &path, QString *error) {
    const QFileInfo info(path);
    if (!info.isFile()) {
        *error = QStringLiteral("%1: no such audio file").arg(path);
        return std::nullopt;
    }
    SF_INFO sfinfo{};
    // libsndfile needs the layout of headerless files spelled out: the PocketSphinx test
    // recordings (.raw) are 16 kHz 16-bit little-endian mono.
    if (info.suffix().compare(QLatin1String("raw"), Qt::CaseInsensitive) == 0) {
        sfinfo.samplerate = kSampleRate;
        sfinfo.channels = 1;
        sfinfo.format = SF_FORMAT_RAW | SF_FORMAT_PCM_16 | SF_ENDIAN_LITTLE;
    }
    std::unique_ptr<SNDFILE, SndFileCloser> file(
        sf_open(QFile::encodeName(path).constData(), SFM_READ, &sfinfo));
    if (!file) {
        *error = QStringLiteral("%1: not a readable audio file (%2)")
                     .arg(path, QString::fromUtf8(sf_strerror(nullptr)));
        return std::nullopt;
    }
    if (sfinfo.samplerate != kSampleRate) {
        *error = QStringLiteral("%1: sampled at %2 Hz; the speech front end needs %3 Hz "
                                "(convert with: sox IN -r 16000 -c 1 -b 16 OUT.wav)")
                     .arg(path)
                     .arg(sfinfo.samplerate)
                     .arg(kSampleRate);
        return std::nullopt;
    }
    if (sfinfo.frames <= 0 || sfinfo.channels <= 0) {
        *error = QStringLiteral("%1: contains no audio samples").arg(path);
        return std::nullopt;
    }
    std::vector<std::int16_t> interleaved(static_cast<std::size_t>(sfinfo.frames) *
                                          static_cast<std::size_t>(sfinfo.channels));
    const sf_count_t frames = sf_readf_short(file.get(), interleaved.data(), sfinfo.frames);
    if (frames <= 0) {
        *error = QStringLiteral("%1: contains no audio samples").arg(path);
        return std::nullopt;
    }
    std::vector<std::int16_t> mono(static_cast<std::size_t>(frames));
    const int ch = sfinfo.channels;
    for (sf_count_t i = 0; i < frames; ++i) {
        int sum = 0;
        for (int c = 0; c < ch; ++c)
            sum += interleaved[static_cast<std::size_t>(i * ch + c)];
        mono[static_cast<std::size_t>(i)] = static_cast<std::int16_t>(sum / ch);
    }
    return mono;
}

bool writeWavFile(const QString &path, const std::vector<std::int16_t> &samples, QString *error) {
    SF_INFO sfinfo{};
    sfinfo.samplerate = kSampleRate;
    sfinfo.channels = 1;
    sfinfo.format = SF_FORMAT_WAV | SF_FORMAT_PCM_16;
    std::unique_ptr<SNDFILE, SndFileCloser> file(
        sf_open(QFile::encodeName(path).constData(), SFM_WRITE, &sfinfo));
    if (!file) {
        *error = QStringLiteral("%1: cannot write (%2)").arg(path, QString::fromUtf8(sf_strerror(nullptr)));
        return false;
    }
    const auto n = static_cast<sf_count_t>(samples.size());
    if (sf_write_short(file.get(), samples.data(), n) != n) {
        *error = QStringLiteral("%1: short write").arg(path);
        return false;
    }
    return true;
}

bool writeNewWavFile(const QString &path, const std::vector<std::int16_t> &samples,
                     QString *error) {
    if (QFileInfo::exists(path)) {
        *error = QStringLiteral("%1: already exists (not replaced)").arg(path);
        return false;
    }
    // Not QSaveFile: its commit replaces an existing file. A temporary file in the same folder
    // renamed into place is as atomic, and QFile::rename() never replaces an existing file
    // (renameat2 RENAME_NOREPLACE on Linux), so a take written meanwhile by another run is
    // kept as well.
    const QFileInfo target(path);
    QTemporaryFile tmp(target.absoluteDir().filePath(QStringLiteral(".%1.XXXXXX.part")
                                                         .arg(target.fileName())));
    if (!tmp.open()) {
        *error = QStringLiteral("%1: cannot write (%2)").arg(path, tmp.errorString());
        return false;
    }
    tmp.close(); // the name is reserved; libsndfile writes the WAV under it
    QString writeError;
    if (!writeWavFile(tmp.fileName(), samples, &writeError)) {
        *error = QStringLiteral("%1: cannot write (%2)").arg(path, writeError);
        return false;
    }
    // A temporary file is private to its owner (0600); a recording is an ordinary file that
    // the therapist's other tools (and other users of the machine) may read, as arecord's are.
    if (!tmp.setPermissions(QFileDevice::ReadOwner | QFileDevice::WriteOwner |
                            QFileDevice::ReadUser | QFileDevice::WriteUser |
                            QFileDevice::ReadGroup | QFileDevice::ReadOther)) {
        *error = QStringLiteral("%1: cannot write (%2)").arg(path, tmp.errorString());
        return false;
    }
    if (!tmp.rename(target.absoluteFilePath())) {
        *error = QStringLiteral("%1: cannot write (%2)")
                     .arg(path, QFileInfo::exists(path) ? QStringLiteral("already exists, not "
                                                                         "replaced")
                                                        : tmp.errorString());
        return false;
    }
    tmp.setAutoRemove(false);
    return true;
}

} // namespace quadrobot::speech
