// SPDX-License-Identifier: GPL-3.0-or-later
// GoogleSpeech against a local HTTP server that speaks the documented speech:recognize v1
// JSON (results/alternatives/transcript, and the {"error": {...}} body), including error
// statuses and a server that never answers. Nothing here contacts the internet.
#include "googlespeechhandler.h"
#include "googlespeechparams.h"
#include "speechcorpus.h"

#include "audiofile.h"

#include "../../app/core/qt_test_env.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSignalSpy>
#include <QTcpServer>
#include <QTcpSocket>
#include <QTemporaryDir>
#include <QUrlQuery>

#include <gtest/gtest.h>

using namespace quadrobot;
using namespace quadrobot::speech;
using quadrobot::plugins::GoogleSpeechHandler;

namespace {

/// A minimal HTTP/1.1 server: collects each POST and answers from a script of replies.
class FakeSpeechServer : public QObject {
public:
    struct Reply {
        int status = 200;
        QByteArray body;
        bool silent = false; ///< never answer (timeout case)
    };
    struct Request {
        QString path;
        QUrlQuery query;
        QJsonObject body;
    };
    QList<Reply> replies;
    QList<Request> requests;

    FakeSpeechServer() {
        m_server.listen(QHostAddress::LocalHost);
        connect(&m_server, &QTcpServer::newConnection, this, [this] {
            while (QTcpSocket *s = m_server.nextPendingConnection()) {
                auto *buffer = new QByteArray;
                connect(s, &QTcpSocket::readyRead, this, [this, s, buffer] {
                    buffer->append(s->readAll());
                    handle(s, buffer);
                });
                connect(s, &QTcpSocket::disconnected, s, [s, buffer] {
                    delete buffer;
                    s->deleteLater();
                });
            }
        });
    }
    QString url() const { return QStringLiteral("http://127.0.0.1:%1").arg(m_server.serverPort()); }

    static QByteArray transcript(const QString &text, double confidence = 0.95) {
        const QJsonObject alt{{QStringLiteral("transcript"), text}, {QStringLiteral("confidence"), confidence}};
        const QJsonObject result{{QStringLiteral("alternatives"), QJsonArray{alt}}};
        return QJsonDocument(QJsonObject{{QStringLiteral("results"), QJsonArray{result}}}).toJson();
    }
    static QByteArray error(int code, const QString &status, const QString &message) {
        return QJsonDocument(QJsonObject{{QStringLiteral("error"),
                                          QJsonObject{{QStringLiteral("code"), code},
                                                      {QStringLiteral("status"), status},
                                                      {QStringLiteral("message"), message}}}})
            .toJson();
    }

private:
    void handle(QTcpSocket *s, QByteArray *buffer) {
        const qsizetype headerEnd = buffer->indexOf("\r\n\r\n");
        if (headerEnd < 0)
            return;
        const QByteArray head = buffer->left(headerEnd);
        qsizetype length = 0;
        for (const QByteArray &line : head.split('\n')) {
            if (line.toLower().startsWith("content-length:"))
                length = line.mid(15).trimmed().toLongLong();
        }
        if (buffer->size() < headerEnd + 4 + length)
            return;
        const QByteArray requestLine = head.left(head.indexOf('\r'));
        const QUrl target(QString::fromLatin1(requestLine.split(' ').value(1)));
        requests.append({target.path(), QUrlQuery(target),
                         QJsonDocument::fromJson(buffer->mid(headerEnd + 4, length)).object()});
        buffer->remove(0, headerEnd + 4 + length);
        const Reply r = replies.isEmpty() ? Reply{200, "{}", false} : replies.takeFirst();
        if (r.silent)
            return;
        s->write("HTTP/1.1 " + QByteArray::number(r.status) + " X\r\nContent-Type: application/json\r\n"
                 "Content-Length: " + QByteArray::number(r.body.size()) + "\r\n\r\n" + r.body);
    }

    QTcpServer m_server;
};

class GoogleSpeechTest : public ::testing::Test {
protected:
    void SetUp() override {
        testing_env::ensureApp();
        QString missing;
        if (!corpus::toolsAvailable(&missing))
            GTEST_SKIP() << missing.toStdString() << " is not installed";
    }

    /// Three short utterances ("next", "ok", "thank you"), a second of silence apart.
    QString writeUtterances(QString *error) {
        corpus::Stream st;
        for (const char *w : {"next", "ok", "thank you"}) {
            auto clip = corpus::synthesize(QString::fromLatin1(w), corpus::standardVoices().at(0), error);
            if (!clip)
                return {};
            st.append(*clip, {}, 1000);
        }
        st.append(std::vector<std::int16_t>(kSampleRate, 0), {}, 0);
        const QString path = m_dir.filePath(QStringLiteral("utterances.wav"));
        return writeWavFile(path, st.samples, error) ? path : QString();
    }

