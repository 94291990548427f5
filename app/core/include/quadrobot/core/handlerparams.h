// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/core/xmltree.h"

#include <QString>
#include <QVariantMap>

namespace quadrobot {

/// The <handler> element of a configuration tree that the app knows as \a id (its id
/// attribute, or its plugin's name when it has none); with an empty \a id, the first handler
/// of \a plugin; with both given, the handler must be of that plugin. nullptr if none is.
XmlNode *findHandlerElement(const XmlDocument &doc, const QString &plugin, const QString &id);

/// The <param> values of one <handler> element, in either form the app reads
/// (<param name="x" value="1"/> or <param name="x">1</param>).
QVariantMap handlerParameterValues(const XmlNode &handler);

/// Changes each named <param> of a <handler> element in the form it has (value="…" or element
/// text), or adds it as value="…"; every other child, comment and attribute stays.
void applyHandlerParameters(XmlNode &handler, const QVariantMap &parameters);

/// Writes an edited configuration tree to \a configPath only if the app would load it
/// (parsed again and checked by validateAppConfig), atomically (QSaveFile) with the previous
/// file kept as "<file>.bak". On a problem nothing is written and *error says why, with
/// file:line:column where there is one.
bool saveCheckedConfig(const XmlDocument &doc, const QString &configPath, QString *error);

/// Writes parameters of one handler instance into a configuration file (a device's set-up
/// screen saving its calibration): the file is read as a lossless tree (comments, unknown
/// elements and attribute order stay), the handler with that id gets applyHandlerParameters()
/// and the result is saved with saveCheckedConfig().
bool setHandlerParameters(const QString &configPath, const QString &handlerId,
                          const QVariantMap &parameters, QString *error);

} // namespace quadrobot
