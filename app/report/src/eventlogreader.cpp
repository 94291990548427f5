// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/report/eventlogreader.h"

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QFileInfo>
#include <QHash>
#include <QRegularExpression>

#include <simdjson.h>

#include <algorithm>
#include <string_view>

namespace quadrobot::report {
namespace {

// The newest event format this reader understands (docs/events.md).
constexpr int kFormatVersion = 1;
// Strings longer than this are typed text or messages, rarely repeated: not interned.
constexpr std::size_t kInternMax = 48;

/// One QString per distinct short string: keys, device names, commands and screen ids repeat
/// on every line, and sharing them keeps reading fast and memory small.
class Interner {
public:
    const QString &get(std::string_view s) {
        const QByteArray key = QByteArray::fromRawData(s.data(), static_cast<qsizetype>(s.size()));
        auto it = m_strings.constFind(key);
        if (it != m_strings.constEnd())
            return it.value();
        const QByteArray owned(s.data(), static_cast<qsizetype>(s.size()));
        return *m_strings.insert(owned, QString::fromUtf8(owned));
    }

private:
    QHash<QByteArray, QString> m_strings;
};

QString text(Interner &interner, std::string_view s) {
    return s.size() <= kInternMax ? interner.get(s)
                                  : QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}

enum class LineResult { Ok, Corrupt, NewerVersion };

LineResult parseLine(simdjson::ondemand::parser &parser, const char *data, std::size_t length,
                     std::size_t capacity, Interner &interner, Event *out, int *version) {
    using namespace simdjson;
    ondemand::document doc;
    if (parser.iterate(data, length, capacity).get(doc) != SUCCESS)
        return LineResult::Corrupt;
    ondemand::object object;
    if (doc.get_object().get(object) != SUCCESS)
        return LineResult::Corrupt;
    bool haveMs = false;
    bool haveType = false;
    *version = 0;
    for (auto member : object) {
        std::string_view key;
        if (member.unescaped_key().get(key) != SUCCESS)
            return LineResult::Corrupt;
        ondemand::value value;
        if (member.value().get(value) != SUCCESS)
            return LineResult::Corrupt;
        ondemand::json_type type;
        if (value.type().get(type) != SUCCESS)
            return LineResult::Corrupt;
        if (key == "v") {
            int64_t v = 0;
            if (value.get_int64().get(v) != SUCCESS)
                return LineResult::Corrupt;
            *version = static_cast<int>(v);
            if (*version > kFormatVersion)
                return LineResult::NewerVersion;
        } else if (key == "ms") {
            int64_t ms = 0;
            if (value.get_int64().get(ms) != SUCCESS)
                return LineResult::Corrupt;
            out->ms = ms;
            haveMs = true;
        } else if (key == "seq") {
            int64_t seq = 0;
            if (value.get_int64().get(seq) != SUCCESS)
                return LineResult::Corrupt;
            out->seq = seq;
        } else if (key == "type" || key == "t" || type == ondemand::json_type::string) {
            std::string_view s;
            if (value.get_string().get(s) != SUCCESS)
                return LineResult::Corrupt;
            if (key == "type") {
                out->type = interner.get(s);
                haveType = true;
            } else if (key == "t") {
                out->timeText = QString::fromLatin1(s.data(), static_cast<qsizetype>(s.size()));
            } else {
                out->fields.append({interner.get(key), text(interner, s), 0, false});
            }
        } else if (type == ondemand::json_type::number) {
            double d = 0;
            if (value.get_double().get(d) != SUCCESS)
                return LineResult::Corrupt;
            std::string_view raw = value.raw_json_token();
            while (!raw.empty() && (raw.back() == ' ' || raw.back() == ','))
                raw.remove_suffix(1);
            out->fields.append({interner.get(key), text(interner, raw), d, true});
        } else if (type == ondemand::json_type::boolean) {
            bool b = false;
            if (value.get_bool().get(b) != SUCCESS)
                return LineResult::Corrupt;
            out->fields.append({interner.get(key), b ? QStringLiteral("true") : QStringLiteral("false"),
                                b ? 1.0 : 0.0, false});
        } else if (type == ondemand::json_type::array) {
            // Lists of names (list_path): kept as "Food / Drinks".
            QStringList parts;
            ondemand::array array;
            if (value.get_array().get(array) != SUCCESS)
                return LineResult::Corrupt;
            for (auto element : array) {
                std::string_view part;
                if (element.get_string().get(part) == SUCCESS)
                    parts.append(text(interner, part));
            }
            out->fields.append({interner.get(key), parts.join(QStringLiteral(" / ")), 0, false});
        }
        // Objects and nulls carry nothing the report uses; they are skipped.
    }
    if (!haveMs || !haveType || *version < 1)
        return LineResult::Corrupt;
    return LineResult::Ok;
}

} // namespace

namespace {

/// A rotated part: "<stem>.<n>.<suffix>" with n >= 1 (EventLog's rotation).
const QRegularExpression &partPattern() {
    static const QRegularExpression re(QStringLiteral("^(.*)\\.([1-9][0-9]{0,5})\\.(jsonl)$"));
    return re;
}

/// Appends the events of one file of a stream to \a s. Returns false (with s->rejected set)
/// if the stream must not be used at all.
bool readFile(const QString &path, const ReadOptions &options, simdjson::ondemand::parser &parser,
              Interner &interner, Session *s, int *good) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        s->rejected = QStringLiteral("cannot read %1: %2").arg(path, file.errorString());
        return false;
    }
    // simdjson reads up to SIMDJSON_PADDING bytes past a document: the whole file is loaded
    // once with that much slack, and each line is parsed in place.
    const qint64 size = file.size();
    std::string buffer(static_cast<std::size_t>(size) + simdjson::SIMDJSON_PADDING, '\0');
    if (file.read(buffer.data(), size) != size) {
        s->rejected = QStringLiteral("cannot read %1: %2").arg(path, file.errorString());
        return false;
    }
    const bool filter = options.from.isValid() || options.to.isValid();
    std::size_t pos = 0;
    const auto end = static_cast<std::size_t>(size);
    while (pos < end) {
        std::size_t nl = buffer.find('\n', pos);
        if (nl == std::string::npos || nl > end)
            nl = end;
        std::size_t len = nl - pos;
        while (len > 0 && (buffer[pos + len - 1] == '\r' || buffer[pos + len - 1] == ' '))
            --len;
        if (len > 0) {
            Event e;
            int version = 0;
            const auto r = parseLine(parser, buffer.data() + pos, len, buffer.size() - pos,
                                     interner, &e, &version);
            if (r == LineResult::NewerVersion) {
                s->rejected = QStringLiteral("written by a newer Quadrobot (event format %1; "
                                             "this report reads up to %2)")
                                  .arg(version)
                                  .arg(kFormatVersion);
                return false;
            }
            if (r == LineResult::Corrupt) {
                ++s->corruptLines;
            } else {
                ++*good;
                bool keep = true;
                if (filter) {
                    const QDateTime t = e.time();
                    keep = !t.isValid() || ((!options.from.isValid() || t >= options.from) &&
                                            (!options.to.isValid() || t <= options.to));
                }
                if (keep)
                    s->events.append(std::move(e));
            }
        }
        pos = nl + 1;
    }
    return true;
}

} // namespace

