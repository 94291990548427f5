// SPDX-License-Identifier: GPL-3.0-or-later
#include "speechcorpus.h"

#include "audiofile.h"

#include <QDir>
#include <QElapsedTimer>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTemporaryFile>
#include <QThread>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstring>
#include <vector>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char **environ;

namespace quadrobot::speech::corpus {

namespace {

// Not QProcess: Qt 6.4 starts a child with clone(CLONE_VM | CLONE_VFORK), and under
// ThreadSanitizer (the speech tests run there, docs/reliability.md "ThreadSanitizer") that
// clone() is intercepted and TSan's fork-child bookkeeping then runs in the child on the
// calling thread's own state, in shared memory: the test program's later reports are garbage
// (allocations "by the main thread" at this call, raced by Qt's network thread) and its next
// thread can even make TSan die. glibc's posix_spawn() clones internally, past the
// interceptor. stderr goes to a temporary file for the error message.
bool run(const QString &program, const QStringList &args, QString *error) {
    const QString path = QStandardPaths::findExecutable(program);
    if (path.isEmpty()) {
        *error = QStringLiteral("%1 is not installed").arg(program);
        return false;
    }
    QTemporaryFile errors;
    if (!errors.open()) {
        *error = QStringLiteral("cannot create a temporary file for %1's errors").arg(program);
        return false;
    }
    std::vector<QByteArray> storage{path.toLocal8Bit()};
    for (const QString &a : args)
        storage.push_back(a.toLocal8Bit());
    std::vector<char *> argv;
    for (QByteArray &a : storage)
        argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, errors.handle(), STDERR_FILENO);
    pid_t pid = -1;
    const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    int status = 0;
    if (rc == 0) {
        // The tools take well under a second per clip; 60 s means something hangs.
        QElapsedTimer t;
        t.start();
        while (::waitpid(pid, &status, WNOHANG) == 0) {
            if (t.elapsed() > 60000) {
                ::kill(pid, SIGKILL);
                ::waitpid(pid, &status, 0);
                break;
            }
            QThread::msleep(5);
        }
    }
    if (rc != 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        *error = QStringLiteral("%1 %2 failed: %3")
                     .arg(program, args.join(QLatin1Char(' ')),
                          rc != 0 ? QString::fromLocal8Bit(strerror(rc))
                                  : QString::fromLocal8Bit(errors.readAll()).trimmed());
        return false;
    }
    return true;
}

double speechRms(const std::vector<std::int16_t> &s) {
    constexpr std::size_t kFrame = kSampleRate / 100;
    double sum = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i + kFrame <= s.size(); i += kFrame) {
        double e = 0;
        for (std::size_t j = 0; j < kFrame; ++j)
            e += static_cast<double>(s[i + j]) * s[i + j];
        const double rms = std::sqrt(e / kFrame);
        if (rms > 32768.0 * std::pow(10.0, -50.0 / 20.0)) {
            sum += e;
            n += kFrame;
        }
    }
    return n ? std::sqrt(sum / static_cast<double>(n)) : 0.0;
}

} // namespace

bool toolsAvailable(QString *missing) {
    for (const char *tool : {"espeak-ng", "sox"}) {
        if (QStandardPaths::findExecutable(QString::fromLatin1(tool)).isEmpty()) {
            *missing = QString::fromLatin1(tool);
            return false;
        }
    }
    return true;
}

QList<Voice> standardVoices() {
    return {{QStringLiteral("en-us"), 150},  {QStringLiteral("en-us+f3"), 175},
            {QStringLiteral("en-gb"), 130},  {QStringLiteral("en-gb-scotland"), 160},
            {QStringLiteral("en-029"), 190}, {QStringLiteral("en-us+m3"), 120}};
}

QList<Voice> heldOutVoices() {
    return {{QStringLiteral("en-gb-x-rp"), 145},     {QStringLiteral("en-us-nyc"), 170},
            {QStringLiteral("en-gb-x-gbclan"), 140}, {QStringLiteral("en-gb-x-gbcwmd"), 185},
            {QStringLiteral("en-us+klatt"), 155},    {QStringLiteral("en-gb+klatt3"), 125}};
}

QList<Voice> freshVoices() {
    // Every base voice is taken by the other sets; these variants (female, Klatt, other male
    // timbres) are not, nor are these rates.
    return {{QStringLiteral("en-gb-scotland+f4"), 150}, {QStringLiteral("en-029+klatt2"), 165},
            {QStringLiteral("en-us-nyc+f2"), 135},      {QStringLiteral("en-gb-x-gbclan+m5"), 175},
            {QStringLiteral("en-gb-x-rp+klatt4"), 145}, {QStringLiteral("en-us+m7"), 160}};
}

