#!/usr/bin/python3
"""The verification report of numels: a Markdown table of every asserted quantity
against its tolerance, and the figures the tests recorded, as PNG files.

    /usr/bin/python3 etc/plot/verification_report.py REPORT_DIR [--junit CTEST.xml]
        [--figure PNG CAPTION]... [--title TEXT]

Reads REPORT_DIR/gtest/*.json (GoogleTest's --gtest_output=json of the
verification tests) and, if given, CTest's JUnit file (which also lists tests
that crashed before GoogleTest could write its file). The tests write what they
check with recordMeasure and recordCurve (tests/verification/Record.hpp), as the
properties "measure.N" and "curve.N". Writes REPORT_DIR/verification.md, one
PNG per figure name, and prints the table. --figure adds a PNG made elsewhere
(in REPORT_DIR) to the report. etc/verification-report.sh runs all of it.

How a figure is drawn is set in FIGURES below; a figure name not listed there
is drawn on linear axes with its name as title.
"""
import argparse
import json
import math
import sys
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt


@dataclass
class Figure:
    title: str
    xlabel: str
    ylabel: str
    logx: bool = False
    logy: bool = False
    # Reference slopes on log-log axes: (order, label prefix of the curve the line starts from; "" = the first).
    slopes: tuple = ()


FIGURES = {
    "alphaTransportE1": Figure("Alpha transport: shape error E1 against the cell size",
                               "h = 1/n [m]", "E1 [m$^2$]", True, True, ((1, ""),)),
    "rayleighTaylorTips": Figure("Rayleigh–Taylor (He et al. 1999, At = 0.5, Re = 256): bubble and spike tips",
                                 "t* = t sqrt(g/W)", "y / 4W"),
    "skewedCavityLineAB": Figure("Skewed cavity (45°, Re = 100): u along A-B",
                                 "distance from A along A-B [m]", "u / U$_{lid}$"),
    "skewedCavityRms": Figure("Skewed cavity: u RMS against Erturk & Dursun (2007) on A-B",
                              "h = 1/n [m]", "RMS of u / U$_{lid}$", True, True, ((2, "overRelaxed"),)),
    "skewedCavityPsiMin": Figure("Skewed cavity: primary vortex strength ψ_min against the cell size",
                                 "h = 1/n [m]", "$\\psi_{min}$ [m$^2$/s]", logx=True),
    "sloshingElevation": Figure("Sloshing, first mode: (h_left − h_right)/2 at the end walls",
                                "t [s]", "elevation [m]"),
    "taylorGreenSpace": Figure("Taylor–Green vortex: error against the exact solution",
                               "h = 1/n [m]", "relative RMS error of U", True, True, ((2, ""),)),
    "taylorGreenTime": Figure("Taylor–Green vortex: self-convergence in time",
                              "$\\Delta t$ [s]", "relative RMS of U($\\Delta t$) − U($\\Delta t$/2)", True, True,
                              ((1, "Euler"), (2, "CrankNicolson"))),
}

COMPARE = {"<": lambda a, b: a < b, "<=": lambda a, b: a <= b, ">": lambda a, b: a > b, ">=": lambda a, b: a >= b}


@dataclass
class Test:
    name: str            # Suite.Test
    executable: str
    status: str = "not run"   # passed, failed, not run
    time: float = 0.0
    failures: list = field(default_factory=list)
    measures: list = field(default_factory=list)
    curves: list = field(default_factory=list)


def numbered(properties, prefix):
    """The values of properties "prefix.N", in the order of N, parsed from JSON."""
    keys = sorted((k for k in properties if k.startswith(prefix + ".")), key=lambda k: int(k.split(".", 1)[1]))
    return [json.loads(properties[k]) for k in keys]


def read_gtest(folder):
    tests = {}
    for path in sorted(folder.glob("*.json")):
        executable = path.stem.rsplit("_", 1)[0] if path.stem.rsplit("_", 1)[-1].isdigit() else path.stem
        with open(path) as f:
            data = json.load(f)
        for suite in data.get("testsuites", []):
            for case in suite.get("testsuite", []):
                if case.get("result") == "SKIPPED" or case.get("status") == "NOTRUN":
                    continue
                name = f"{case['classname']}.{case['name']}"
                t = Test(name, executable)
                t.failures = [f["failure"] for f in case.get("failures", [])]
                t.status = "failed" if t.failures else "passed"
                t.time = float(case.get("time", "0s").rstrip("s"))
                t.measures = numbered(case, "measure")
                t.curves = numbered(case, "curve")
                tests[name] = t
    return tests


def merge_junit(tests, junit):
    """CTest's verdict wins: it also knows of crashes and timeouts. Returns the
    test names in CTest's order (the order of declaration)."""
    order = []
    for case in ET.parse(junit).getroot().iter("testcase"):
        name = case.get("name")
        order.append(name)
        t = tests.setdefault(name, Test(name, "(no result file)"))
        if case.find("failure") is not None or case.get("status") == "fail":
            t.status = "failed"
            if not t.failures:
                out = case.findtext("system-out") or ""
                t.failures = ["no GoogleTest result (crash or timeout)\n" + out[-2000:]]
        elif case.find("skipped") is not None or case.get("status") in ("notrun", "disabled"):
            t.status = "not run"
        else:
            t.status = "passed" if t.status != "failed" else t.status
        if case.get("time"):
            t.time = float(case.get("time"))
    return order


