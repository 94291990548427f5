// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>
#include <QDir>
#include <QFile>
#include <QString>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include <unistd.h>

namespace quadrobot::fuzz {

/// Aborts with a message: a broken invariant must be a finding, like a crash.
[[noreturn]] inline void fail(const char *what) {
    std::fprintf(stderr, "fuzz invariant broken: %s\n", what);
    std::abort();
}

/// Reads the bytes of a fuzz input: the parsers under test take whole files or chunks.
inline QByteArray bytes(const std::uint8_t *data, std::size_t size) {
    return QByteArray(reinterpret_cast<const char *>(data), static_cast<qsizetype>(size));
}

/// Writes the input to one scratch file per process (the loaders under test read paths),
/// in /dev/shm when present so millions of runs do not wear a disk.
inline QString scratchFile(const QByteArray &contents, const char *suffix) {
    static const QString dir = QDir(QStringLiteral("/dev/shm")).exists()
                                   ? QStringLiteral("/dev/shm")
                                   : QDir::tempPath();
    const QString path = QStringLiteral("%1/quadrobot-fuzz-%2%3")
                             .arg(dir)
                             .arg(static_cast<qint64>(::getpid()))
                             .arg(QLatin1String(suffix));
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate))
        fail("cannot write the scratch file");
    file.write(contents);
    return path;
}

} // namespace quadrobot::fuzz