QList<Voice> fresh2Voices() {
    // Neither the base + variant pairs nor (for the same base) the rates of any other set.
    return {{QStringLiteral("en-gb-x-gbcwmd+f1"), 155}, {QStringLiteral("en-029+m2"), 150},
            {QStringLiteral("en-gb+f5"), 170},          {QStringLiteral("en-us-nyc+klatt6"), 140},
            {QStringLiteral("en-gb-scotland+m4"), 145}, {QStringLiteral("en-gb-x-rp+m6"), 180}};
}

QList<Voice> fresh3Voices() {
    // Written in session 6 before any rule of that session was tried. Variants new to their
    // base voice (m1, m8, klatt5 appear in no set at all), rates of no other set for the base.
    return {{QStringLiteral("en-us+m1"), 145},          {QStringLiteral("en-gb+m8"), 160},
            {QStringLiteral("en-gb-x-gbcwmd+klatt5"), 150}, {QStringLiteral("en-029+f3"), 175},
            {QStringLiteral("en-us-nyc+m5"), 135},      {QStringLiteral("en-gb-x-gbclan+f1"), 165}};
}

QList<Voice> fresh4Voices() {
    // Written in session 6 after fresh3 was judged, before anything was changed on it: espeak-ng's
    // named variants (other timbres and intonation than the m/f/klatt ones), in no other set.
    return {{QStringLiteral("en-us+Andy"), 155},       {QStringLiteral("en-gb+Annie"), 165},
            {QStringLiteral("en-gb-x-rp+Lee"), 140},   {QStringLiteral("en-029+Michael"), 160},
            {QStringLiteral("en-gb-scotland+robert"), 150}, {QStringLiteral("en-us-nyc+steph"), 170}};
}

std::optional<std::vector<std::int16_t>> synthesize(const QString &text, const Voice &voice,
                                                    QString *error) {
    QTemporaryDir dir;
    const QString raw = dir.filePath(QStringLiteral("espeak.wav"));
    const QString out = dir.filePath(QStringLiteral("speech16k.wav"));
    QStringList args{QStringLiteral("-v"), voice.name, QStringLiteral("-s"),
                     QString::number(voice.wpm), QStringLiteral("-w"), raw};
    if (voice.pitch != 50)
        args << QStringLiteral("-p") << QString::number(voice.pitch);
    args << text;
    if (!run(QStringLiteral("espeak-ng"), args, error))
        return std::nullopt;
    // espeak-ng speaks at 22.05 kHz; the recogniser wants 16 kHz.
    if (!run(QStringLiteral("sox"),
             {raw, QStringLiteral("-r"), QStringLiteral("16000"), QStringLiteral("-c"),
              QStringLiteral("1"), QStringLiteral("-b"), QStringLiteral("16"), out},
             error))
        return std::nullopt;
    return readAudioFile(out, error);
}

std::optional<std::vector<std::int16_t>> addNoise(const std::vector<std::int16_t> &speech,
                                                  double snrDb, QString *error,
                                                  const QString &colour) {
    QTemporaryDir dir;
    const QString in = dir.filePath(QStringLiteral("in.wav"));
    const QString noise = dir.filePath(QStringLiteral("noise.wav"));
    const QString out = dir.filePath(QStringLiteral("out.wav"));
    if (!writeWavFile(in, speech, error))
        return std::nullopt;
    const double seconds = static_cast<double>(speech.size()) / kSampleRate;
    if (!run(QStringLiteral("sox"),
             {QStringLiteral("-n"), QStringLiteral("-r"), QStringLiteral("16000"),
              QStringLiteral("-c"), QStringLiteral("1"), QStringLiteral("-b"), QStringLiteral("16"),
              noise, QStringLiteral("synth"), QString::number(seconds, 'f', 4), colour},
             error))
        return std::nullopt;
    auto n = readAudioFile(noise, error);
    if (!n)
        return std::nullopt;
    const double noiseRms = speechRms(*n);
    const double gain =
        noiseRms > 0 ? speechRms(speech) / noiseRms * std::pow(10.0, -snrDb / 20.0) : 0.0;
    // sox -m would halve both inputs; -v gives each its own volume.
    if (!run(QStringLiteral("sox"),
             {QStringLiteral("-m"), QStringLiteral("-v"), QStringLiteral("1"), in,
              QStringLiteral("-v"), QString::number(gain, 'f', 6), noise, out},
             error))
        return std::nullopt;
    return readAudioFile(out, error);
}

