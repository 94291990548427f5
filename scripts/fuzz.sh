#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds the libFuzzer targets (fuzz preset: clang 14, ASan + UBSan) and runs each for a
# bounded time (docs/reliability.md).
#   scripts/fuzz.sh [--keep-crashes] [SECONDS_PER_TARGET=60] [TARGET...]
# Findings (crash-*, leak-*, timeout-*, oom-*) land in build/fuzz/findings/<target>/; copy a
# finding into tests/fuzz/regressions/<target>/ to keep it as a regression test of the normal
# suite. --keep-crashes (CI) does that copy itself, so the run's output names the files to
# commit with the fix.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
keep=0
if [[ "${1:-}" == "--keep-crashes" ]]; then
    keep=1
    shift
fi
seconds="${1:-60}"
shift || true
"$root/scripts/build.sh" fuzz
cd "$root/build/fuzz"
status=0
summary=()
while read -r name seeds; do
    [[ -z "$name" ]] && continue
    if (($# > 0)) && [[ " $* " != *" $name "* ]]; then continue; fi
    corpus="corpus/$name"
    findings="findings/$name"
    mkdir -p "$corpus" "$findings"
    # Inputs up to 64 KiB: a config or list file of a few kB, a minute of ThinkGear bytes;
    # -timeout 10: a single input taking longer is a hang worth reporting; -rss_limit_mb 2048
    # keeps a runaway allocation from taking the shared 2-core machine down.
    log="$findings/run.log"
    set +e
    "bin/${name}_fuzzer" "$corpus" $seeds -max_total_time="$seconds" -max_len=65536 \
        -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
        -artifact_prefix="$findings/" >"$log" 2>&1
    rc=$?
    set -e
    runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
    cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || echo 0)
    ft=$(grep -o 'ft: [0-9]*' "$log" | tail -1 | grep -o '[0-9]*' || echo 0)
    corpus_n=$(find "$corpus" -type f | wc -l)
    if ((rc != 0)); then
        status=1
        summary+=("$(printf '%-18s FAIL (exit %d) runs %s cov %s; see %s' "$name" "$rc" "$runs" "$cov" "$log")")
        grep -m5 -E 'ERROR|SUMMARY|invariant|Test unit written' "$log" || true
        if ((keep)); then
            regress="$root/tests/fuzz/regressions/$name"
            mkdir -p "$regress"
            for finding in "$findings"/crash-* "$findings"/leak-* "$findings"/timeout-* \
                "$findings"/oom-*; do
                [[ -e "$finding" ]] || continue
                cp "$finding" "$regress/"
                echo "fuzz: regression input kept: tests/fuzz/regressions/$name/$(basename "$finding")"
            done
        fi
    else
        summary+=("$(printf '%-18s ok   %4ss runs %9s  cov %5s  ft %6s  corpus %5s' "$name" "$seconds" "$runs" "$cov" "$ft" "$corpus_n")")
    fi
done < fuzz-targets.txt
printf '%s\n' "fuzz: summary" "${summary[@]}"
exit $status
