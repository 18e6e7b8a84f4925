#!/usr/bin/python3
"""The elevation history at every wave gauge of a run against linear (Airy) theory, as an SVG.

    /usr/bin/python3 etc/plot/wave_gauges.py CASE OUT.svg [GAUGES_NAME]

Reads CASE/case.json (its "wave" section and the interfaceHeight function
named GAUGES_NAME, "gauges" by default) and CASE/output/history/<name>.csv.
One panel a gauge: numels' elevation (blue) and a cos(k x - omega t) with the
case's ramp (grey), from the time the wave's front, at the group velocity,
reaches the gauge. Plain Python, no plotting library. Bad input is one line
on stderr and exit 2.
"""
import csv
import json
import math
import sys
from pathlib import Path


def fail(message):
    print("wave_gauges.py: " + message, file=sys.stderr)
    sys.exit(2)


def wavenumber(omega, depth, g):
    k = omega * omega / g
    for _ in range(100):
        t = math.tanh(k * depth)
        k -= (g * k * t - omega * omega) / (g * t + g * k * depth * (1 - t * t))
    return k


def main():
    if len(sys.argv) < 3:
        fail("usage: wave_gauges.py CASE OUT.svg [GAUGES_NAME]")
    case = Path(sys.argv[1])
    name = sys.argv[3] if len(sys.argv) > 3 else "gauges"
    try:
        c = json.loads("\n".join(line for line in (case / "case.json").read_text().splitlines()
                                 if not line.strip().startswith("//")))
    except (OSError, ValueError) as e:
        fail(f"cannot read {case / 'case.json'}: {e}")
    wave = c.get("wave") or fail("the case has no wave section")
    g = math.sqrt(sum(x * x for x in c["physics"]["gravity"]))
    depth, a = wave["depth"], 0.5 * wave["height"]
    if "period" in wave:
        omega = 2 * math.pi / wave["period"]
        k = wavenumber(omega, depth, g)
    else:
        k = 2 * math.pi / wave["wavelength"]
        omega = math.sqrt(g * k * math.tanh(k * depth))
    ramp = wave.get("ramp", 2 * math.pi / omega)
    cg = 0.5 * omega / k * (1 + 2 * k * depth / math.sinh(2 * k * depth))
    gauges = [f for f in c.get("output", {}).get("functions", []) if f.get("name") == name]
    if not gauges:
        fail(f"no function named {name} in case.json")
    xs = [p[0] for p in gauges[0]["points"]]
    history = case / "output" / "history" / (name + ".csv")
    try:
        rows = list(csv.reader(history.open()))
    except OSError:
        fail(f"no {history}: run the case first")
    t = [float(r[0]) for r in rows[1:]]
    width, height, left = 900, 70, 70
    tmax = t[-1] if t else 1.0

    def px(ti):
        return left + (width - left - 10) * ti / tmax

    def py(eta, j):
        return 20 + j * height + height / 2 - eta / (2.2 * a) * height

    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{40 + len(xs) * height}" '
           'font-family="sans-serif" font-size="11">',
           f'<text x="{left}" y="14">elevation at each gauge: numels (blue), Airy theory (grey); '
           f'a = {a:g} m, T = {2 * math.pi / omega:.4g} s, panel height 2.2 a</text>']
    for j, x in enumerate(xs):
        eta = [float(r[j + 1]) for r in rows[1:]]
        theory = []
        for ti in t:
            if ti < x / cg:
                continue
            r = 1.0 if ti >= ramp else 0.5 * (1 - math.cos(math.pi * ti / ramp))
            theory.append((ti, r * a * math.cos(k * x - omega * ti)))
        out.append(f'<text x="4" y="{py(0, j) + 4:.1f}">x = {x:.3g} m</text>')
        out.append(f'<line x1="{left}" x2="{width - 10}" y1="{py(0, j):.1f}" y2="{py(0, j):.1f}" stroke="#ddd"/>')
        out.append('<polyline fill="none" stroke="#999" stroke-width="1" points="' +
                   " ".join(f"{px(ti):.1f},{py(e, j):.1f}" for ti, e in theory) + '"/>')
        out.append('<polyline fill="none" stroke="#1f5fbf" stroke-width="1" points="' +
                   " ".join(f"{px(ti):.1f},{py(e, j):.1f}" for ti, e in zip(t, eta)) + '"/>')
    out.append(f'<text x="{width - 60}" y="{30 + len(xs) * height}">t to {tmax:.3g} s</text></svg>')
    Path(sys.argv[2]).write_text("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