    GoogleSpeechHandler::Params params(const QVariantMap &overrides) {
        QVariantMap m{{QStringLiteral("keywords"), QStringLiteral("next=moveForward, ok=selectCurrent")},
                      {QStringLiteral("realtime"), false},
                      {QStringLiteral("timeout"), 1000}};
        for (auto it = overrides.cbegin(); it != overrides.cend(); ++it)
            m.insert(it.key(), it.value());
        QString error;
        auto p = plugins::googleSpeechParams(m, &error);
        EXPECT_TRUE(p) << error.toStdString();
        return p ? *p : GoogleSpeechHandler::Params{};
    }

    QTemporaryDir m_dir;
};

} // namespace

TEST_F(GoogleSpeechTest, SendsEachUtteranceAndMapsTheTranscripts) {
    QString error;
    const QString wav = writeUtterances(&error);
    ASSERT_FALSE(wav.isEmpty()) << error.toStdString();
    FakeSpeechServer server;
    server.replies = {{200, FakeSpeechServer::transcript(QStringLiteral("Next.")), false},
                      {200, FakeSpeechServer::transcript(QStringLiteral("okay OK")), false},
                      {200, FakeSpeechServer::transcript(QStringLiteral("thank you")), false}};
    GoogleSpeechHandler h(params({{QStringLiteral("apiKey"), QStringLiteral("TESTKEY")},
                                  {QStringLiteral("endpoint"), server.url()},
                                  {QStringLiteral("audioFile"), wav}}));
    QSignalSpy forward(&h, &IControlHandler::moveForward);
    QSignalSpy select(&h, &IControlHandler::selectCurrent);
    QSignalSpy done(&h, &GoogleSpeechHandler::streamFinished);
    h.start();
    ASSERT_TRUE(testing_env::waitFor([&] { return done.size() == 1; }, 30000));
    EXPECT_EQ(forward.size(), 1);
    EXPECT_EQ(select.size(), 1); // "okay" is not the keyword "ok"
    EXPECT_EQ(h.health(), DeviceHealth::Connected);
    ASSERT_EQ(server.requests.size(), 3);
    const auto &r = server.requests.first();
    EXPECT_EQ(r.path, QStringLiteral("/v1/speech:recognize"));
    EXPECT_EQ(r.query.queryItemValue(QStringLiteral("key")), QStringLiteral("TESTKEY"));
    const QJsonObject config = r.body.value(QLatin1String("config")).toObject();
    EXPECT_EQ(config.value(QLatin1String("encoding")).toString(), QStringLiteral("LINEAR16"));
    EXPECT_EQ(config.value(QLatin1String("sampleRateHertz")).toInt(), 16000);
    EXPECT_EQ(config.value(QLatin1String("languageCode")).toString(), QStringLiteral("en-US"));
    const QByteArray pcm = QByteArray::fromBase64(
        r.body.value(QLatin1String("audio")).toObject().value(QLatin1String("content")).toString().toLatin1());
    // One short word plus pre-roll and the silence that ended it: well under a second.
    const double ms = samplesToMs(pcm.size() / 2);
    EXPECT_GT(ms, 300.0);
    EXPECT_LT(ms, 1200.0);
}

TEST_F(GoogleSpeechTest, WithoutAKeyItIsUnavailableAndSendsNothing) {
    qunsetenv(GoogleSpeechHandler::kKeyVariable);
    FakeSpeechServer server;
    GoogleSpeechHandler h(params({{QStringLiteral("endpoint"), server.url()},
                                  {QStringLiteral("audioFile"), QStringLiteral(QUADROBOT_SHARED_DATA_DIR "/speech/goforward.raw")}}));
    h.start();
    EXPECT_EQ(h.health(), DeviceHealth::Unavailable);
    EXPECT_NE(h.healthMessage().indexOf(QStringLiteral("API key")), -1);
    QTest::qWait(500);
    EXPECT_TRUE(server.requests.isEmpty());
}

TEST_F(GoogleSpeechTest, KeyFromTheEnvironment) {
    qputenv(GoogleSpeechHandler::kKeyVariable, "ENVKEY");
    const auto p = params({});
    qunsetenv(GoogleSpeechHandler::kKeyVariable);
    EXPECT_EQ(p.apiKey, QStringLiteral("ENVKEY"));
}

