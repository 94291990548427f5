// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/core/handlerparams.h"

#include "quadrobot/core/config.h"
#include "quadrobot/core/xmltree.h"

#include <QCoreApplication>
#include <QFileInfo>

namespace quadrobot {

namespace {
QString tr(const char *text) {
    return QCoreApplication::translate("Configuration", text);
}
} // namespace

XmlNode *findHandlerElement(const XmlDocument &doc, const QString &plugin, const QString &id) {
    XmlNode *handlers = doc.root ? doc.root->firstElement(QStringLiteral("handlers")) : nullptr;
    if (!handlers)
        return nullptr;
    for (XmlNode *h : handlers->elements(QStringLiteral("handler"))) {
        const QString hPlugin = h->attribute(QStringLiteral("plugin"));
        if (!plugin.isEmpty() && hPlugin != plugin)
            continue;
        // A handler without an id is known by its plugin's name, as the app loads it.
        if (id.isEmpty() || h->attribute(QStringLiteral("id"), hPlugin).trimmed() == id)
            return h;
    }
    return nullptr;
}

QVariantMap handlerParameterValues(const XmlNode &handler) {
    QVariantMap values;
    for (const XmlNode *p : handler.elements(QStringLiteral("param")))
        values.insert(p->attribute(QStringLiteral("name")),
                      p->hasAttribute(QStringLiteral("value")) ? p->attribute(QStringLiteral("value"))
                                                               : p->innerText());
    return values;
}

void applyHandlerParameters(XmlNode &handler, const QVariantMap &parameters) {
    for (auto it = parameters.cbegin(); it != parameters.cend(); ++it) {
        const QString value = it.value().toString();
        XmlNode *param = nullptr;
        for (XmlNode *p : handler.elements(QStringLiteral("param"))) {
            if (p->attribute(QStringLiteral("name")) == it.key())
                param = p;
        }
        if (!param) {
            param = handler.appendElement(QStringLiteral("param"));
            param->setAttribute(QStringLiteral("name"), it.key());
            param->setAttribute(QStringLiteral("value"), value);
            continue;
        }
        if (param->hasAttribute(QStringLiteral("value")) || param->innerText().isEmpty()) {
            param->setAttribute(QStringLiteral("value"), value);
            continue;
        }
        // <param name="x">1</param>: the text form stays.
        bool replaced = false;
        for (auto &c : param->children) {
            if (c->kind == XmlNode::Kind::Text && !replaced) {
                c->text = value;
                replaced = true;
            } else if (c->kind == XmlNode::Kind::Text) {
                c->text.clear();
            }
        }
    }
}

bool saveCheckedConfig(const XmlDocument &doc, const QString &configPath, QString *error) {
    const auto fail = [error](const QString &why) {
        if (error)
            *error = why;
        return false;
    };
    const QByteArray data = doc.serialize();
    // Checked as the app will read it: a value the app refuses is never written.
    ConfigError parseError;
    auto reparsed = XmlDocument::parse(data, configPath, &parseError);
    if (!reparsed)
        return fail(parseError.toString());
    const ConfigLoadResult check = validateAppConfig(std::move(*reparsed), configPath);
    if (!check.config)
        return fail(check.errors.isEmpty() ? tr("the changed configuration is not valid")
                                           : check.errors.first().toString());
    QString writeError;
    if (!writeFileAtomically(configPath, data, true, &writeError))
        return fail(writeError);
    return true;
}

bool setHandlerParameters(const QString &configPath, const QString &handlerId,
                          const QVariantMap &parameters, QString *error) {
    const auto fail = [error](const QString &why) {
        if (error)
            *error = why;
        return false;
    };
    if (configPath.isEmpty())
        return fail(tr("the app runs without a configuration file (built-in safe settings); "
                       "nothing can be saved"));
    ConfigError xmlError;
    auto doc = XmlDocument::load(configPath, &xmlError);
    if (!doc)
        return fail(xmlError.toString());
    XmlNode *handler = findHandlerElement(*doc, {}, handlerId);
    if (!handler)
        return fail(tr("%1: there is no handler with id \"%2\"")
                        .arg(QFileInfo(configPath).fileName(), handlerId));
    applyHandlerParameters(*handler, parameters);
    return saveCheckedConfig(*doc, configPath, error);
}

} // namespace quadrobot
