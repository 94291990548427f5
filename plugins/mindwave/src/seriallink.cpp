// SPDX-License-Identifier: GPL-3.0-or-later
#include "seriallink.h"

#include <QSerialPort>

namespace quadrobot::mindwave {

SerialLink::SerialLink(QObject *parent)
    : QObject(parent)
    , m_port(new QSerialPort(this)) {
    connect(m_port, &QSerialPort::readyRead, this, &SerialLink::onReadyRead);
    connect(m_port, &QSerialPort::errorOccurred, this, [this](QSerialPort::SerialPortError e) {
        // Timeouts are not failures here (we never wait); everything else on an open port
        // means the device went away: a USB dongle unplugged returns ResourceError.
        if (e == QSerialPort::NoError || e == QSerialPort::TimeoutError || !m_port->isOpen())
            return;
        const QString reason = m_port->errorString();
        m_port->clearError();
        m_port->close();
        emit failed(reason);
    });
}

SerialLink::~SerialLink() = default;

bool SerialLink::open(const QString &portName, int baud, QString *error) {
    if (m_port->isOpen())
        m_port->close();
    m_port->setPortName(portName);
    m_port->setBaudRate(baud);
    m_port->setDataBits(QSerialPort::Data8);
    m_port->setParity(QSerialPort::NoParity);
    m_port->setStopBits(QSerialPort::OneStop);
    m_port->setFlowControl(QSerialPort::NoFlowControl);
    if (!m_port->open(QIODevice::ReadWrite)) {
        if (error)
            *error = m_port->errorString();
        m_port->clearError();
        return false;
    }
    return true;
}

void SerialLink::close() {
    if (m_port->isOpen())
        m_port->close();
}

bool SerialLink::isOpen() const {
    return m_port->isOpen();
}

bool SerialLink::write(const QByteArray &bytes) {
    if (!m_port->isOpen())
        return false;
    return m_port->write(bytes) == bytes.size();
}

void SerialLink::onReadyRead() {
    const QByteArray bytes = m_port->readAll();
    if (!bytes.isEmpty())
        emit bytesReceived(bytes);
}

} // namespace quadrobot::mindwave
