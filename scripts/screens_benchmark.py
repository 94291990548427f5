#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Commands and time per access method for the two thesis 5.2 tasks (docs/screens.md).

Runs the real quadrobot executable (offscreen) once per access method and task, driven by a
ScriptedInput device that behaves like the device model below, and computes the number of
commands and the input time from the JSON-lines event stream (docs/events.md):
  time = ms of the event that completes the task - task start, where the task starts when
  the device starts playing (ms of the first command_received minus its scripted delay: the
  first scan step, the first gaze move...), the highlight then being on the first item.
Tasks: select cell 12 of the 4x4 grid (item_selected index 11 on "main"), and type "chest"
on the T9 keyboard (text_changed with text "chest").

Usage: scripts/screens_benchmark.py [build/dev/bin/quadrobot]
"""
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
APP = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "build/dev/bin/quadrobot"

# Device models (ms). Each is an assumption, stated in docs/screens.md.
SCAN_MS = 1000        # auto-scan rate "scan at 1 s"
REACTION_MS = 500     # a scanning user presses the switch this long after the highlight arrives
TAP_MS = 500          # repeated presses of one switch (T9 multi-tap)
STEP_MS = 1078        # step scanning pace: thesis table A.1 sip/puff 12.94 s / 12 actions
GAZE_MOVE_MS = 400    # saccade + settling on a new target
GAZE_SAMPLE_MS = 100  # gaze samples sent while fixating (10 Hz; jitter +-15 px)
DWELL_MS = 1000       # "dwell at 1 s"

# Window geometry of Main.qml at 1280x800, default style (fontSize 40 -> status bar 56 px).
W, H = 1280, 800 - 56


def grid_centre(index, rows=4, cols=4):
    cw, ch = W // cols, H // rows
    return (index % cols) * cw + cw // 2, (index // cols) * ch + ch // 2


def t9_centre(index):
    """Centre of T9 key `index` (no predictions) in TextInput.qml."""
    rows = [3, 3, 3, 4]
    top = 8 + H * 0.22 + 8 + H * 0.12 + 8
    height = (H - 8) - top
    r = 0
    while index >= rows[r]:
        index -= rows[r]
        r += 1
    kw = (W - 16) / rows[r]
    return 8 + (index + 0.5) * kw, top + (r + 0.5) * height / len(rows)


T9 = [".,?!1", "abc2", "def3", "ghi4", "jkl5", "mno6", "pqrs7", "tuv8", "wxyz9"]
T9_COUNT = 13  # 9 letter keys + Space, Delete, Clear, Exit


def t9_taps(word):
    """[(key index, taps)] for a word."""
    out = []
    for ch in word:
        for k, chars in enumerate(T9):
            if ch in chars:
                out.append((k, chars.index(ch) + 1))
    return out


def plan(task):
    """Targets as (index, taps) and the number of items for the task."""
    if task == "cell12":
        return [(11, 1)], 16
    return t9_taps("chest"), T9_COUNT


def script_scan(task, rows=None):
    """Single switch, auto-scan at SCAN_MS. With rows: row/column scanning, simulating the
    AccessMethods state machine (forward: next row; select: enter it; forward past the row's
    end: back to choosing rows; after a selection scanning stays in the row)."""
    targets, n = plan(task)
    lines = []
    if not rows:
        cur = 0
        for index, taps in targets:
            lines += [f"{SCAN_MS} moveForward"] * ((index - cur) % n)
            lines.append(f"{REACTION_MS} selectCurrent")
            lines += [f"{TAP_MS} selectCurrent"] * (taps - 1)
            cur = index
        return lines
    ends = rows[1:] + [n]
    row_of = lambda i: max(r for r, s in enumerate(rows) if s <= i)
    row, in_row, cur = 0, False, 0
    for index, taps in targets:
        target_row = row_of(index)
        while not (in_row and cur == index):
            if not in_row:
                if row == target_row:
                    lines.append(f"{REACTION_MS} selectCurrent")
                    in_row, cur = True, rows[row]
                else:
                    lines.append(f"{SCAN_MS} moveForward")
                    row = (row + 1) % len(rows)
                    cur = rows[row]
            else:
                lines.append(f"{SCAN_MS} moveForward")
                if cur + 1 >= ends[row]:
                    in_row, cur = False, rows[row]
                else:
                    cur += 1
        lines.append(f"{REACTION_MS} selectCurrent")
        lines += [f"{TAP_MS} selectCurrent"] * (taps - 1)
    return lines


def script_step(task, backward=False):
    """Switch steps at the thesis sip/puff pace: forward only (the thesis protocol), or the
    shorter of forward/backward."""
    targets, n = plan(task)
    lines, cur = [], 0
    for index, taps in targets:
        fwd = (index - cur) % n
        back = (cur - index) % n
        cmd, steps = ("moveForward", fwd) if fwd <= back or not backward else ("moveBackward", back)
        lines += [f"{STEP_MS} {cmd}"] * steps
        lines += [f"{STEP_MS} selectCurrent"] * taps
        cur = index
    return lines


def gaze(x, y, ms, phase):
    """Fixation samples for `ms` with +-15 px deterministic jitter."""
    out = []
    for i in range(max(1, ms // GAZE_SAMPLE_MS)):
        dx = [0, 15, -10, 5, -15, 10][(i + phase) % 6]
        dy = [0, -8, 12, -15, 6, 3][(i + phase) % 6]
        out.append(f"{GAZE_SAMPLE_MS} cursorCoordinates {x + dx:.0f} {y + dy:.0f}")
    return out


def script_dwell(task):
    targets, _ = plan(task)
    centre = grid_centre if task == "cell12" else t9_centre
    lines = []
    for k, (index, taps) in enumerate(targets):
        x, y = centre(index)
        lines.append(f"{GAZE_MOVE_MS} cursorCoordinates {x:.0f} {y:.0f}")
        # Keep looking for every tap (the dwell restarts after each selection) plus margin.
        lines += gaze(x, y, taps * DWELL_MS + 150, k)
    return lines


def script_cursor_switch(task):
    targets, _ = plan(task)
    centre = grid_centre if task == "cell12" else t9_centre
    lines = []
    for index, taps in targets:
        x, y = centre(index)
        lines.append(f"{GAZE_MOVE_MS} cursorCoordinates {x:.0f} {y:.0f}")
        lines.append(f"{REACTION_MS} selectCurrent")
        lines += [f"{TAP_MS} selectCurrent"] * (taps - 1)
    return lines


CONFIG = """<?xml version="1.0"?>
<quadrobot version="1">
    <style fullScreen="false"/>
    <handlers>
        <handler plugin="ScriptedInput" id="device">
            <param name="script" value="{script}"/>
            <param name="startDelay" value="800"/>
        </handler>
    </handlers>
    <fuser plugin="NaiveFuser"/>
    <screens start="{start}">
        <screen id="keyboard" type="TextInput" layout="{cfg}/layouts/t9.xml" exit="main"
                predictions="0" {extra}/>
        <screen id="main" type="ItemSelector" list="{cfg}/lists/main.xml" {extra}/>
        <screen id="confirm" type="YesNoSelector" next="main"/>
    </screens>