def measure_passes(m):
    v, tol = m["value"], m["tolerance"]
    if v is None or tol is None or math.isnan(v) or math.isnan(tol):
        return False
    return COMPARE[m["comparison"]](v, tol)


def fmt(x):
    return "nan" if x is None else f"{x:.4g}"


def rows_of(tests):
    rows = []
    for t in tests:
        for m in t.measures:
            rows.append((t.name, m["name"], fmt(m["value"]), f"{m['comparison']} {fmt(m['tolerance'])}",
                         m["reference"], "pass" if measure_passes(m) else "FAIL"))
    return rows


HEADER = ("test", "quantity", "value", "tolerance", "reference", "result")


def markdown_table(header, rows):
    def cell(s):
        return str(s).replace("|", "\\|")
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(cell(c) for c in r) + " |" for r in rows]
    return "\n".join(lines)


def text_table(header, rows):
    widths = [max(len(str(r[i])) for r in [header] + rows) for i in range(len(header))]
    line = lambda r: "  ".join(str(c).ljust(w) for c, w in zip(r, widths)).rstrip()
    return "\n".join([line(header), line(["-" * w for w in widths])] + [line(r) for r in rows])


def plot(name, curves, folder):
    spec = FIGURES.get(name, Figure(name, "x", "y"))
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for test, c in curves:
        if c["kind"] == "reference":
            ax.plot(c["x"], c["y"], "ko", mfc="none", label=c["label"])
        else:
            ax.plot(c["x"], c["y"], "o-" if len(c["x"]) < 30 else "-", ms=4, label=c["label"])
    if spec.logx:
        ax.set_xscale("log")
    if spec.logy:
        ax.set_yscale("log")
    for (order, prefix), style in zip(spec.slopes, ("--", ":", "-.")):
        anchor = next((c for _, c in curves if c["kind"] == "computed" and c["label"].startswith(prefix)
                       and len(c["x"]) > 1), None)
        if anchor is None:
            continue
        x0, y0 = min(zip(anchor["x"], anchor["y"]))
        x1 = max(anchor["x"])
        y1 = y0 * (x1 / x0) ** order
        ax.plot([x0, x1], [0.7 * y0, 0.7 * y1], "k", ls=style, lw=0.8, label=f"slope {order}")
    ax.set_title(spec.title, fontsize=10)
    ax.set_xlabel(spec.xlabel)
    ax.set_ylabel(spec.ylabel)
    ax.grid(True, which="both", lw=0.3, alpha=0.5)
    ax.legend(fontsize=7)
    fig.tight_layout()
    png = folder / f"{name}.png"
    fig.savefig(png, dpi=110)
    plt.close(fig)
    return png, spec.title


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("report", type=Path)
    ap.add_argument("--junit", type=Path)
    ap.add_argument("--figure", nargs=2, action="append", default=[], metavar=("PNG", "CAPTION"))
    ap.add_argument("--title", default="numels verification report")
    args = ap.parse_args()

    tests = read_gtest(args.report / "gtest")
    order = merge_junit(tests, args.junit) if args.junit and args.junit.exists() else []
    rank = {name: i for i, name in enumerate(order)}
    tests = sorted(tests.values(), key=lambda t: (rank.get(t.name, len(rank)), t.executable, t.name))
    rows = rows_of(tests)

    figures = {}
    for t in tests:
        for c in t.curves:
            figures.setdefault(c["figure"], []).append((t.name, c))
    pngs = [plot(name, curves, args.report) for name, curves in figures.items()]
    pngs += [(args.report / png, caption) for png, caption in args.figure]

    failed = [t for t in tests if t.status != "passed"]
    failing_measures = sum(r[-1] == "FAIL" for r in rows)
    md = [f"# {args.title}", ""]
    md.append(f"{len(tests)} tests, {len(tests) - len(failed)} passed; "
              f"{len(rows)} measures, {len(rows) - failing_measures} within tolerance.")
    md += ["", "## Measures", "",
           "Each quantity a verification test asserts, with the bound it is held to "
           "(the test's EXPECT; the tolerance column reads *value must be ...*).", "",
           markdown_table(HEADER, rows), "", "## Tests", ""]
    md.append(markdown_table(("test", "executable", "result", "time [s]", "measures"),
                             [(t.name, t.executable, t.status, f"{t.time:.1f}", len(t.measures)) for t in tests]))
    for t in failed:
        md += ["", f"### {t.name}: {t.status}", "", "```"] + [f.rstrip() for f in t.failures] + ["```"]
    if pngs:
        md += ["", "## Figures", ""]
        for png, caption in pngs:
            md += [f"![{caption}]({png.name})", "", f"*{caption}* (`{png.name}`)", ""]
    (args.report / "verification.md").write_text("\n".join(md) + "\n")

    print(text_table(HEADER, rows))
    print()
    for t in failed:
        print(f"{t.status}: {t.name}")
    print(f"{len(tests)} tests, {len(failed)} not passed; {len(rows)} measures, {failing_measures} outside tolerance")
    print(f"report: {args.report / 'verification.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
