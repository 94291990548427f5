#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The sanitizer and fuzzing suites (docs/reliability.md) on their own, without CI's time
# budget (.ci/run runs the same three after the tests and the soak): ASan+UBSan over the whole
# test suite, ThreadSanitizer over the threaded tests, every fuzz target for FUZZ_SECONDS.
#   scripts/reliability.sh [asan] [tsan] [fuzz]     (default: all three)
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
FUZZ_SECONDS="${FUZZ_SECONDS:-45}"
# The sanitizer options and suppression files come with the asan/tsan test presets
# (CMakePresets.json) and scripts/tsan.sh.
suites=("$@")
((${#suites[@]})) || suites=(asan tsan fuzz)

summary=()
failed=0
step() {
    local name="$1"
    shift
    local start=$SECONDS
    echo "=== reliability: $name"
    "$@"
    local rc=$?
    summary+=("$(printf '%-32s %6ds  %s' "$name" $((SECONDS - start)) "$([[ $rc == 0 ]] && echo ok || echo "FAILED ($rc)")")")
    ((rc == 0)) || failed=1
}

for suite in "${suites[@]}"; do
    case "$suite" in
    asan) step "asan+ubsan tests" scripts/test.sh asan ;;
    tsan) step "tsan threaded tests" scripts/tsan.sh ;;
    fuzz) step "fuzz (${FUZZ_SECONDS}s per target)" scripts/fuzz.sh "$FUZZ_SECONDS" ;;
    *)
        echo "usage: scripts/reliability.sh [asan] [tsan] [fuzz]" >&2
        exit 2
        ;;
    esac
done
echo "=== reliability: timing summary"
printf '%s\n' "${summary[@]}"
printf '%-32s %6ds\n' "total" "$SECONDS"
exit $failed
