#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Plots exposure_sim CSV output with matplotlib (Debian: python3-matplotlib).

  plot_exposure.py lens-cap OUT.png CSV...   H_ct per frame, one line per CSV (fig. 5.11 style)
  plot_exposure.py sweep OUT.png CSV         shutter vs H_ct, one panel per thesis figure 5.8-5.10

Docs step only; no test depends on it. See docs/exposure.md for the commands.
"""
import csv
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")  # headless: no display on the build machine
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def lens_cap(out, paths, target=66.7, band=0.05 * 255.0, step=0.75):
    fig, (ax, ax2) = plt.subplots(2, 1, figsize=(8, 6.5), sharex=True,
                                  gridspec_kw={"height_ratios": [2, 1]})
    for path in paths:
        rows = read(path)
        name = rows[0]["controller"]
        t = [float(r["time_s"]) for r in rows]
        ax.plot(t, [float(r["hct"]) for r in rows], marker=".", label=name)
        ax2.semilogy(t, [float(r["shutter_ms"]) * 10 ** (float(r["gain_db"]) / 20) for r in rows],
                     marker=".", label=name)
    ax.axhspan(target - band, target + band, color="grey", alpha=0.2,
               label="target ±5% FS")
    ax.axhline(target, color="grey", lw=0.8)
    for a in (ax, ax2):
        a.axvline(step, color="k", ls=":", lw=0.8)
    ax.set_ylabel("H_ct (grey levels)")
    ax.set_ylim(0, 260)
    ax.set_title("Simulated lens-cap experiment (thesis 5.4.2, fig. 5.11), 6.66 Hz")
    ax.legend()
    ax2.set_ylabel("shutter x gain (ms)")
    ax2.set_xlabel("time (s); cap removed at 0.75 s")
    ax2.grid(True, which="both", lw=0.3)
    ax.grid(True, lw=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


def sweep(out, path):
    rows = read(path)
    series = defaultdict(lambda: defaultdict(list))
    order = []
    for r in rows:
        key = (r["figure"], r["series"])
        if key not in order:
            order.append(key)
        series[r["figure"]][r["series"]].append((float(r["shutter_ms"]), float(r["hct"])))
    titles = {"5.8": "fig. 5.8: scene luminance (f/4, 12 dB)",
              "5.9": "fig. 5.9: aperture (150 cd/m², 0 dB)",
              "5.10": "fig. 5.10: gain (150 cd/m², f/4)"}
    figures = ["5.8", "5.9", "5.10"]
    fig, axes = plt.subplots(1, 3, figsize=(13, 4), sharey=True)
    for ax, figure in zip(axes, figures):
        for fig_id, label in order:
            if fig_id != figure:
                continue
            pts = series[figure][label]
            ax.plot([p[0] for p in pts], [p[1] for p in pts], marker=".", label=label)
        ax.set_title(titles[figure])
        ax.set_xlabel("shutter (ms)")
        ax.grid(True, lw=0.3)
        ax.legend()
    axes[0].set_ylabel("H_ct (grey levels)")
    fig.tight_layout()
    fig.savefig(out, dpi=110)


def main(argv):
    if len(argv) >= 4 and argv[1] == "lens-cap":
        lens_cap(argv[2], argv[3:])
    elif len(argv) == 4 and argv[1] == "sweep":
        sweep(argv[2], argv[3])
    else:
        sys.stderr.write(__doc__)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
