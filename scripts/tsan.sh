#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# ThreadSanitizer over the threaded parts (docs/reliability.md): the HID reader thread
# (SipPuff), the speech worker and audio front end (PocketSphinx), the vision worker
# (ObjectHandler) and the session log's cross-thread sinks. Only these test programs are
# built with -fsanitize=thread, which keeps a cold build within the CI budget.
#   scripts/tsan.sh
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
tests=(sippuff_handler_test pocketsphinx_test objecthandler_test core_sessionlog_test
       faults_plugin_test)
"$root/scripts/build.sh" tsan --target "${tests[@]}"
export QT_QPA_PLATFORM=offscreen
# halt_on_error: the first race fails the run; second_deadlock_stack: both lock orders shown.
export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 suppressions=$root/tests/sanitizers/tsan.supp"
status=0
for t in "${tests[@]}"; do
    echo "tsan: $t"
    if ! "$root/build/tsan/bin/$t" --gtest_brief=1; then
        echo "tsan: $t FAILED"
        status=1
    fi
done
exit $status
