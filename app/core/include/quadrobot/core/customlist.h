// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "quadrobot/core/itemselector.h"

namespace quadrobot {

/// Thesis 3.5.15 (fig. 3.6): items placed anywhere over a background image, e.g. the regions
/// of a body map. Item position and size are fractions (0..1) of the background image:
///   <list title="Where does it hurt?" background="../images/bodymap.svg">
///     <item name="Head" x="0.42" y="0.02" width="0.16" height="0.12"/>
/// Navigation, sub-lists and next screens work as in ItemSelector.
class CustomListScreen : public ItemSelectorScreen {
    Q_OBJECT
    Q_PROPERTY(QString background READ background CONSTANT)
public:
    CustomListScreen(const ScreenConfig &config, ItemList list, QObject *parent = nullptr);

    /// file:// URL of the background image, or empty.
    QString background() const { return m_background; }
    QUrl viewSource() const override;
    /// Every region is its own scan row would be too slow; rows are bands of 4 items.
    QList<int> scanRowStarts() const override;

    /// Checks that every item has x, y, width, height within 0..1; one message per problem
    /// with file:line:column.
    static QStringList validate(const ItemList &list);

private:
    QString m_background;
};

} // namespace quadrobot
