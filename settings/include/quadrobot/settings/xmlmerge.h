// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/core/xmltree.h"

#include <QByteArray>
#include <QList>
#include <QString>

#include <optional>

namespace quadrobot::settings {

/// A three-way merge of two edits of one XML file (issue 7 "concurrent change ... offered to
/// reload or merge, never silently overwritten").
///
/// base is the file as Settings loaded it, mine the therapist's edited tree, theirs what is on
/// disk now (the app or another editor wrote it). Elements are matched by their name and
/// identity attribute (`id`, else `name`; a keyboard `<key>` by its `action`, else `chars`),
/// elements without one by their position among same-named siblings, comments by their text.
/// Every attribute and text changed on one side only is taken from that side; elements added
/// or removed on one side are added or removed; unknown elements and comments stay where they
/// are. What both sides changed differently is a Conflict — the same attribute with two
/// values, an element removed on one side and changed on the other, or the children reordered
/// differently on both — and is left to the person to decide; result() gives nothing until
/// every conflict is decided.
class XmlMerge {
public:
    enum class Side { Undecided, Mine, Theirs };

    struct Conflict {
        QString field;  ///< "handler "keys" › param "interval" › value" (root element omitted)
        QString mine;   ///< the value in the edited tree; "(not set)" / "(removed)"
        QString theirs; ///< the value on disk
        QString where;  ///< "file:line:column" of the element on disk, empty if removed there
        Side choice = Side::Undecided;
    };

    XmlMerge(const XmlDocument &base, const XmlDocument &mine, const XmlDocument &theirs);

    const QList<Conflict> &conflicts() const { return m_conflicts; }
    void choose(int index, Side side);
    bool resolved() const;
    /// Changes found only on disk that the merge takes over (attributes, texts, elements
    /// added or removed, a new order).
    int theirChanges() const { return m_theirChanges; }
    /// Changes found only in the edited tree that the merge keeps.
    int myChanges() const { return m_myChanges; }

    /// The merged document with the choices made; nullopt while a conflict is undecided.
    std::optional<XmlDocument> result() const;

private:
    QList<Conflict> m_conflicts;
    int m_theirChanges = 0;
    int m_myChanges = 0;
    XmlDocument m_base;
    XmlDocument m_mine;
    XmlDocument m_theirs;
};

/// What a file holds on disk now, as the "theirs" of a merge.
struct DiskVersion {
    QByteArray data;
    XmlDocument document;
};

/// Reads and parses \a path; nullopt with *error ("file:line:column: ...") if the file is gone
/// or not well-formed XML (then only Reload or Keep mine are possible).
std::optional<DiskVersion> readDiskVersion(const QString &path, ConfigError *error);

/// A deep copy of \a doc (prolog comments and root).
XmlDocument cloneDocument(const XmlDocument &doc);

} // namespace quadrobot::settings
