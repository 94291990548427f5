// SPDX-License-Identifier: GPL-3.0-or-later
#include "hidtransport.h"

namespace quadrobot::sippuff {

QString HidDeviceInfo::describe() const {
    return QStringLiteral("0x%1:0x%2 %3 %4 (usage page 0x%5, usage 0x%6, %7)")
        .arg(vendorId, 4, 16, QLatin1Char('0'))
        .arg(productId, 4, 16, QLatin1Char('0'))
        .arg(manufacturer, product)
        .arg(usagePage, 0, 16)
        .arg(usage, 0, 16)
        .arg(path);
}

bool HidDeviceMatch::matches(const HidDeviceInfo &info) const {
    if (isEmpty())
        return false;
    if (!path.isEmpty())
        return info.path == path;
    return (!vendorId || info.vendorId == vendorId) &&
           (!productId || info.productId == productId) &&
           (!usagePage || info.usagePage == usagePage) &&
           (serial.isEmpty() || info.serial == serial);
}

QString HidDeviceMatch::describe() const {
    if (!path.isEmpty())
        return path;
    QString s = QStringLiteral("0x%1:0x%2")
                    .arg(vendorId, 4, 16, QLatin1Char('0'))
                    .arg(productId, 4, 16, QLatin1Char('0'));
    if (usagePage)
        s += QStringLiteral(" usage page 0x%1").arg(usagePage, 0, 16);
    if (!serial.isEmpty())
        s += QStringLiteral(" serial %1").arg(serial);
    return s;
}

} // namespace quadrobot::sippuff
