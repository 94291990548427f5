#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The one test command: set up, build (dev preset unless given) and run every test.
#   scripts/test.sh [dev|asan]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
preset="${1:-dev}"
"$root/scripts/build.sh" "$preset"
cd "$root"
ctest --preset "$preset"
