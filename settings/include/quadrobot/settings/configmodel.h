// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/core/config.h"
#include "quadrobot/core/xmltree.h"
#include "quadrobot/settings/watchedfile.h"

#include <QList>
#include <QObject>
#include <QPair>
#include <QString>

#include <optional>

namespace quadrobot {
class PluginCatalog;
}

namespace quadrobot::settings {

/// A problem tied to one field of the form, so the page can show it next to that field.
/// Field keys (docs/settings.md): "style.fontSize", "logging.level", "screens.start",
/// "screen:2.questions", "handler:0.id", "handler:1.param:interval", "fuser.plugin",
/// "document" (the file as a whole).
struct FieldError {
    QString field;
    QString message;  ///< "file:line:column: ..." when the problem has a position
    bool warning = false;
};

/// One handler instance as the Devices page shows it.
struct HandlerEntry {
    QString plugin;
    QString id;
    bool enabled = true;
    QList<QPair<QString, QString>> params; ///< configured values, in file order
};

/// The main configuration file being edited (thesis 3.2 use case 10, issue 7).
///
/// Edits go straight into the XmlDocument tree so that everything Settings does not know —
/// unknown elements and attributes, comments, attribute order — is written back unchanged.
/// Validation serialises the tree and runs the app's own validateAppConfig() on it, plus the
/// plugin metadata's parameter checks, and maps every problem back to a field key. Saving
/// refuses invalid files and files changed on disk since they were read.
class ConfigModel : public QObject {
    Q_OBJECT
public:
    using SaveResult = settings::SaveResult;

    /// \a catalog (may be null) supplies the parameter metadata for validation.
    explicit ConfigModel(const PluginCatalog *catalog = nullptr, QObject *parent = nullptr);

    /// Reads \a path. On an XML syntax error returns false and sets *error (file:line:col);
    /// the previous document is kept. A file that parses but does not validate is loaded,
    /// so that the therapist can repair it here.
    bool load(const QString &path, ConfigError *error);
    /// Starts a new file at \a path from \a document (nothing is written until save()).
    void create(const QString &path, XmlDocument document);
    bool isLoaded() const { return m_doc.root != nullptr; }
    QString path() const { return m_file.path(); }
    QString baseDir() const;
    bool isModified() const { return m_modified; }
    const XmlDocument &document() const { return m_doc; }
    QByteArray serialize() const { return m_doc.serialize(); }

    // Devices (thesis 3.5.8: several instances of one plugin, each with its own id).
    int handlerCount() const;
    HandlerEntry handler(int index) const;
    /// Appends an instance of \a plugin with a unique id derived from its name; returns its
    /// index.
    int addHandler(const QString &plugin);
    void removeHandler(int index);
    /// Moves handler \a from to position \a to (both in handler order); false if out of range.
    bool moveHandler(int from, int to);
    void setHandlerEnabled(int index, bool enabled);
    void setHandlerId(int index, const QString &id);
    /// Sets <param name=... value=...>; keeps the element (and its comments) if it exists.
    void setHandlerParam(int index, const QString &name, const QString &value);
    /// Removes the parameter, so the plugin's default applies.
    void unsetHandlerParam(int index, const QString &name);

    QString fuserPlugin() const;
    void setFuserPlugin(const QString &plugin);
    QString textHandlerPlugin() const; ///< empty: none
    /// Empty removes the <textHandler> element.
    void setTextHandlerPlugin(const QString &plugin);

    // Sections with plain attributes: "style", "logging", "screens" (start), "root".
    QString attribute(const QString &section, const QString &key) const;
    bool hasAttribute(const QString &section, const QString &key) const;
    /// Empty \a value removes the attribute, so the app's default applies.
    void setAttribute(const QString &section, const QString &key, const QString &value);

    // Screens: every attribute is editable, including ones of screen types this program
    // does not know (other parts add types and attributes).
    int screenCount() const;
    QList<QPair<QString, QString>> screenAttributes(int index) const;
    QString screenAttribute(int index, const QString &key) const;
    void setScreenAttribute(int index, const QString &key, const QString &value);
    void removeScreenAttribute(int index, const QString &key);
    int addScreen(const QString &id, const QString &type);
    void removeScreen(int index);
    bool moveScreen(int from, int to);
    QStringList screenIds() const;

    /// Runs the app's validation on the current tree and the plugin parameter checks.
    QList<FieldError> validate() const;
    /// The last validate() result for fields starting with \a prefix.
    static QList<FieldError> forField(const QList<FieldError> &all, const QString &prefix);
    /// The typed configuration of the current (unsaved) tree, if it is valid.
    std::optional<AppConfig> appConfig() const;

    /// True when the file on disk is not what was loaded or last saved.
    bool changedOnDisk() const { return m_file.changedOnDisk(); }
    /// Validates, checks for a change on disk, then writes atomically with a .bak.
    /// \a message says why it did not save.
    SaveResult save(QString *message);
    /// Writes even though the file changed on disk (the user chose "keep mine"); still
    /// refuses an invalid file.
    SaveResult saveOverwriting(QString *message);
    /// Drops the edits and reads the file again.
    bool reload(ConfigError *error);
    /// The file's state on disk when read or last saved (WatchedFile::baseData is the base
    /// of a merge).
    const WatchedFile &file() const { return m_file; }
    /// Takes \a merged (XmlMerge of the edits with \a diskData, the version now on disk) as
    /// the edited tree; it stays unsaved, and saving validates it like any edit.
    void acceptMerge(XmlDocument merged, const QByteArray &diskData);

signals:
    /// Any edit (or load); pages refresh and re-validate.
    void changed();

private:
    XmlNode *handlersNode() const;
    XmlNode *handlerNode(int index) const;
    XmlNode *screensNode() const;
    XmlNode *screenNode(int index) const;
    XmlNode *sectionNode(const QString &section, bool create);
    const XmlNode *sectionNode(const QString &section) const;
    void touch();
    SaveResult saveImpl(bool overwrite, QString *message);

    const PluginCatalog *m_catalog;
    XmlDocument m_doc;
    WatchedFile m_file;
    bool m_modified = false;
};

/// Element children of \a parent that are elements named \a name, moved so that the one at
/// \a from ends up at \a to (comments stay where they are).
bool moveElement(XmlNode *parent, const QString &name, int from, int to);
/// Structural equality ignoring source positions: names, attributes in order, text,
/// comments, children. Used by the round-trip tests and to detect real edits.
bool sameTree(const XmlNode &a, const XmlNode &b);
bool sameDocument(const XmlDocument &a, const XmlDocument &b);

} // namespace quadrobot::settings
