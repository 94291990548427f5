// SPDX-License-Identifier: GPL-3.0-or-later
#include "quadrobot/core/screen.h"

#include "quadrobot/plugin/eventlog.h"

#include <QJsonObject>

#include <algorithm>
#include <map>

namespace quadrobot {

Screen::Screen(const ScreenConfig &config, QObject *parent) : QObject(parent), m_config(config) {}
Screen::~Screen() = default;

QJsonObject Screen::eventContext() const { return {}; }

void Screen::setCurrentIndex(int index) {
    const int n = count();
    if (n <= 0)
        return;
    index = std::clamp(index, 0, n - 1);
    if (index == m_current)
        return;
    m_current = index;
    QJsonObject f = eventContext();
    f.insert(QStringLiteral("screen"), screenId());
    f.insert(QStringLiteral("index"), index);
    f.insert(QStringLiteral("item"), itemName(index));
    EventLog::record(QStringLiteral("item_current"), f);
    emit currentIndexChanged();
}

void Screen::resetCurrent(int index) {
    m_current = index;
    emit currentIndexChanged();
}

void Screen::moveForward() {
    const int n = count();
    if (n > 0)
        setCurrentIndex((m_current + 1) % n);
}

void Screen::moveBackward() {
    const int n = count();
    if (n > 0)
        setCurrentIndex((m_current - 1 + n) % n);
}

void Screen::selectCurrent() {
    if (count() <= 0)
        return;
    const int index = m_current;
    const QString name = itemName(index);
    QJsonObject f = eventContext();
    f.insert(QStringLiteral("screen"), screenId());
    f.insert(QStringLiteral("index"), index);
    f.insert(QStringLiteral("item"), name);
    EventLog::record(QStringLiteral("item_selected"), f);
    emit itemSelected(index, name);
    activate(index);
}

void Screen::cursorCoordinates(QPointF point) { emit cursorMoved(point); }

namespace {
std::map<QString, ScreenRegistry::Factory> &factories() {
    static std::map<QString, ScreenRegistry::Factory> f;
    return f;
}
} // namespace

bool ScreenRegistry::registerType(const QString &type, Factory factory) {
    factories()[type] = std::move(factory);
    return true;
}

QStringList ScreenRegistry::types() {
    QStringList t;
    for (const auto &[name, f] : factories())
        t.append(name);
    return t;
}

std::unique_ptr<Screen> ScreenRegistry::create(const ScreenConfig &config, const AppConfig &app,
                                               QString *error) {
    auto it = factories().find(config.type);
    if (it == factories().end()) {
        *error = QStringLiteral("%1: screen \"%2\" has the unknown type \"%3\" (known: %4)")
                     .arg(config.where.toString(), config.id, config.type,
                          types().join(QStringLiteral(", ")));
        return nullptr;
    }
    return it->second(config, app, error);
}

} // namespace quadrobot
