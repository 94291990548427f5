#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Commands and time per access method for the thesis 5.2 tasks (docs/screens.md).

Runs the real quadrobot executable (offscreen) once per access method and task, driven by a
ScriptedInput device that behaves like the device model below, and computes the number of
commands and the input time from the JSON-lines event stream (docs/events.md):
  time = ms of the event that completes the task - task start, where the task starts when
  the device starts playing (ms of the first command_received minus its scripted delay: the
  first scan step, the first gaze move...), the highlight then being on the first item.
Tasks: select cell 12 of the 4x4 picture grid (item_selected index 11 on "main"), type
"chest" on the T9 keyboard (text_changed with text "chest"), and select "Milk" on the "Drinks"
picture board that the main grid's "Drinks" opens (two selections; item_selected "Milk" with
list_path ["Drinks"]).

Nothing about the screens is a constant here. Before planning, the script reads the list and
layout files it runs against (the grid's rows and columns, which key types which letter) and
asks the real app for the rest (a "probe" run per screen): the navigation order and item
names (a forward walk until the highlight wraps), the rows of row scanning (a forward walk
with scan="row"), and where each item is on the screen (the pointer swept across the window
left-to-right, right-to-left and bottom-up; the points all three sweeps give to one item are
inside it). A sub-board is probed the same way after the selections that open it. A
file and the app disagreeing (a key the layout has that the app does not show), or a task
that does not complete, is an error: the script exits 1.

Usage: scripts/screens_benchmark.py [--app build/dev/bin/quadrobot] [--config-dir config]
                                    [--quick] [--plan-only]
  --quick      every device time divided by 5 (a check that the plans still complete, for CI;
               the times it prints are not the benchmark's)
  --plan-only  probe and plan, print the plans, run no task
"""
import argparse
import dataclasses
import json
import os
import re
import socket
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


class BenchmarkError(Exception):
    """The files, the app and the plan disagree: the benchmark cannot be trusted."""


@dataclasses.dataclass(frozen=True)
class DeviceModel:
    """Device models (ms). Each is an assumption, stated in docs/screens.md."""
    scan_ms: int = 1000        # auto-scan rate "scan at 1 s"
    reaction_ms: int = 500     # a scanning user presses the switch this long after the highlight
    tap_ms: int = 500          # repeated presses of one switch (T9 multi-tap)
    step_ms: int = 1078        # step scanning pace: thesis table A.1 sip/puff 12.94 s / 12 actions
    gaze_move_ms: int = 400    # saccade + settling on a new target
    gaze_sample_ms: int = 100  # gaze samples sent while fixating (10 Hz; jitter +-15 px)
    dwell_ms: int = 1000       # "dwell at 1 s"
    dwell_margin_ms: int = 150  # the gaze stays this much longer than the dwells it waits for

    def quick(self, factor=5):
        """Faster for CI. The dwell stays at 600 ms and gaze samples 50 ms apart (fewer
        timers, less lateness added up), and the margin is 300 ms: it must exceed a loaded
        machine's timer lateness (or the dwell does not complete before the gaze moves on: at
        150 ms the eye-tracker dwell task failed at load 6-12) and stay below the dwell minus
        that lateness (a gaze that stays on the spot of a selection that opened a sub-board
        must not also dwell-select the new item there)."""
        f = lambda v: max(1, v // factor)
        return DeviceModel(f(self.scan_ms), f(self.reaction_ms), f(self.tap_ms), f(self.step_ms),
                           f(self.gaze_move_ms), max(50, f(self.gaze_sample_ms)),
                           max(600, f(self.dwell_ms)), max(300, self.dwell_margin_ms))


# --- what the files say ----------------------------------------------------------------------

@dataclasses.dataclass
class ListFile:
    rows: int
    columns: int
    names: list  # the top-level items in file order


def read_list(path):
    root = ET.parse(path).getroot()
    names = [item.get("name", "") for item in root.findall("item")]
    return ListFile(int(root.get("rows", "0")), int(root.get("columns", "0")), names)


def read_sub_list(path, name):
    """The item names of the board that item `name` of the list opens (its <item> children),
    or [] when it opens none."""
    item = next((i for i in ET.parse(path).getroot().findall("item") if i.get("name") == name),
                None)
    return [] if item is None else [i.get("name", "") for i in item.findall("item")]


@dataclasses.dataclass
class LayoutKey:
    label: str
    chars: str  # empty for action keys


def read_layout(path):
    """Keys in file order with the label the app shows (keyboardlayout.cpp: a text key without
    a label shows its characters; action keys' own labels are the app's, matched later)."""
    keys = []
    for row in ET.parse(path).getroot().findall("row"):
        for key in row.findall("key"):
            action = key.get("action", "text")
            chars = key.get("chars", "") if action == "text" else ""
            keys.append(LayoutKey(key.get("label") or chars, chars))
    return keys


def window_size():
    """The window size Main.qml opens with (the offscreen platform keeps it)."""
    qml = (ROOT / "qml/Main.qml").read_text()
    w = re.search(r"^\s*width:\s*(\d+)", qml, re.M)
    h = re.search(r"^\s*height:\s*(\d+)", qml, re.M)
    if not (w and h):
        raise BenchmarkError("qml/Main.qml: no width/height found for the pointer sweep")
    return int(w.group(1)), int(h.group(1))


# --- running the app ---------------------------------------------------------------------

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
        <screen id="keyboard" type="TextInput" layout="{layout}" exit="main"
                predictions="0" {extra}/>
        <screen id="main" type="ItemSelector" list="{list}" {extra}/>
        <screen id="confirm" type="YesNoSelector" next="main"/>
    </screens>
</quadrobot>
"""


class App:
    def __init__(self, exe, config_dir):
        # Absolute: the generated configuration lives in a temporary folder and the app
        # resolves relative paths against it.
        self.exe = exe.resolve()
        self.layout = config_dir.resolve() / "layouts/t9.xml"
        self.list = config_dir.resolve() / "lists/main.xml"
        for f in (exe, self.layout, self.list):
            if not f.exists():
                raise BenchmarkError(f"{f}: not found")

    def run(self, start, lines, extra=""):
        """Plays the script on screen `start`; returns the events. The run ends (the app's
        control channel "quit") once every scripted command has arrived and the app has had
        SETTLE_S to act on the last; --duration only bounds a run that hangs."""
        with tempfile.TemporaryDirectory() as d:
            script = Path(d, "script.txt")
            script.write_text("\n".join(lines) + "\n")
            cfg = Path(d, "quadrobot.xml")
            cfg.write_text(CONFIG.format(script=script, start=start, layout=self.layout,
                                         list=self.list, extra=extra))
            # Room for the timers' lateness (up to ~1 ms per command on a loaded machine),
            # which adds up over the probes' thousands of 2 ms steps.
            total = sum(int(l.split()[0]) for l in lines) / 1000 + 3 + len(lines) / 1000
            env = dict(os.environ, QT_QPA_PLATFORM="offscreen")
            err_path = Path(d, "stderr.txt")
            with open(err_path, "w") as err:
                p = subprocess.Popen([str(self.exe), "--config", str(cfg), "--log-dir", d,
                                      "--duration", f"{2 * total + 10:.1f}"], env=env,
                                     stdout=subprocess.DEVNULL, stderr=err)
                self._quit_when_played(p, Path(d), err_path, len(lines), total + 10)
                p.wait()
            if p.returncode != 0:
                raise BenchmarkError(f"quadrobot exited with {p.returncode}:\n"
                                     f"{err_path.read_text()[-2000:]}")
            events = self._events(Path(d))
        return events

    SETTLE_S = 0.5

    @staticmethod
    def _events(d):
        events = []
        for f in sorted(d.glob("events-*.jsonl")):
            events += [json.loads(l) for l in f.read_text().splitlines() if l.endswith("}")]
        return events

    def _quit_when_played(self, proc, d, err_path, commands, timeout_s):
        deadline = time.monotonic() + timeout_s
        while proc.poll() is None and time.monotonic() < deadline:
            time.sleep(0.2)
            if sum(e["type"] == "command_received" for e in self._events(d)) >= commands:
                time.sleep(self.SETTLE_S)
                break
        channel = re.search(r"command channel (\S+)", err_path.read_text())
        if proc.poll() is None and channel:
            try:
                with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as c:
                    c.settimeout(5)
                    c.connect(channel.group(1))
                    c.sendall(b"quit\n")
                    c.recv(200)
            except OSError:
                pass  # the app ends at --duration instead


# --- what the app says (probes) -------------------------------------------------------------

@dataclasses.dataclass
class Board:
    """One screen as the app shows it."""
    screen: str
    names: list        # item names in navigation order (index = position)
    row_starts: list   # first index of each row of row scanning
    centres: dict      # index -> (x, y) in window coordinates

    @property
    def count(self):
        return len(self.names)


PROBE_STEP_MS = 2   # probe commands come this fast: the probe is not a user
SWEEP_PX = 32       # pointer sweep resolution (the smallest item is ~100 px across)


def after_prefix(events, screen, selections):
    """The events after the prefix's last item selection (the board it opened), or all."""
    if not selections:
        return events
    sel = [k for k, e in enumerate(events) if e["type"] == "item_selected"
           and e.get("screen") == screen]
    if len(sel) < selections:
        raise BenchmarkError(f"probe: the way into the sub-board of {screen!r} made "
                             f"{len(sel)} of {selections} selections")
    return events[sel[selections - 1] + 1:]


def walk(app, screen, extra="", prefix=(), selections=0):
    """The indices and names the highlight visits on forward steps until it wraps; `prefix`
    (commands that open a sub-board with `selections` item selections) is played first."""
    steps = 200
    events = app.run(screen, list(prefix) + [f"{PROBE_STEP_MS} moveForward"] * steps, extra)
    shown = next((e for e in events if e["type"] == "screen_shown" and e["screen"] == screen),
                 None)
    if shown is None:
        raise BenchmarkError(f"probe: screen {screen!r} was never shown")
    # A board shows with the highlight on its first item; a sub-board's first name is known
    # when the walk wraps to it.
    visited = [(0, None if prefix else shown.get("item", ""))]
    for e in after_prefix(events, screen, selections):
        if e["type"] == "item_current" and e["screen"] == screen:
            if e["index"] == 0 and len(visited) > 1:
                visited[0] = (0, e["item"])
                return visited
            visited.append((e["index"], e["item"]))
    raise BenchmarkError(f"probe: the highlight on {screen!r} did not wrap in {steps} steps")


def sweep_points(width, height, reverse, upward=False):
    ys = list(range(SWEEP_PX // 2, height, SWEEP_PX))
    for y in (reversed(ys) if upward else ys):
        xs = list(range(SWEEP_PX // 2, width, SWEEP_PX))
        for x in (reversed(xs) if reverse else xs):
            yield x, y


def sweep(app, screen, width, height, reverse, prefix=(), selections=0, upward=False):
    """{point: index the highlight is on after the pointer moved there}. A point between items
    leaves the highlight where it was, so one sweep alone gives it to a neighbour, and a point
    before the first item the sweep passes (a title above the board) to the first item."""
    points = list(sweep_points(width, height, reverse, upward))
    lines = [f"{PROBE_STEP_MS} cursorCoordinates {x} {y}" for x, y in points]
    events = after_prefix(app.run(screen, list(prefix) + lines), screen, selections)
    current, out, point = 0, {}, None
    for e in events:
        if e["type"] == "command_received" and e.get("command") == "cursorCoordinates":
            if point is not None:
                out[point] = current
            point = (round(e["x"]), round(e["y"]))
        elif e["type"] == "item_current" and e["screen"] == screen:
            current = e["index"]
    if point is not None:
        out[point] = current
    if len(out) != len(points):
        raise BenchmarkError(f"probe: {len(out)} of {len(points)} pointer moves arrived")
    return out


PROBE_MODEL_MS = 40  # the pace of the commands that open a sub-board for a probe


def probe(app, screen, via=None):
    """The board `screen` shows; `via` (a Task) is the way into a sub-board: its targets are
    selected first, by steps for the walk and the sweeps and by row scanning for the rows."""
    width, height = window_size()
    fast = DeviceModel(*([PROBE_MODEL_MS] * 7), 0)
    step_prefix = script_step(via, None, fast) if via else []
    row_prefix = script_row_scan(via, None, fast) if via else []
    n = sum(t[1] for t in via.targets) if via else 0
    order = walk(app, screen, prefix=step_prefix, selections=n)
    names = [name for _, name in sorted(order)]
    if sorted(i for i, _ in order) != list(range(len(order))):
        raise BenchmarkError(f"probe: {screen!r} visited {order}, not every index once")
    rows = [i for i, _ in walk(app, screen, 'scan="row"', prefix=row_prefix, selections=n)]
    # Inside an item the three sweeps agree; between items, left-to-right and right-to-left
    # give different neighbours; above the first row or below the last, the downward and the
    # upward sweep do.
    lr = sweep(app, screen, width, height, reverse=False, prefix=step_prefix, selections=n)
    rl = sweep(app, screen, width, height, reverse=True, prefix=step_prefix, selections=n)
    up = sweep(app, screen, width, height, reverse=False, prefix=step_prefix, selections=n,
               upward=True)
    inside = {}
    for p, i in lr.items():
        if rl.get(p) == i and up.get(p) == i:
            inside.setdefault(i, []).append(p)
    centres = {}
    for i in range(len(names)):
        pts = inside.get(i)
        if not pts:
            raise BenchmarkError(f"probe: no point of {screen!r} lies on item {i} ({names[i]})")
        centres[i] = (sum(x for x, _ in pts) / len(pts), sum(y for _, y in pts) / len(pts))
    return Board(screen, names, sorted(rows), centres)


# --- tasks and plans ---------------------------------------------------------------------

@dataclasses.dataclass
class Task:
    key: str          # "cell12", "chest"
    title: str
    screen: str
    targets: list     # [(index, taps)] or [(index, taps, board)] (a target on a sub-board)
    done: object      # events -> the completing event or None


def cell12_task(list_file, board):
    if list_file.rows * list_file.columns < 12 or len(list_file.names) < 12:
        raise BenchmarkError(f"main list: {list_file.rows}x{list_file.columns} with "
                             f"{len(list_file.names)} items has no cell 12")
    if board.names[:len(list_file.names)] != list_file.names:
        raise BenchmarkError(f"main list: the app shows {board.names}, the file has "
                             f"{list_file.names}")
    done = lambda ev: next((e for e in ev if e["type"] == "item_selected"
                            and e.get("screen") == "main"), None)
    return Task("cell12", f"cell 12 of {list_file.rows}x{list_file.columns}", "main",
                [(11, 1)], done)


def word_task(word, keys, board):
    """Multi-tap targets for `word`: the key whose characters hold each letter, found on the
    board by the label the layout gives it."""
    targets = []
    for ch in word:
        key = next((k for k in keys if ch in k.chars), None)
        if key is None:
            raise BenchmarkError(f"T9 layout: no key types {ch!r}")
        if key.label not in board.names:
            raise BenchmarkError(f"T9 layout: key {key.label!r} is not on the screen "
                                 f"(the app shows {board.names})")
        targets.append((board.names.index(key.label), key.chars.index(ch) + 1))
    done = lambda ev: next((e for e in ev if e["type"] == "text_changed"
                            and e.get("text") == word), None)
    return Task(word, f'T9 "{word}"', "keyboard", targets, done)


def opening_task(list_file, board, name):
    """The way into the board that item `name` of the main list opens: select it."""
    if name not in list_file.names or board.names[:len(list_file.names)] != list_file.names:
        raise BenchmarkError(f"main list: no item {name!r} (the app shows {board.names})")
    return Task("open", f'open "{name}"', "main", [(list_file.names.index(name), 1, board)],
                lambda ev: None)


def sub_board_task(list_file, sub_names, top, sub, name, item):
    """Select `item` on the board `name` opens: two selections, the second on the sub-board
    (probed through `opening_task`), whose highlight starts on its first item."""
    if item not in sub_names:
        raise BenchmarkError(f"main list: {name!r} opens no item {item!r} ({sub_names})")
    if sub.names[:len(sub_names)] != sub_names:
        raise BenchmarkError(f"main list: the {name!r} board shows {sub.names}, the file "
                             f"has {sub_names}")
    targets = opening_task(list_file, top, name).targets + [(sub_names.index(item), 1, sub)]
    done = lambda ev: next((e for e in ev if e["type"] == "item_selected"
                            and e.get("item") == item and e.get("list_path") == [name]), None)
    return Task("subboard", f'"{item}" on the "{name}" picture board', "main", targets, done)


def legs(task, board):
    """(board, index, taps, entered) per target: a target may name its own board (the
    sub-board the previous selection opened); entering a board puts the highlight on its
    first item (and row scanning back to choosing rows)."""
    prev = None
    for t in task.targets:
        b = t[2] if len(t) > 2 else board
        yield b, t[0], t[1], prev is not None and b is not prev
        prev = b


def script_scan(task, board, m):
    """Single switch, auto-scan: the user presses the switch when the target is highlighted."""
    lines, cur = [], 0
    for b, index, taps, entered in legs(task, board):
        cur = 0 if entered else cur
        lines += [f"{m.scan_ms} moveForward"] * ((index - cur) % b.count)
        lines.append(f"{m.reaction_ms} selectCurrent")
        lines += [f"{m.tap_ms} selectCurrent"] * (taps - 1)
        cur = index
    return lines


def script_row_scan(task, board, m):
    """Row/column scanning, simulating the AccessMethods state machine (forward: next row;
    select: enter it; forward past the row's end: back to choosing rows; after a selection
    scanning stays in the row)."""
    row, in_row, cur, lines = 0, False, 0, []
    for b, index, taps, entered in legs(task, board):
        rows = b.row_starts
        ends = rows[1:] + [b.count]
        if entered:
            row, in_row, cur = 0, False, 0
        target_row = max(r for r, s in enumerate(rows) if s <= index)
        while not (in_row and cur == index):
            if not in_row:
                if row == target_row:
                    lines.append(f"{m.reaction_ms} selectCurrent")
                    in_row, cur = True, rows[row]
                else:
                    lines.append(f"{m.scan_ms} moveForward")
                    row = (row + 1) % len(rows)
                    cur = rows[row]
            else:
                lines.append(f"{m.scan_ms} moveForward")
                if cur + 1 >= ends[row]:
                    in_row, cur = False, rows[row]
                else:
                    cur += 1
        lines.append(f"{m.reaction_ms} selectCurrent")
        lines += [f"{m.tap_ms} selectCurrent"] * (taps - 1)
    return lines


def script_step(task, board, m, backward=False):
    """Switch steps at the thesis sip/puff pace: forward only (the thesis protocol), or the
    shorter of forward/backward."""
    lines, cur = [], 0
    for b, index, taps, entered in legs(task, board):
        cur = 0 if entered else cur
        fwd = (index - cur) % b.count
        back = (cur - index) % b.count
        cmd, steps = ("moveForward", fwd) if fwd <= back or not backward else ("moveBackward", back)
        lines += [f"{m.step_ms} {cmd}"] * steps
        lines += [f"{m.step_ms} selectCurrent"] * taps
        cur = index
    return lines


def gaze(x, y, ms, phase, m):
    """Fixation samples for `ms` with +-15 px deterministic jitter."""
    out = []
    for i in range(max(1, ms // m.gaze_sample_ms)):
        dx = [0, 15, -10, 5, -15, 10][(i + phase) % 6]
        dy = [0, -8, 12, -15, 6, 3][(i + phase) % 6]
        out.append(f"{m.gaze_sample_ms} cursorCoordinates {x + dx:.0f} {y + dy:.0f}")
    return out


def script_dwell(task, board, m):
    lines = []
    for k, (b, index, taps, _) in enumerate(legs(task, board)):
        x, y = b.centres[index]
        lines.append(f"{m.gaze_move_ms} cursorCoordinates {x:.0f} {y:.0f}")
        # Keep looking for every tap (the dwell restarts after each selection) plus margin.
        lines += gaze(x, y, taps * m.dwell_ms + m.dwell_margin_ms, k, m)
    return lines


def script_cursor_switch(task, board, m):
    lines = []
    for b, index, taps, _ in legs(task, board):
        x, y = b.centres[index]
        lines.append(f"{m.gaze_move_ms} cursorCoordinates {x:.0f} {y:.0f}")
        lines.append(f"{m.reaction_ms} selectCurrent")
        lines += [f"{m.tap_ms} selectCurrent"] * (taps - 1)
    return lines


def methods(m):
    """(name, script maker, screen attributes)."""
    return [
        ("Auto-scan 1 s, one switch", script_scan, ""),
        ("Row/column scan 1 s, one switch", script_row_scan, 'scan="row"'),
        ("Step scanning, forward only (thesis protocol)", script_step, ""),
        ("Step scanning, forward + back", lambda t, b, mm: script_step(t, b, mm, True), ""),
        ("Dwell 1 s (eye tracker only)", script_dwell, f'dwell="{m.dwell_ms}" dwellRadius="60"'),
        ("Cursor + switch (eye tracker + sip/puff)", script_cursor_switch, ""),
    ]


def measure(app, method, task, lines, extra):
    events = app.run(task.screen, lines, extra)
    first = next(e["ms"] for e in events if e["type"] == "command_received") - int(lines[0].split()[0])
    end_event = task.done(events)
    if task.key == "cell12":
        ok = end_event is not None and end_event["index"] == 11
    else:
        ok = end_event is not None
    end = end_event["ms"] if end_event else None
    upto = lambda e: end is None or e["ms"] <= end
    commands = sum(1 for e in events if e["type"] == "command_received" and upto(e))
    discrete = sum(1 for e in events if e["type"] == "command_received" and upto(e)
                   and e.get("command") != "cursorCoordinates")
    selections = sum(1 for e in events if e["type"] == "item_selected" and upto(e))
    typed = [e.get("text") for e in events if e["type"] == "text_changed"]
    # What a failed run did instead: each selection and screen change at its time after the
    # first command, and when the script's last command was due.
    trail = [f"{(e['ms'] - first) / 1000:.2f}s {e['type']} {e.get('item', '')!r}"
             for e in events if e["type"] in ("item_selected", "screen_shown")]
    planned = sum(int(l.split()[0]) for l in lines[1:]) / 1000
    return {"method": method, "task": task.title, "ok": ok, "commands": commands,
            "trail": trail, "planned": planned,
            "discrete": discrete, "selections": selections,
            "seconds": (end - first) / 1000 if end else None,
            "typed": typed[-1] if typed else None}


# The picture-board task: an item on a sub-board of the main list.
SUB_BOARD, SUB_ITEM = "Drinks", "Milk"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("app", nargs="?", help="the quadrobot executable (also --app)")
    ap.add_argument("--app", dest="app_opt", type=Path)
    ap.add_argument("--config-dir", type=Path, default=ROOT / "config")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--plan-only", action="store_true")
    args = ap.parse_args(argv)
    exe = args.app_opt or (Path(args.app) if args.app else ROOT / "build/dev/bin/quadrobot")
    model = DeviceModel().quick() if args.quick else DeviceModel()
    try:
        app = App(Path(exe), args.config_dir)
        main_list = read_list(app.list)
        grid = probe(app, "main")
        t9 = probe(app, "keyboard")
        drinks = probe(app, "main", via=opening_task(main_list, grid, SUB_BOARD))
        tasks = [(cell12_task(main_list, grid), grid),
                 (word_task("chest", read_layout(app.layout), t9), t9),
                 (sub_board_task(main_list, read_sub_list(app.list, SUB_BOARD), grid, drinks,
                                 SUB_BOARD, SUB_ITEM), grid)]
        print(f"probed: main {grid.count} items, rows at {grid.row_starts}; "
              f"keyboard {t9.count} keys {t9.names}, rows at {t9.row_starts}; "
              f"{SUB_BOARD} {drinks.count} items {drinks.names}, rows at {drinks.row_starts}")
        runs = []
        for task, board in tasks:
            for name, maker, extra in methods(model):
                lines = maker(task, board, model)
                if args.plan_only:
                    cmds = [l.split()[1] for l in lines]
                    print(f"plan: {name} | {task.title}: {len(lines)} commands "
                          f"({sum(c != 'cursorCoordinates' for c in cmds)} discrete)")
                    continue
                runs.append(measure(app, name, task, lines, extra))
    except BenchmarkError as e:
        print(f"screens_benchmark: {e}", file=sys.stderr)
        return 1
    if args.plan_only:
        return 0
    if args.quick:
        print("(--quick: device times / 5; the times below are not the benchmark's)")
    print("| access method | task | commands (discrete) | selections | time, s | completed |")
    print("|---|---|---|---|---|---|")
    for r in runs:
        secs = f"{r['seconds']:.2f}" if r["seconds"] is not None else "-"
        done = "yes" if r["ok"] else f"NO (typed {r['typed']!r})" if r["typed"] else "NO"
        print(f"| {r['method']} | {r['task']} | {r['commands']} ({r['discrete']}) | "
              f"{r['selections']} | {secs} | {done} |")
    failed = [r for r in runs if not r["ok"]]
    for r in failed:
        print(f"screens_benchmark: {r['method']} | {r['task']} did not complete; script "
              f"{r['planned']:.2f}s long; what happened: {'; '.join(r['trail'])}",
              file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
