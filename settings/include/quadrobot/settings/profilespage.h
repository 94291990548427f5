// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/settings/profilestore.h"

#include <QWidget>

class QLabel;
class QLineEdit;
class QListWidget;

namespace quadrobot::settings {

class FieldMessage;

/// Profiles: one configuration folder per patient. Create one from the shipped
/// configuration, copy one, switch to one (the app starts with the current profile), export
/// one as a single file and import it on another computer.
class ProfilesPage : public QWidget {
    Q_OBJECT
public:
    ProfilesPage(ProfileStore *store, QString templateDir, QWidget *parent = nullptr);

    void refresh();
    QString selected() const;
    void select(const QString &name);
    /// The actions behind the buttons, with the file chosen by the caller (tests, dialogs).
    bool createProfile(const QString &name);
    bool copyProfile(const QString &to);
    bool switchTo(const QString &name);
    bool exportTo(const QString &bundlePath);
    QString importFrom(const QString &bundlePath, const QString &name = {});
    QString lastMessage() const;

signals:
    /// The user switched to this profile: edit its configuration file.
    void profileChosen(const QString &configPath);

private:
    void report(bool ok, const QString &message);

    ProfileStore *m_store;
    QString m_templateDir;
    QListWidget *m_list = nullptr;
    QLineEdit *m_name = nullptr;
    QLabel *m_where = nullptr;
    FieldMessage *m_message = nullptr;
    QString m_lastMessage;
};

} // namespace quadrobot::settings
