#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The long reliability suites (docs/reliability.md), on demand: ASan+UBSan over the whole test
# suite, ThreadSanitizer over the threaded tests (report-only until Qt's shared values are
# covered), every fuzz target for a bounded time. Each needs its own cold build of most of the
# tree, which together with the dev build does not fit CI's 90 minutes on 2 cores yet.
#   scripts/reliability.sh [asan] [tsan] [fuzz]     (default: all three)
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
FUZZ_SECONDS="${FUZZ_SECONDS:-45}"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:strict_string_checks=1"
export LSAN_OPTIONS="suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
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
    tsan) step "tsan threaded tests (report only)" bash -c 'scripts/tsan.sh || echo "tsan reports above, see docs/reliability.md"' ;;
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
