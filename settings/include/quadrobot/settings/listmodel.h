// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/core/xmltree.h"
#include "quadrobot/settings/watchedfile.h"

#include <QAbstractItemModel>
#include <QList>

namespace quadrobot::settings {

/// An item list file (config/lists/*.xml) as an editable tree (thesis 3.2 use case 11:
/// hierarchical lists, a sub-list opens when its parent item is selected). Columns are the
/// item attributes name, image, next and say; other attributes (x, y, width, height of a
/// CustomList, or ones added later) and comments stay in the tree untouched.
class ListModel : public QAbstractItemModel {
    Q_OBJECT
public:
    enum Column { Name, Image, Next, Say, ColumnCount };
    using SaveResult = settings::SaveResult;

    explicit ListModel(QObject *parent = nullptr);

    bool load(const QString &path, ConfigError *error);
    /// An empty new list at \a path (written on save()).
    void create(const QString &path);
    bool isLoaded() const { return m_doc.root != nullptr; }
    QString path() const { return m_file.path(); }
    bool isModified() const { return m_modified; }
    const XmlDocument &document() const { return m_doc; }
    bool changedOnDisk() const { return m_file.changedOnDisk(); }

    /// <list> attributes: title, rows, columns, background. Empty removes.
    QString listAttribute(const QString &key) const;
    void setListAttribute(const QString &key, const QString &value);

    /// Any attribute of an item (x, y, width, height of a CustomList region, ...). Empty
    /// \a value removes it.
    QString itemAttribute(const QModelIndex &index, const QString &key) const;
    void setItemAttribute(const QModelIndex &index, const QString &key, const QString &value);

    /// Inserts a new item named \a name at \a row under \a parent (row -1: at the end).
    QModelIndex insertItem(const QModelIndex &parent, int row, const QString &name);
    bool removeItem(const QModelIndex &index);
    /// Moves an item one place up or down among its siblings; returns its new index.
    QModelIndex moveItem(const QModelIndex &index, int delta);
    /// Makes the item the last child of its previous sibling (a sub-list); returns new index.
    QModelIndex indent(const QModelIndex &index);
    /// Moves the item out of its sub-list, right after its parent; returns new index.
    QModelIndex outdent(const QModelIndex &index);

    /// The same checks the app makes when it loads the list (loadItemList), on the unsaved
    /// tree: "file:line:column: message" lines; warnings prefixed "warning: ".
    QStringList validate(bool *hasErrors) const;
    SaveResult save(bool overwrite, QString *message);
    bool reload(ConfigError *error) { return load(path(), error); }
    /// The file's state on disk when read or last saved (WatchedFile::baseData is the base
    /// of a merge).
    const WatchedFile &file() const { return m_file; }
    /// Takes \a merged (XmlMerge of the edits with \a diskData, the version now on disk) as
    /// the edited tree; it stays unsaved, and saving validates it like any edit.
    void acceptMerge(XmlDocument merged, const QByteArray &diskData);

    // QAbstractItemModel
    QModelIndex index(int row, int column, const QModelIndex &parent = {}) const override;
    QModelIndex parent(const QModelIndex &child) const override;
    int rowCount(const QModelIndex &parent = {}) const override;
    int columnCount(const QModelIndex &parent = {}) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    bool setData(const QModelIndex &index, const QVariant &value, int role = Qt::EditRole) override;
    Qt::ItemFlags flags(const QModelIndex &index) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

    XmlNode *node(const QModelIndex &index) const;
    QModelIndex indexOf(const XmlNode *node, int column = 0) const;

signals:
    void modifiedChanged();

private:
    XmlNode *parentNode(const XmlNode *child) const;
    XmlNode *nodeOrRoot(const QModelIndex &index) const;
    void touch();

    XmlDocument m_doc;
    WatchedFile m_file;
    bool m_modified = false;
};

} // namespace quadrobot::settings
