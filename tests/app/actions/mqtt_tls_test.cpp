// SPDX-License-Identifier: GPL-3.0-or-later
// MQTT actions over TLS against a real Mosquitto broker started by the test on loopback, with
// certificates made at test time by the openssl command-line tool (Debian `openssl`): a test
// CA, a server certificate for 127.0.0.1 and one for another host name, and a second CA the
// broker's certificates do not come from. Every connection logs in with username/password.
#include "quadrobot/actions/actionrunner.h"
#include "quadrobot/actions/mqttclient.h"

#include "broker.h"

#include <QProcess>

#include <gtest/gtest.h>

#include <optional>

using namespace quadrobot;
using namespace quadrobot::actions;
using namespace testing_env;

namespace {

/// Runs one openssl command in \a dir; false (and the output in *log) when it fails.
bool openssl(const QString &dir, const QStringList &args, QString *log) {
    QProcess p;
    p.setWorkingDirectory(dir);
    p.setProcessChannelMode(QProcess::MergedChannels);
    p.start(QStringLiteral("openssl"), args);
    if (!p.waitForFinished(20000) || p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0) {
        *log += QStringLiteral("openssl %1: %2\n").arg(args.join(' '), QString::fromUtf8(p.readAll()));
        return false;
    }
    return true;
}

/// ca.pem (+ ca.key), other-ca.pem, and server certificates good.pem (SAN IP:127.0.0.1,
/// DNS:localhost) and wrong.pem (SAN DNS:broker.invalid), both signed by ca.pem. P-256 keys:
/// made in milliseconds, unlike RSA.
class TestCertificates {
public:
    bool make(QString *log) {
        const QString d = m_dir.path();
        const QStringList ec{"-newkey", "ec", "-pkeyopt", "ec_paramgen_curve:prime256v1", "-nodes"};
        auto selfSigned = [&](const QString &name, const QString &cn) {
            return openssl(d, QStringList{"req", "-x509"} + ec +
                                  QStringList{"-keyout", name + ".key", "-out", name + ".pem",
                                              "-days", "2", "-subj", "/CN=" + cn},
                           log);
        };
        auto server = [&](const QString &name, const QString &san) {
            QFile ext(m_dir.filePath(name + ".ext"));
            if (!ext.open(QIODevice::WriteOnly))
                return false;
            ext.write("subjectAltName=" + san.toUtf8() + "\n");
            ext.close();
            return openssl(d, QStringList{"req"} + ec +
                                  QStringList{"-keyout", name + ".key", "-out", name + ".csr",
                                              "-subj", "/CN=" + name},
                           log) &&
                   openssl(d, {"x509", "-req", "-in", name + ".csr", "-CA", "ca.pem", "-CAkey",
                               "ca.key", "-CAcreateserial", "-out", name + ".pem", "-days", "2",
                               "-extfile", name + ".ext"},
                           log);
        };
        if (!selfSigned("ca", "Quadrobot test CA") || !selfSigned("other-ca", "Some other CA") ||
            !server("good", "IP:127.0.0.1,DNS:localhost") || !server("wrong", "DNS:broker.invalid"))
            return false;
        // mosquitto started as root reads its files after dropping to its own user.
        QFile::setPermissions(d, QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner |
                                     QFile::ReadOther | QFile::ExeOther);
        for (const QString &f : QDir(d).entryList(QDir::Files))
            QFile::setPermissions(m_dir.filePath(f), QFile::ReadOwner | QFile::WriteOwner |
                                                         QFile::ReadOther);
        return true;
    }
    QString path(const QString &file) const { return m_dir.filePath(file); }

private:
    QTemporaryDir m_dir;
};

Action alert(int timeoutMs) {
    Action a;
    a.type = Action::Type::Mqtt;
    a.topic = QStringLiteral("quadrobot/alert");
    a.payload = QStringLiteral(R"({"alert":"attention","item":"{item}"})");
    a.qos = 1;
    a.timeoutMs = timeoutMs;
    return a;
}

class MqttTls : public ::testing::Test {
protected:
    void SetUp() override {
        ensureApp();
        if (MosquittoBroker::program().isEmpty())
            GTEST_SKIP() << "mosquitto is not installed (Debian package mosquitto)";
        if (QStandardPaths::findExecutable(QStringLiteral("openssl")).isEmpty())
            GTEST_SKIP() << "openssl is not installed (Debian package openssl)";
        QString log;
        ASSERT_TRUE(m_certs.make(&log)) << log.toStdString();
        QProcess passwd;
        passwd.start(QStringLiteral("mosquitto_passwd"),
                     {"-c", "-b", m_certs.path("passwords"), "bed3", "s3cret"});
        if (!passwd.waitForFinished(5000) || passwd.exitCode() != 0)
            GTEST_SKIP() << "mosquitto_passwd is not available";
        QFile::setPermissions(m_certs.path("passwords"),
                              QFile::ReadOwner | QFile::WriteOwner | QFile::ReadOther);
        // Two TLS listeners: the first with the right certificate for 127.0.0.1, the second
        // with a certificate for another host name. Both need a login.
        m_wrongNamePort = freeLoopbackPort();
        const QString tls = QStringLiteral("cafile %1\ncertfile %2\nkeyfile %3\n");
        m_broker = std::make_unique<MosquittoBroker>(
            0, QStringLiteral("allow_anonymous false\npassword_file %1\n").arg(m_certs.path("passwords")) +
                   tls.arg(m_certs.path("ca.pem"), m_certs.path("good.pem"), m_certs.path("good.key")) +
                   QStringLiteral("listener %1 127.0.0.1\n").arg(m_wrongNamePort) +
                   tls.arg(m_certs.path("ca.pem"), m_certs.path("wrong.pem"), m_certs.path("wrong.key")));
        ASSERT_TRUE(m_broker->start()) << m_broker->output().toStdString();
    }