TEST_F(GoogleSpeechTest, ARefusedKeyIsReportedWithTheServiceMessage) {
    QString error;
    const QString wav = writeUtterances(&error);
    ASSERT_FALSE(wav.isEmpty()) << error.toStdString();
    FakeSpeechServer server;
    for (int i = 0; i < 3; ++i)
        server.replies.append({403, FakeSpeechServer::error(403, QStringLiteral("PERMISSION_DENIED"),
                                                            QStringLiteral("API key not valid.")), false});
    GoogleSpeechHandler h(params({{QStringLiteral("apiKey"), QStringLiteral("BAD")},
                                  {QStringLiteral("endpoint"), server.url()},
                                  {QStringLiteral("audioFile"), wav}}));
    QSignalSpy forward(&h, &IControlHandler::moveForward);
    QSignalSpy done(&h, &GoogleSpeechHandler::streamFinished);
    h.start();
    ASSERT_TRUE(testing_env::waitFor([&] { return done.size() == 1; }, 30000));
    EXPECT_EQ(h.health(), DeviceHealth::Unavailable);
    EXPECT_NE(h.healthMessage().indexOf(QStringLiteral("403 PERMISSION_DENIED: API key not valid.")), -1)
        << h.healthMessage().toStdString();
    EXPECT_EQ(forward.size(), 0);
}

TEST_F(GoogleSpeechTest, AServerErrorThenRecoveryRestoresTheDevice) {
    QString error;
    const QString wav = writeUtterances(&error);
    ASSERT_FALSE(wav.isEmpty()) << error.toStdString();
    FakeSpeechServer server;
    server.replies = {{503, FakeSpeechServer::error(503, QStringLiteral("UNAVAILABLE"), QStringLiteral("try later")), false},
                      {200, FakeSpeechServer::transcript(QStringLiteral("ok")), false},
                      {200, FakeSpeechServer::transcript(QString()), false}};
    GoogleSpeechHandler h(params({{QStringLiteral("apiKey"), QStringLiteral("K")},
                                  {QStringLiteral("endpoint"), server.url()},
                                  {QStringLiteral("audioFile"), wav}}));
    QList<DeviceHealth> seen;
    QObject::connect(&h, &IControlHandler::healthChanged, [&](DeviceHealth d, const QString &) { seen << d; });
    QSignalSpy select(&h, &IControlHandler::selectCurrent);
    QSignalSpy done(&h, &GoogleSpeechHandler::streamFinished);
    h.start();
    ASSERT_TRUE(testing_env::waitFor([&] { return done.size() == 1; }, 30000));
    EXPECT_TRUE(seen.contains(DeviceHealth::Unavailable));
    EXPECT_EQ(h.health(), DeviceHealth::Connected);
    EXPECT_EQ(select.size(), 1);
}

TEST_F(GoogleSpeechTest, ASilentServerTimesOut) {
    QString error;
    const QString wav = writeUtterances(&error);
    ASSERT_FALSE(wav.isEmpty()) << error.toStdString();
    FakeSpeechServer server;
    for (int i = 0; i < 3; ++i)
        server.replies.append({200, {}, true});
    GoogleSpeechHandler h(params({{QStringLiteral("apiKey"), QStringLiteral("K")},
                                  {QStringLiteral("endpoint"), server.url()},
                                  {QStringLiteral("audioFile"), wav},
                                  {QStringLiteral("timeout"), 600}}));
    QSignalSpy done(&h, &GoogleSpeechHandler::streamFinished);
    QElapsedTimer clock;
    clock.start();
    h.start();
    ASSERT_TRUE(testing_env::waitFor([&] { return h.health() == DeviceHealth::Unavailable; }, 20000));
    EXPECT_GE(clock.elapsed(), 550);
    EXPECT_NE(h.healthMessage().indexOf(QStringLiteral("within 600 ms")), -1) << h.healthMessage().toStdString();
}

TEST_F(GoogleSpeechTest, NoServerListeningIsUnavailable) {
    QString error;
    const QString wav = writeUtterances(&error);
    ASSERT_FALSE(wav.isEmpty()) << error.toStdString();
    QTcpServer probe;
    probe.listen(QHostAddress::LocalHost);
    const quint16 port = probe.serverPort();
    probe.close(); // nothing listens there now
    GoogleSpeechHandler h(params({{QStringLiteral("apiKey"), QStringLiteral("K")},
                                  {QStringLiteral("endpoint"), QStringLiteral("http://127.0.0.1:%1").arg(port)},
                                  {QStringLiteral("audioFile"), wav}}));
    h.start();
    ASSERT_TRUE(testing_env::waitFor([&] { return h.health() == DeviceHealth::Unavailable; }, 20000));
    EXPECT_NE(h.healthMessage().indexOf(QStringLiteral("cannot reach 127.0.0.1")), -1)
        << h.healthMessage().toStdString();
}

TEST(GoogleSpeechParams, RejectsANonHttpEndpoint) {
    QString error;
    EXPECT_FALSE(plugins::googleSpeechParams({{QStringLiteral("keywords"), QStringLiteral("next=moveForward")},
                                              {QStringLiteral("endpoint"), QStringLiteral("ftp://x")}},
                                             &error));
    EXPECT_NE(error.indexOf(QStringLiteral("endpoint")), -1);
}