std::optional<std::vector<std::int16_t>> repeatableNoise(const QString &colour, double seconds,
                                                         QString *error) {
    QTemporaryDir dir;
    const QString noise = dir.filePath(QStringLiteral("noise.wav"));
    if (!run(QStringLiteral("sox"),
             {QStringLiteral("-R"), QStringLiteral("-n"), QStringLiteral("-r"),
              QStringLiteral("16000"), QStringLiteral("-c"), QStringLiteral("1"),
              QStringLiteral("-b"), QStringLiteral("16"), noise, QStringLiteral("synth"),
              QString::number(seconds, 'f', 4), colour, QStringLiteral("vol"),
              QStringLiteral("0.5")},
             error))
        return std::nullopt;
    return readAudioFile(noise, error);
}

std::vector<std::int16_t> mixNoise(const std::vector<std::int16_t> &speech,
                                   const std::vector<std::int16_t> &noise, std::size_t offset,
                                   double snrDb) {
    std::vector<std::int16_t> out(speech.size());
    const double noiseRms = speechRms(noise);
    const double gain =
        noiseRms > 0 ? speechRms(speech) / noiseRms * std::pow(10.0, -snrDb / 20.0) : 0.0;
    for (std::size_t i = 0; i < speech.size(); ++i) {
        const double v = speech[i] + gain * noise[(offset + i) % noise.size()];
        out[i] = static_cast<std::int16_t>(std::clamp(std::lround(v), -32768L, 32767L));
    }
    return out;
}

std::int64_t speechEnd(const std::vector<std::int16_t> &clip) {
    constexpr std::size_t kFrame = kSampleRate / 100;
    const double threshold = 32768.0 * std::pow(10.0, -40.0 / 20.0);
    std::int64_t end = 0;
    for (std::size_t i = 0; i + kFrame <= clip.size(); i += kFrame) {
        double e = 0;
        for (std::size_t j = 0; j < kFrame; ++j)
            e += static_cast<double>(clip[i + j]) * clip[i + j];
        if (std::sqrt(e / kFrame) > threshold)
            end = static_cast<std::int64_t>(i + kFrame);
    }
    return end;
}

void Stream::append(const std::vector<std::int16_t> &clip, const QString &phrase, int gapMs,
                    std::int64_t speechEndInClip) {
    const auto gap = static_cast<std::size_t>(gapMs) * kSampleRate / 1000;
    samples.insert(samples.end(), gap, 0);
    Mark m;
    m.phrase = phrase;
    m.begin = static_cast<std::int64_t>(samples.size());
    m.end = m.begin + (speechEndInClip >= 0 ? speechEndInClip : speechEnd(clip));
    samples.insert(samples.end(), clip.begin(), clip.end());
    marks.push_back(m);
}

double Stream::minutes() const {
    return static_cast<double>(samples.size()) / kSampleRate / 60.0;
}

QStringList conversationSentences() {
    return {
        QStringLiteral("Good morning, did you sleep well last night?"),
        QStringLiteral("I will open the window a little, it is warm in here."),
        QStringLiteral("Your daughter called and said she will visit on Sunday afternoon."),
        QStringLiteral("Would you like some tea or a glass of water with your lunch?"),
        QStringLiteral("The doctor will come at three to check your breathing."),
        QStringLiteral("Let me move the pillow so that your head is higher."),
        QStringLiteral("We can watch the football match together this evening."),
        QStringLiteral("It is raining outside, so we will stay in the garden room."),
        QStringLiteral("I brought the newspaper, shall I read the headlines to you?"),
        QStringLiteral("Tell me if the light on the screen is too bright for your eyes."),
        QStringLiteral("The nurse changed the batteries in the wheelchair this morning."),
        QStringLiteral("Your brother sent a letter with photographs of his new house."),
        QStringLiteral("Are you cold? I can bring another blanket from the cupboard."),
        QStringLiteral("We need to buy more bread, milk, apples and some cheese."),
        QStringLiteral("The physiotherapist says your arm is much stronger than last week."),
        QStringLiteral("Please wait a moment while I find your glasses."),
    };
}

QStringList heldOutSentences() {
    return {
        QStringLiteral("Can you feel your toes when I press here?"),
        QStringLiteral("I will send your son a text message about the party."),
        QStringLiteral("Hold your neck still while I fix the collar."),
        QStringLiteral("The old oak tree in the park lost a big branch."),
        QStringLiteral("Your grandson plays hockey on Saturday mornings."),
        QStringLiteral("I will come back next week with the new wheelchair."),
        QStringLiteral("Is it okay if I turn the radio down a bit?"),
        QStringLiteral("The next train to the city leaves at ten."),
        QStringLiteral("Yes, that looks okay to me, thank you."),
        QStringLiteral("Open your mouth, the medicine tastes of oranges."),
        QStringLiteral("No, not yet, maybe later tonight."),
        QStringLiteral("Hello, how are you feeling today?"),
    };
}

