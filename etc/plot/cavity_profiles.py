#!/usr/bin/python3
"""Centreline profiles of a cavity run against Ghia, Ghia & Shin (1982), as a PNG.

    /usr/bin/python3 etc/plot/cavity_profiles.py RE OUT.png CASE_OUTPUT [LABEL] [CASE_OUTPUT [LABEL] ...]

CASE_OUTPUT is a run's output folder with the lineSample folders
verticalCentreline and horizontalCentreline (cases/cavity writes both).
"""
import csv
import glob
import sys
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

REFERENCE_DATA = Path(__file__).resolve().parents[2] / "tests" / "verification" / "data"


def table(name):
    with open(REFERENCE_DATA / name) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


class PlotError(Exception):
    pass


def last(folder):
    files = glob.glob(str(folder / "*_*.csv"))
    if not files:
        raise PlotError(f"{folder}: no lineSample files (the case needs the lineSample \"{folder.name}\")")
    return max(files, key=lambda s: float(s.rsplit("_", 1)[1][:-4]))


def column(rows, name, file):
    if rows and name not in rows[0]:
        raise PlotError(f"{file}: no column \"{name}\" (it has: {', '.join(rows[0])}); sample \"U\" in the lineSample")
    return [float(r[name]) for r in rows]


def sample(folder):
    file = last(folder)
    with open(file) as f:
        return file, list(csv.DictReader(f))


def main():
    if len(sys.argv) < 4:
        raise PlotError("usage: cavity_profiles.py RE OUT.png CASE_OUTPUT [LABEL] [CASE_OUTPUT [LABEL] ...]")
    re, png = sys.argv[1], sys.argv[2]
    if re not in ("100", "1000"):
        raise PlotError(f"RE {re}: Ghia et al.'s tables here are for Re = 100 and 1000")
    runs = sys.argv[3:]
    fig, (au, av) = plt.subplots(1, 2, figsize=(9, 4))
    for i in range(0, len(runs), 2):
        out = Path(runs[i])
        label = runs[i + 1] if i + 1 < len(runs) else out.parent.name
        vfile, vert = sample(out / "verticalCentreline")
        hfile, hori = sample(out / "horizontalCentreline")
        au.plot(column(vert, "U_x", vfile), column(vert, "y [m]", vfile), label=label)
        av.plot(column(hori, "x [m]", hfile), column(hori, "U_y", hfile), label=label)
    gu = table("ghia1982_table1_u_vertical_centreline.csv")
    gv = table("ghia1982_table2_v_horizontal_centreline.csv")
    au.plot([float(r["u_Re" + re]) for r in gu], [float(r["y"]) for r in gu], "ko", mfc="none", label="Ghia et al. 1982")
    av.plot([float(r["x"]) for r in gv], [float(r["v_Re" + re]) for r in gv], "ko", mfc="none", label="Ghia et al. 1982")
    au.set_xlabel("u / U (x = 0.5)")
    au.set_ylabel("y / L")
    av.set_xlabel("x / L")
    av.set_ylabel("v / U (y = 0.5)")
    au.set_title(f"Re = {re}")
    av.set_title(f"Re = {re}")
    au.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(png, dpi=110)


if __name__ == "__main__":
    try:
        main()
    except PlotError as e:
        print(f"cavity_profiles.py: {e}", file=sys.stderr)
        sys.exit(2)
