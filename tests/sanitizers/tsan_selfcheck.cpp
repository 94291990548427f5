// SPDX-License-Identifier: GPL-3.0-or-later
// Expected to FAIL under ThreadSanitizer (scripts/tsan.sh checks that it does): a deliberate
// data race across a QThread. The worker writes a plain int that the main thread reads while
// the worker runs, with no lock, atomic or hand-over. If TSan stays silent here with our
// TSAN_OPTIONS and tests/sanitizers/tsan.supp, a suppression hides races in our own code.
// Built by scripts/tsan.sh only, never part of the test suite.
#include <QCoreApplication>
#include <QThread>

#include <cstdio>

namespace {
int g_value = 0;
} // namespace

int main(int argc, char **argv) {
    QCoreApplication app(argc, argv);
    // 10^6 iterations on each side: long enough for the two loops to overlap.
    constexpr int kIterations = 1000000;
    QThread *worker = QThread::create([] {
        for (int i = 0; i < kIterations; ++i)
            g_value = i;
    });
    worker->start();
    long sum = 0;
    for (int i = 0; i < kIterations; ++i)
        sum += g_value;
    worker->wait();
    delete worker;
    std::printf("%ld\n", sum);
    return 0;
}
