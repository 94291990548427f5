#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The main job: set up, build and run Quadrobot.
#  - With a display: the app with the default configuration (config/quadrobot.xml).
#  - Without one (a server, CI): the simulated-device demo (config/demo.xml) under a virtual
#    display (Xvfb); prints where its screenshots, session log and event stream went.
#   scripts/run.sh [extra quadrobot options...]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/build.sh" dev --target quadrobot quadrobot-probe plugins
app="$root/build/dev/bin/quadrobot"

if [[ -n "${DISPLAY:-}" || -n "${WAYLAND_DISPLAY:-}" ]]; then
    exec "$app" --config "$root/config/quadrobot.xml" "$@"
fi

out="$root/build/demo/$(date +%Y%m%d-%H%M%S)"
mkdir -p "$out"
echo "run: no display found: running the simulated-device demo under Xvfb"
# The scripted device walks to cell 12, selects it, answers Yes and returns (config/scripts/demo.txt).
# Selecting "Call nurse" publishes the caregiver alert: a broker for it on the demo's port.
broker_pid=""
if [[ -x /usr/sbin/mosquitto ]]; then
    printf 'listener 18830 127.0.0.1\nallow_anonymous true\n' >"$out/mosquitto.conf"
    /usr/sbin/mosquitto -c "$out/mosquitto.conf" >"$out/mosquitto.log" 2>&1 &
    broker_pid=$!
    trap '[[ -n "$broker_pid" ]] && kill "$broker_pid" 2>/dev/null || true' EXIT
fi
xvfb-run --auto-servernum --server-args="-screen 0 1280x800x24" \
    "$app" --config "$root/config/demo.xml" --log-dir "$out/logs" \
    --screenshots "$out/screenshots" --duration 12 "$@"
echo
echo "run: demo finished"
echo "run: screenshots  $out/screenshots ($(ls "$out/screenshots" | wc -l) PNG files)"
echo "run: session log  $(ls "$out"/logs/session-*.log)"
echo "run: event stream $(ls "$out"/logs/events-*.jsonl)"
