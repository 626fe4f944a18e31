#!/usr/bin/env python3
"""Side-by-side table of bfsi and OpenFOAM on Schaefer-Turek 2D-2 (run folder of schaefer_turek_vs_openfoam.sh).

usage: schaefer_turek_compare.py WORK_DIR

bfsi: WORK/bfsi/summary.json (its "periodic" figures: window, cd_max, cl_max, strouhal, probe pressures
half a period after the last c_L maximum) and WORK/time.bfsi. OpenFOAM: WORK/openfoam/postProcessing/
{forceCoeffs/0/coefficient.dat, pressureProbes/0/p}, WORK/openfoam/log.checkMesh and WORK/time.openfoam;
its figures are taken over the last third of its run the same way. dp is printed as dp / (rho U_mean^2).
Python standard library only.
"""
import json
import math
import re
import sys
from pathlib import Path

RANGES = {"cd_max": (3.22, 3.24), "cl_max": (0.99, 1.01), "st": (0.295, 0.305), "dp": (2.46, 2.50)}
RHO_U2_BFSI = 1.22498 * 6.8058 ** 2  # the case's free-stream density and U_mean


def time_v(path):
    wall, rss = float("nan"), float("nan")
    if not path.exists():
        return wall, rss
    for line in path.read_text().splitlines():
        if "Elapsed (wall clock) time" in line:
            parts = [float(x) for x in line.split(": ", 1)[1].strip().split(":")]
            wall = parts[-1] + 60 * parts[-2] + (3600 * parts[-3] if len(parts) > 2 else 0)
        elif "Maximum resident set size" in line:
            rss = int(line.split(":")[1]) / 1024.0
    return wall, rss


def columns(path):
    rows = []
    for line in path.read_text().splitlines():
        if line.startswith("#") or not line.strip():
            continue
        rows.append([float(x) for x in line.replace("(", " ").replace(")", " ").split()])
    return list(zip(*rows))


def extreme(t, y, sign):
    k = max(range(len(y)), key=lambda i: sign * y[i])
    if 0 < k < len(y) - 1:
        a, b, c = y[k - 1], y[k], y[k + 1]
        curv = a - 2 * b + c
        if curv != 0:
            return b - 0.125 * (c - a) ** 2 / curv
    return y[k]


def maxima(t, y):
    out = []
    for i in range(1, len(y) - 1):
        if y[i] > y[i - 1] and y[i] >= y[i + 1]:
            a, b, c = y[i - 1], y[i], y[i + 1]
            curv = a - 2 * b + c
            shift = 0.5 * (a - c) / curv if curv != 0 else 0.0
            out.append(t[i] + shift * (t[i + 1] - t[i]))
    return out


def interpolate(t, y, at):
    for i in range(1, len(t)):
        if t[i] >= at:
            w = (at - t[i - 1]) / (t[i] - t[i - 1])
            return (1 - w) * y[i - 1] + w * y[i]
    return y[-1]


def openfoam_figures(foam):
    coeff = columns(foam / "postProcessing/forceCoeffs/0/coefficient.dat")
    t, cd, cl = coeff[0], coeff[1], coeff[3]
    start = t[-1] * 2.0 / 3.0
    k0 = next(i for i, x in enumerate(t) if x >= start)
    tw, cdw, clw = t[k0:], cd[k0:], cl[k0:]
    peaks = maxima(tw, clw)
    f = (len(peaks) - 1) / (peaks[-1] - peaks[0]) if len(peaks) > 1 else float("nan")
    fig = {"cells": None, "cd_max": extreme(tw, cdw, 1), "cl_max": extreme(tw, clw, 1), "st": f * 0.1 / 1.0,
           "dp": float("nan"), "periods": len(peaks)}
    probes = foam / "postProcessing/pressureProbes/0/p"
    if probes.exists() and len(peaks) > 1:
        pt, p0, p1 = columns(probes)[:3]
        t0 = [x for x in peaks if x + 0.5 / f <= pt[-1]][-1]
        fig["dp"] = interpolate(pt, p0, t0 + 0.5 / f) - interpolate(pt, p1, t0 + 0.5 / f)  # rho U^2 = 1
    log = foam / "log.checkMesh"
    if log.exists():
        m = re.search(r"^\s+cells:\s+(\d+)", log.read_text(), re.M)
        fig["cells"] = int(m.group(1)) if m else None
    return fig


def bfsi_figures(run):
    s = json.loads((run / "summary.json").read_text())
    p = s["periodic"]
    fig = {"cells": s["cells"], "cd_max": p.get("cd_max", float("nan")), "cl_max": p.get("cl_max", float("nan")),
           "st": p.get("strouhal", float("nan")), "dp": float("nan"), "periods": p.get("periods", 0)}
    half = p.get("half_period_after_cl_max")
    if half:
        pressures = half["probe_pressures"]
        fig["dp"] = (pressures[0] - pressures[1]) / RHO_U2_BFSI
    return fig


def main():
    work = Path(sys.argv[1])
    rows = {"bfsi": bfsi_figures(work / "bfsi")}
    times = {"bfsi": time_v(work / "time.bfsi")}
    if (work / "openfoam/postProcessing/forceCoeffs/0/coefficient.dat").exists():
        rows["OpenFOAM"] = openfoam_figures(work / "openfoam")
        times["OpenFOAM"] = time_v(work / "time.openfoam")
    print(f"{'code':10s} {'cells':>7s} {'c_D,max':>8s} {'c_L,max':>8s} {'St':>7s} {'dp/rhoU2':>8s} {'periods':>7s} "
          f"{'wall s':>8s} {'MiB':>6s}")
    for name, f in rows.items():
        wall, rss = times[name]
        print(f"{name:10s} {f['cells'] or 0:7d} {f['cd_max']:8.4f} {f['cl_max']:8.4f} {f['st']:7.4f} {f['dp']:8.4f} "
              f"{f['periods']:7d} {wall:8.1f} {rss:6.1f}")
    print("published  " + "  ".join(f"{k} {lo}-{hi}" for k, (lo, hi) in RANGES.items()))
    for name, f in rows.items():
        inside = [k for k, (lo, hi) in RANGES.items() if lo <= f[k] <= hi]
        print(f"{name}: inside the published range: {', '.join(inside) or 'none'}")
    if "OpenFOAM" in times and not math.isnan(times["bfsi"][0]):
        print(f"ratio (OpenFOAM wall time / bfsi wall time, same simulated time): "
              f"{times['OpenFOAM'][0] / times['bfsi'][0]:.2f}")


if __name__ == "__main__":
    main()