    ActionSettings settings(int port, const QString &ca) const {
        ActionSettings s;
        s.mqtt.host = QStringLiteral("127.0.0.1");
        s.mqtt.port = port;
        s.mqtt.clientId = QStringLiteral("quadrobot-tls-%1").arg(port);
        s.mqtt.tls = true;
        s.mqtt.caFile = ca;
        s.mqtt.username = QStringLiteral("bed3");
        s.mqtt.password = QStringLiteral("s3cret");
        return s;
    }

    std::optional<ActionResult> publish(const ActionSettings &s, int timeoutMs) {
        ActionRunner runner(s);
        std::optional<ActionResult> result;
        QObject::connect(&runner, &ActionRunner::finished, [&](const ActionResult &r) { result = r; });
        runner.run(alert(timeoutMs), {QStringLiteral("Call nurse"), {}, QStringLiteral("main")});
        waitFor([&] { return result.has_value(); }, timeoutMs + 5000);
        return result;
    }

    TestCertificates m_certs;
    std::unique_ptr<MosquittoBroker> m_broker;
    int m_wrongNamePort = 0;
};

/// A subscriber over TLS with the test CA and the login, collecting what arrives.
struct TlsSubscriber {
    mosquitto *mosq = nullptr;
    std::mutex mutex;
    std::vector<QByteArray> payloads;
    std::atomic<bool> subscribed{false};
    TlsSubscriber(int port, const QString &ca) {
        mosquitto_lib_init();
        mosq = mosquitto_new(nullptr, true, this);
        mosquitto_username_pw_set(mosq, "bed3", "s3cret");
        mosquitto_tls_set(mosq, ca.toLocal8Bit().constData(), nullptr, nullptr, nullptr, nullptr);
        mosquitto_connect_callback_set(mosq, [](mosquitto *m, void *, int rc) {
            if (rc == 0)
                mosquitto_subscribe(m, nullptr, "quadrobot/#", 1);
        });
        mosquitto_subscribe_callback_set(mosq, [](mosquitto *, void *obj, int, int, const int *) {
            static_cast<TlsSubscriber *>(obj)->subscribed = true;
        });
        mosquitto_message_callback_set(mosq, [](mosquitto *, void *obj, const mosquitto_message *m) {
            auto *self = static_cast<TlsSubscriber *>(obj);
            std::lock_guard lock(self->mutex);
            self->payloads.emplace_back(static_cast<const char *>(m->payload), m->payloadlen);
        });
        mosquitto_connect(mosq, "127.0.0.1", port, 30);
        mosquitto_loop_start(mosq);
    }
    ~TlsSubscriber() {
        mosquitto_disconnect(mosq);
        mosquitto_loop_stop(mosq, true);
        mosquitto_destroy(mosq);
    }
    std::vector<QByteArray> received() {
        std::lock_guard lock(mutex);
        return payloads;
    }
};

} // namespace

TEST_F(MqttTls, PublishesWithTheRightCaAndLogin) {
    TlsSubscriber sub(m_broker->port(), m_certs.path("ca.pem"));
    ASSERT_TRUE(waitFor([&] { return sub.subscribed.load(); }, 5000)) << "the test's own TLS subscriber";
    const auto r = publish(settings(m_broker->port(), m_certs.path("ca.pem")), 5000);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, ActionResult::Status::Ok) << r->message.toStdString();
    ASSERT_TRUE(waitFor([&] { return !sub.received().empty(); }, 5000));
    EXPECT_EQ(sub.received()[0], R"({"alert":"attention","item":"Call nurse"})");
}

TEST_F(MqttTls, AWrongCaFailsAndSaysTheCertificateWasNotTrusted) {
    const auto r = publish(settings(m_broker->port(), m_certs.path("other-ca.pem")), 1500);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, ActionResult::Status::TimedOut);
    EXPECT_EQ(r->message, QStringLiteral("MQTT broker 127.0.0.1:%1 not connected (TLS: certificate "
                                         "verify failed); still retrying")
                              .arg(m_broker->port()))
        << r->message.toStdString();
}

TEST_F(MqttTls, AWrongHostNameFailsUnlessInsecureIsAsked) {
    ActionSettings s = settings(m_wrongNamePort, m_certs.path("ca.pem"));
    auto r = publish(s, 1500);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, ActionResult::Status::TimedOut);
    EXPECT_TRUE(r->message.contains("TLS: host name verification failed")) << r->message.toStdString();

    // insecure="true" (test brokers only): the same certificate is accepted.
    s.mqtt.insecure = true;
    r = publish(s, 5000);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, ActionResult::Status::Ok) << r->message.toStdString();
}

TEST_F(MqttTls, AWrongPasswordOverTlsIsRefused) {
    ActionSettings s = settings(m_broker->port(), m_certs.path("ca.pem"));
    s.mqtt.password = QStringLiteral("wrong");
    const auto r = publish(s, 1500);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, ActionResult::Status::TimedOut);
    EXPECT_TRUE(r->message.contains("not authorised")) << r->message.toStdString();
}

TEST_F(MqttTls, AMissingCaFileIsAClearFailure) {
    const auto r = publish(settings(m_broker->port(), m_certs.path("missing.pem")), 1500);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, ActionResult::Status::Failed);
    EXPECT_EQ(r->message, "MQTT TLS: the file " + m_certs.path("missing.pem") + " does not exist");
}
