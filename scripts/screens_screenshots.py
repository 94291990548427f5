#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Screenshots of every patient screen in both themes for docs/screens/ (offscreen platform).

Each shot runs the real quadrobot executable with a small configuration and a ScriptedInput
script, takes the PNGs that --screenshots writes after every event, and keeps the last one
as docs/screens/<name>-<theme>.png.

Usage: scripts/screens_screenshots.py [build/dev/bin/quadrobot]
"""
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
APP = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "build/dev/bin/quadrobot"
OUT = ROOT / "docs/screens"
CFG = ROOT / "config"

SCREENS = f"""
        <screen id="main" type="ItemSelector" list="{CFG}/lists/main.xml" {{extra}}/>
        <screen id="yesno" type="YesNoSelector" questions="Are you in pain?" {{extra}}/>
        <screen id="body" type="CustomList" list="{CFG}/lists/bodymap.xml" {{extra}}/>
        <screen id="t9" type="TextInput" layout="{CFG}/layouts/t9.xml" exit="main" {{extra}}/>
        <screen id="qwerty" type="TextInput" layout="{CFG}/layouts/qwerty.xml" exit="main"
                deleteAfterLastKey="true" {{extra}}/>
        <screen id="lt" type="TextInput" layout="{CFG}/layouts/qwerty-lt.xml" exit="main" {{extra}}/>
        <screen id="objects" type="ObjectSelector" title="Objects on the table" {{extra}}/>
        <screen id="toobjects" type="YesNoSelector" questions="Show the objects?" next="objects"/>
"""

CONFIG = """<?xml version="1.0"?>
<quadrobot version="1">
    <style theme="{theme}" fontSize="44" fullScreen="false"/>
    <handlers>
        {handlers}
        <handler plugin="ScriptedInput" id="device">
            <param name="commands" value="{commands}"/>
            <param name="startDelay" value="600"/>
        </handler>
    </handlers>
    <fuser plugin="NaiveFuser"/>
    <screens start="{start}">{screens}
    </screens>
</quadrobot>
"""

# name: (start screen, commands, screen attributes, extra handlers[, event of the PNG to keep])
SHOTS = {
    "itemselector": ("main", "200 moveForward; 200 moveForward; 200 moveForward; 200 moveForward; "
                     "200 moveForward; 200 moveForward", "", ""),
    "itemselector-rowscan": ("main", "200 moveForward; 200 moveForward", 'scan="row"', ""),
    "yesno": ("yesno", "200 moveForward", "", ""),
    "bodymap": ("body", "200 moveForward; 200 moveForward; 200 moveForward", "", ""),
    "textinput-t9": ("t9", "200 moveForward; 100 selectCurrent; 100 selectCurrent; "
                     "100 selectCurrent; 200 moveForward; 200 moveForward; 100 selectCurrent; "
                     "100 selectCurrent", "", ""),
    "textinput-qwerty-delete-replaced": ("qwerty", "200 moveForward; 200 moveForward; "
                                         "100 selectCurrent", "", ""),
    "textinput-lt": ("lt", "200 moveForward; 200 moveForward; 200 moveForward; 100 selectCurrent; "
                     "200 moveForward", "", ""),
    # The recorder grabs 120 ms after item_current: with a 300 ms dwell that is 40 % progress.
    "textinput-dwell": ("qwerty", "300 cursorCoordinates 380 500", 'dwell="300"', "",
                        "item_current"),
    "textinput-undo": ("qwerty", "200 moveForward; 100 selectCurrent", 'undoCommand="moveBackward"', ""),
    "objectselector-empty": ("toobjects", "200 selectCurrent; 400 moveForward", "", "",
                             "screen_shown-objects"),
    "alert-device-missing": ("main", "200 moveForward",
                             "", '<handler plugin="EyeTribe" id="eyetracker"/>'),
}


def main():
    OUT.mkdir(parents=True, exist_ok=True)
    for theme in ("default", "high-contrast"):
        for name, (start, commands, extra, handlers, *pick) in SHOTS.items():
            with tempfile.TemporaryDirectory() as d:
                cfg = Path(d, "quadrobot.xml")
                cfg.write_text(CONFIG.format(theme=theme, commands=commands, start=start,
                                             handlers=handlers,
                                             screens=SCREENS.format(extra=extra)))
                shots = Path(d, "shots")
                env = dict(os.environ, QT_QPA_PLATFORM="offscreen")
                subprocess.run([str(APP), "--config", str(cfg), "--log-dir", d, "--screenshots",
                                str(shots), "--duration", "3.5"], env=env, check=True,
                               capture_output=True)
                pngs = sorted(p for p in shots.glob("*.png") if not pick or pick[0] in p.name)
                if not pngs:
                    print(f"{name}-{theme}: no screenshot", file=sys.stderr)
                    continue
                target = OUT / f"{name}-{theme}.png"
                shutil.copy(pngs[-1], target)
                print(target.relative_to(ROOT))
    return 0


if __name__ == "__main__":
    sys.exit(main())
