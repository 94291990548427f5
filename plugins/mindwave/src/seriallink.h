// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QByteArray>
#include <QObject>
#include <QString>

class QSerialPort;

namespace quadrobot::mindwave {

/// The thin serial transport: a QSerialPort (8N1, no flow control) that hands every chunk
/// of received bytes to bytesReceived() and reports a broken port once with failed().
/// Asynchronous: nothing here blocks the thread it lives in.
class SerialLink : public QObject {
    Q_OBJECT
public:
    explicit SerialLink(QObject *parent = nullptr);
    ~SerialLink() override;

    /// Opens \a portName ("/dev/ttyUSB0", "/dev/rfcomm0", a pty path) at \a baud bits/s.
    /// Returns false and sets *error when the port cannot be opened.
    bool open(const QString &portName, int baud, QString *error);
    void close();
    bool isOpen() const;
    /// Queues \a bytes for sending; returns false if the port is not open.
    bool write(const QByteArray &bytes);

signals:
    void bytesReceived(const QByteArray &bytes);
    /// The port broke (device unplugged, pty closed); the link is closed when this fires.
    void failed(const QString &reason);

private:
    void onReadyRead();
    QSerialPort *m_port = nullptr;
};

} // namespace quadrobot::mindwave