QString streamPath(const QString &path) {
    const QRegularExpressionMatch m = partPattern().match(path);
    return m.hasMatch() ? m.captured(1) + QLatin1Char('.') + m.captured(3) : path;
}

QStringList streamFiles(const QString &path) {
    const QString base = streamPath(path);
    const QFileInfo info(base);
    const QString stem = info.completeBaseName();
    const QString suffix = info.suffix();
    std::vector<std::pair<int, QString>> parts;
    const QStringList candidates =
        info.dir().entryList({QStringLiteral("%1.*.%2").arg(stem, suffix)}, QDir::Files);
    for (const QString &name : candidates) {
        const QRegularExpressionMatch m = partPattern().match(name);
        if (m.hasMatch() && m.captured(1) == stem)
            parts.emplace_back(m.captured(2).toInt(), info.dir().filePath(name));
    }
    // Higher numbers are older (the newest rotated part is .1).
    std::sort(parts.begin(), parts.end(),
              [](const auto &a, const auto &b) { return a.first > b.first; });
    QStringList files;
    for (const auto &[n, file] : parts)
        files.append(file);
    if (info.exists() || files.isEmpty())
        files.append(base);
    return files;
}

Session readSession(const QString &path, const ReadOptions &options) {
    Session s;
    s.file = streamPath(path);
    s.profile = QFileInfo(s.file).dir().dirName();
    if (s.profile == QLatin1String("logs"))
        s.profile = QFileInfo(QFileInfo(s.file).dir().absolutePath()).dir().dirName();
    simdjson::ondemand::parser parser;
    Interner interner;
    int good = 0;
    for (const QString &file : streamFiles(s.file)) {
        ++s.parts;
        if (!readFile(file, options, parser, interner, &s, &good)) {
            s.events.clear();
            return s;
        }
    }
    if (good == 0 && s.corruptLines > 0)
        s.rejected = QStringLiteral("not a Quadrobot event stream (%1 unreadable lines)").arg(s.corruptLines);
    if (!s.events.isEmpty()) {
        s.start = s.events.first().time();
        s.durationMs = s.events.last().ms - s.events.first().ms;
    }
    return s;
}

QList<Session> readLogs(const QStringList &folders, const ReadOptions &options) {
    QStringList files;
    for (const QString &folder : folders) {
        if (QFileInfo(folder).isFile()) {
            files.append(folder);
            continue;
        }
        QDirIterator it(folder, {QStringLiteral("events-*.jsonl")}, QDir::Files,
                        QDirIterator::Subdirectories);
        while (it.hasNext())
            files.append(it.next());
    }
    for (QString &f : files)
        f = streamPath(f);
    files.removeDuplicates();
    QList<Session> sessions;
    for (const QString &f : files)
        sessions.append(readSession(f, options));
    std::stable_sort(sessions.begin(), sessions.end(), [](const Session &a, const Session &b) {
        return a.start != b.start ? a.start < b.start : a.file < b.file;
    });
    return sessions;
}

} // namespace quadrobot::report
