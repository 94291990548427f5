// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>
#include <QString>

namespace quadrobot::settings {

/// What saving one of the editors' files came to (ConfigModel, ListModel, LayoutModel).
enum class SaveResult { Saved, Invalid, ChangedOnDisk, WriteFailed };

/// Remembers what a file looked like when it was read (the SHA-256 of its bytes) so that an
/// editor can tell, before writing, whether the app or another editor has changed it since.
/// Saving over such a change is refused, never done silently (issue 7); the bytes read are
/// also the base of a three-way merge (XmlMerge).
class WatchedFile {
public:
    /// Reads \a path and remembers its state; returns false and sets *error if unreadable.
    bool read(const QString &path, QByteArray *data, QString *error);
    /// Forgets any previous state: \a path is a new file that does not exist yet.
    void reset(const QString &path);

    QString path() const { return m_path; }
    /// True when the file on disk differs from what was read or last written (a deleted
    /// file counts as changed; a new file that still does not exist does not).
    bool changedOnDisk() const;
    /// Writes \a data atomically, keeping the previous version as "<path>.bak", and
    /// remembers the new state.
    bool write(const QByteArray &data, QString *error);

    /// The editors' save step after validation: refuses (ChangedOnDisk, *message says so)
    /// when the file changed on disk and \a overwrite is false, else creates the folder and
    /// writes (Saved, or WriteFailed with *message the reason).
    SaveResult save(const QByteArray &data, bool overwrite, QString *message);

    /// The bytes last read or written: the common ancestor ("base") of a three-way merge
    /// when the file changed on disk under unsaved edits (XmlMerge). Empty for a new file.
    QByteArray baseData() const { return m_base; }
    /// After a merge: \a diskData (what the merge read from disk) is the new base, so the next
    /// save() is refused only if the file changes again.
    void adopt(const QByteArray &diskData);

    static QByteArray hash(const QByteArray &data);

private:
    QString m_path;
    QByteArray m_hash;     ///< empty: the file did not exist when read
    QByteArray m_base;
};

} // namespace quadrobot::settings
