#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Sets up the machine (scripts/setup.sh) and builds one CMake preset (default: dev).
#   scripts/build.sh [dev|asan|release] [extra cmake --build args...]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
preset="${1:-dev}"
shift || true
"$root/scripts/setup.sh"
cd "$root"
# ccache: paths relative to the checkout and no working-directory hash, so a clean clone in
# another folder (CI) reuses what an earlier build on this machine compiled.
export CCACHE_BASEDIR="$root" CCACHE_NOHASHDIR=1
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset" "$@"
