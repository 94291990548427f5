// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>
#include <QString>

#include <cstdint>
#include <memory>
#include <vector>

namespace quadrobot::sippuff {

/// One HID interface as enumerated (hidapi's hid_device_info).
struct HidDeviceInfo {
    QString path; ///< /dev/hidrawN with the hidraw backend
    std::uint16_t vendorId = 0;
    std::uint16_t productId = 0;
    QString serial;
    QString manufacturer;
    QString product;
    std::uint16_t usagePage = 0;
    std::uint16_t usage = 0;
    int interfaceNumber = -1;

    /// "0x04d8:0xf745 Origin Instruments Breeze (usage page 0x1, /dev/hidraw3)"
    QString describe() const;
};

/// Which device to open. Zero / empty fields match anything; a path overrides the rest.
struct HidDeviceMatch {
    std::uint16_t vendorId = 0;
    std::uint16_t productId = 0;
    std::uint16_t usagePage = 0;
    QString serial;
    QString path;

    /// A match that names no device at all (no ids, no path) matches nothing: opening the
    /// first mouse found would turn the caregiver's mouse clicks into sips and puffs.
    bool isEmpty() const { return !vendorId && !productId && path.isEmpty(); }
    bool matches(const HidDeviceInfo &info) const;
    QString describe() const;
};

/// An open HID device. read() blocks at most timeoutMs.
class IHidConnection {
public:
    virtual ~IHidConnection() = default;
    /// Reads one input report into *report. Returns 1 for a report, 0 on timeout, -1 when
    /// the device is gone (the connection is then useless).
    virtual int read(QByteArray *report, int timeoutMs) = 0;
};

/// The seam between the plugin and hidapi: tests implement it with recorded reports.
class IHidBackend {
public:
    virtual ~IHidBackend() = default;
    virtual std::vector<HidDeviceInfo> enumerate() = 0;
    virtual std::unique_ptr<IHidConnection> open(const HidDeviceInfo &device, QString *error) = 0;
};

/// The real backend: hidapi with its hidraw implementation.
std::unique_ptr<IHidBackend> createHidapiBackend();

} // namespace quadrobot::sippuff