QStringList freshSentences() {
    return {
        QStringLiteral("Shall I put the kettle on before your programme starts?"),
        QStringLiteral("The taxi is booked for half past nine on Thursday."),
        QStringLiteral("Your sister knitted you a scarf, it is blue and grey."),
        QStringLiteral("I think the soup is still too hot, let it cool down a little."),
        QStringLiteral("Do you want me to call the dentist and move the appointment?"),
        QStringLiteral("The birds built a nest above the kitchen door."),
        QStringLiteral("Your socks are soaking wet from the rain."),
        QStringLiteral("We played croquet on the lawn when the grandchildren came."),
        QStringLiteral("Write the date on the next page of your diary."),
        QStringLiteral("Everything looks okay now, the bandage is clean."),
        QStringLiteral("Your tablets are in the little box beside the bed."),
        QStringLiteral("Could you lift your arm a bit higher for me?"),
    };
}

QStringList fresh2Sentences() {
    return {
        QStringLiteral("Okay, let me get your jumper from the wardrobe."),
        QStringLiteral("We will go to the market next Tuesday if it is dry."),
        QStringLiteral("Your nephew sent a text from the airport this morning."),
        QStringLiteral("The nurse said your blood pressure is okay today."),
        QStringLiteral("Is the cushion okay behind your back?"),
        QStringLiteral("Next to the lamp there is a glass of juice."),
        QStringLiteral("I have put the crossword on the table for later."),
        QStringLiteral("The kettle is boiling, I will make some cocoa."),
        QStringLiteral("Your neighbour asked whether the cat can stay with us."),
        QStringLiteral("Mind the step, the corridor floor is wet."),
        QStringLiteral("The choir is singing carols at the church on Friday."),
        QStringLiteral("Can you hear the rain on the conservatory roof?"),
    };
}

QStringList fresh3Sentences() {
    return {
        QStringLiteral("The next bus goes past the hospital at four."),
        QStringLiteral("I said okay to the new menu for the week."),
        QStringLiteral("Your neck looks a bit stiff this morning."),
        QStringLiteral("Do you want the blue cardigan or the grey one?"),
        QStringLiteral("The postman brought a parcel from your cousin."),
        QStringLiteral("Okay, I will turn you on your side now."),
        QStringLiteral("We can listen to the concert on the radio tonight."),
        QStringLiteral("Is it okay to open the curtains?"),
        QStringLiteral("The toast is ready, would you like jam or honey?"),
        QStringLiteral("Next month we will plant tulips by the fence."),
        QStringLiteral("Your hands are cold, let me rub them warm."),
        QStringLiteral("The window cleaner comes every second Monday."),
    };
}

QStringList fresh4Sentences() {
    return {
        QStringLiteral("Okay, the physio is here, shall we start?"),
        QStringLiteral("Next door they are painting the fence green."),
        QStringLiteral("Is that okay, or is the pillow too high?"),
        QStringLiteral("I left a note on the fridge for the night nurse."),
        QStringLiteral("We will try the new chair next weekend."),
        QStringLiteral("The doctor says the rash is nothing to worry about."),
        QStringLiteral("Your grandson knocked and left a box of chocolates."),
        QStringLiteral("Would you like the news or some music?"),
        QStringLiteral("It is okay to rest, we can go on later."),
        QStringLiteral("The nails need cutting, I will do them after lunch."),
        QStringLiteral("Look, the snow is settling on the car park."),
        QStringLiteral("Not everything fits in the drawer, so I used the shelf."),
    };
}

QStringList realNonKeywordRecordings(const QString &sharedDataDir) {
    const QDir d(sharedDataDir + QStringLiteral("/speech"));
    QStringList out;
    for (const char *f : {"goforward.raw", "numbers.raw", "something.raw", "cards/001.wav",
                          "cards/002.wav", "cards/003.wav", "cards/004.wav", "cards/005.wav",
                          "forever/input_2_16k.wav", "forever/input_4_16k.wav"}) {
        const QString p = d.filePath(QString::fromLatin1(f));
        if (QFileInfo::exists(p))
            out.append(p);
    }
    return out;
}

} // namespace quadrobot::speech::corpus