</quadrobot>
"""


def run(method, task, lines, extra=""):
    with tempfile.TemporaryDirectory() as d:
        script = Path(d, "script.txt")
        script.write_text("\n".join(lines) + "\n")
        cfg = Path(d, "quadrobot.xml")
        cfg.write_text(CONFIG.format(script=script, start="main" if task == "cell12" else "keyboard",
                                     cfg=ROOT / "config", extra=extra))
        total = sum(int(l.split()[0]) for l in lines) / 1000 + 3
        env = dict(os.environ, QT_QPA_PLATFORM="offscreen")
        subprocess.run([str(APP), "--config", str(cfg), "--log-dir", d, "--duration", f"{total:.1f}"],
                       env=env, check=True, capture_output=True)
        events = []
        for f in Path(d).glob("events-*.jsonl"):
            events += [json.loads(l) for l in f.read_text().splitlines() if l]
    first = next(e["ms"] for e in events if e["type"] == "command_received") - int(lines[0].split()[0])
    if task == "cell12":
        done = [e for e in events if e["type"] == "item_selected" and e.get("screen") == "main"]
        ok = bool(done) and done[0]["index"] == 11
    else:
        done = [e for e in events if e["type"] == "text_changed" and e.get("text") == "chest"]
        ok = bool(done)
    end = done[0]["ms"] if done else None
    commands = sum(1 for e in events if e["type"] == "command_received" and (end is None or e["ms"] <= end))
    discrete = sum(1 for e in events if e["type"] == "command_received" and e.get("command") != "cursorCoordinates"
                   and (end is None or e["ms"] <= end))
    selections = sum(1 for e in events if e["type"] == "item_selected" and (end is None or e["ms"] <= end))
    return {"method": method, "task": task, "ok": ok, "commands": commands, "discrete": discrete,
            "selections": selections, "seconds": (end - first) / 1000 if end else None}


def main():
    t9_rows = [0, 3, 6, 9]
    grid_rows = [0, 4, 8, 12]
    runs = []
    for task in ("cell12", "chest"):
        runs.append(run("Auto-scan 1 s, one switch", task, script_scan(task)))
        rows = grid_rows if task == "cell12" else t9_rows
        runs.append(run("Row/column scan 1 s, one switch", task, script_scan(task, rows),
                        extra='scan="row"'))
        runs.append(run("Step scanning, forward only (thesis protocol)", task, script_step(task)))
        runs.append(run("Step scanning, forward + back", task, script_step(task, True)))
        runs.append(run("Dwell 1 s (eye tracker only)", task, script_dwell(task),
                        extra=f'dwell="{DWELL_MS}" dwellRadius="60"'))
        runs.append(run("Cursor + switch (eye tracker + sip/puff)", task, script_cursor_switch(task)))
    print("| access method | task | commands (discrete) | selections | time, s | completed |")
    print("|---|---|---|---|---|---|")
    for r in runs:
        secs = f"{r['seconds']:.2f}" if r["seconds"] is not None else "-"
        task = "cell 12 of 4x4" if r["task"] == "cell12" else 'T9 "chest"'
        print(f"| {r['method']} | {task} | {r['commands']} ({r['discrete']}) | {r['selections']} | "
              f"{secs} | {'yes' if r['ok'] else 'NO'} |")
    return 0 if all(r["ok"] for r in runs) else 1


if __name__ == "__main__":
    sys.exit(main())
