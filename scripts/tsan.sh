#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# ThreadSanitizer over the threaded parts (docs/reliability.md): the HID reader thread
# (SipPuff), the speech workers and audio front end (PocketSphinx, Google speech), the vision
# worker and its projector link (ObjectHandler), the projector's render thread, the actions'
# MQTT network thread and speech synthesis pool, the session log's cross-thread sinks and the
# plugin construction watchdog. Only these test programs (and what they link) are built with
# -fsanitize=thread, which keeps the build small. Zero reports: the first one fails the run.
#   scripts/tsan.sh [--build-only | --run-only]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
tests=(sippuff_handler_test pocketsphinx_test googlespeech_test objecthandler_test
       objecthandler_projector_test vision_projector_test actions_mqtt_test actions_speech_test
       core_sessionlog_test faults_plugin_test)
mode="${1:-all}"
# halt_on_error: the first race fails the run; second_deadlock_stack: both lock orders shown;
# the suppressions name third-party internals only (tests/sanitizers/tsan.supp). Set before
# the build too: gtest_discover_tests runs each program at build time to list its tests.
export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 suppressions=$root/tests/sanitizers/tsan.supp"
if [[ "$mode" != "--run-only" ]]; then
    "$root/scripts/build.sh" tsan --target "${tests[@]}"
fi
[[ "$mode" == "--build-only" ]] && exit 0
export QT_QPA_PLATFORM=offscreen
# The test programs find their data and plugins like under CTest.
cd "$root/build/tsan"
status=0
summary=()
for t in "${tests[@]}"; do
    echo "tsan: $t"
    start=$SECONDS
    if "bin/$t" --gtest_brief=1; then
        summary+=("$(printf '%-30s ok     %4ds' "$t" $((SECONDS - start)))")
    else
        summary+=("$(printf '%-30s FAILED %4ds' "$t" $((SECONDS - start)))")
        status=1
    fi
done
printf '%s\n' "tsan: summary" "${summary[@]}"
exit $status
