// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "hidtransport.h"

#include <QByteArray>
#include <QFile>
#include <QString>
#include <QStringList>
#include <QThread>

#include <atomic>
#include <mutex>
#include <utility>
#include <vector>

namespace quadrobot::testing {

/// One recorded report and the time since the previous one.
struct TimedReport {
    int delayMs;
    QByteArray bytes;
};

/// Reads a report sequence file (tests/plugins/sippuff/reports/README.md).
inline std::vector<TimedReport> loadReports(const QString &name) {
    QFile f(QStringLiteral(QUADROBOT_SOURCE_DIR "/tests/plugins/sippuff/reports/") + name);
    std::vector<TimedReport> out;
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text))
        return out;
    while (!f.atEnd()) {
        const QString line = QString::fromUtf8(f.readLine()).trimmed();
        if (line.isEmpty() || line.startsWith(QLatin1Char('#')))
            continue;
        QStringList parts = line.split(QLatin1Char(' '), Qt::SkipEmptyParts);
        TimedReport r{parts.takeFirst().toInt(), {}};
        for (const auto &p : parts)
            r.bytes.append(char(p.toUInt(nullptr, 16)));
        out.push_back(r);
    }
    return out;
}

/// A fake hidapi: a device list that can be changed while the reader runs, and connections
/// that play recorded reports with their timing, on the reader's thread, exactly where
/// hid_read_timeout() would return them.
class FakeHidBackend : public sippuff::IHidBackend {
public:
    struct Shared {
        std::mutex mutex;
        std::vector<sippuff::HidDeviceInfo> devices;
        std::vector<TimedReport> pending; ///< reports the open device will deliver
        std::atomic<bool> unplugged{false};
        std::atomic<int> opens{0};
        std::atomic<int> delivered{0};
    };

    explicit FakeHidBackend(std::shared_ptr<Shared> shared)
        : m_shared(std::move(shared)) {}

    std::vector<sippuff::HidDeviceInfo> enumerate() override {
        std::lock_guard lock(m_shared->mutex);
        return m_shared->unplugged ? std::vector<sippuff::HidDeviceInfo>{} : m_shared->devices;
    }

    std::unique_ptr<sippuff::IHidConnection> open(const sippuff::HidDeviceInfo &,
                                                  QString *) override {
        ++m_shared->opens;
        return std::make_unique<Connection>(m_shared);
    }

    static sippuff::HidDeviceInfo breeze() {
        sippuff::HidDeviceInfo d;
        d.path = QStringLiteral("/dev/hidraw7");
        d.vendorId = 0x1234;
        d.productId = 0x0b12;
        d.manufacturer = QStringLiteral("Origin Instruments");
        d.product = QStringLiteral("Sip/Puff Breeze");
        d.usagePage = 0x1;
        d.usage = 0x2;
        return d;
    }
    static sippuff::HidDeviceInfo keyboard() {
        sippuff::HidDeviceInfo d;
        d.path = QStringLiteral("/dev/hidraw0");
        d.vendorId = 0x046d;
        d.productId = 0xc31c;
        d.manufacturer = QStringLiteral("Logitech");
        d.product = QStringLiteral("USB Keyboard");
        d.usagePage = 0x1;
        d.usage = 0x6;
        return d;
    }

private:
    class Connection : public sippuff::IHidConnection {
    public:
        explicit Connection(std::shared_ptr<Shared> s)
            : m_s(std::move(s)) {}
        int read(QByteArray *report, int timeoutMs) override {
            if (m_s->unplugged)
                return -1;
            TimedReport next;
            {
                std::unique_lock lock(m_s->mutex);
                if (m_s->pending.empty()) {
                    lock.unlock();
                    QThread::msleep(static_cast<unsigned long>(std::min(timeoutMs, 10)));
                    return m_s->unplugged ? -1 : 0;
                }
                next = m_s->pending.front();
                m_s->pending.erase(m_s->pending.begin());
            }
            QThread::msleep(static_cast<unsigned long>(next.delayMs));
            *report = next.bytes;
            ++m_s->delivered;
            return 1;
        }

    private:
        std::shared_ptr<Shared> m_s;
    };
    std::shared_ptr<Shared> m_shared;
};

} // namespace quadrobot::testing
