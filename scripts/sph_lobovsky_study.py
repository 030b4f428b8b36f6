#!/usr/bin/env python3
"""Full-resolution Lobovsky et al. (2014) dam-break study of sph_nearshore.

  sph_lobovsky_study.py prepare OUT_DIR [--resolutions 60 120]
      writes OUT_DIR/lobovsky_H{N}.toml from sph_nearshore/cases/lobovsky_dambreak.toml
      with dp = H/N and gauges every 0.5 ms; run each with
      sph_nearshore OUT_DIR/lobovsky_H{N}.toml -o OUT_DIR/H{N}
  sph_lobovsky_study.py compare --wave-analysis PATH RUN_DIR [RUN_DIR ...] [--markdown FILE]
      water levels H1-H4 for t (g/H)^0.5 <= 6: ARMAE (the wave_analysis CLI) against
      each measured run, and their mean; the first pressure peak at sensor 1
      (magnitude and time) against the measured median peak.

The measured data are the copies under tests/sph/data/lobovsky_2014/ (README there).
Run with Debian's /usr/bin/python3 (numpy, netCDF4).
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

import numpy as np
import netCDF4

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = os.path.join(ROOT, "tests", "sph", "data", "lobovsky_2014")
CASE = os.path.join(ROOT, "sph_nearshore", "cases", "lobovsky_dambreak.toml")
H, G, RHO = 0.3, 9.81, 1000.0
TIME_SCALE = (H / G) ** 0.5  # t* = t (g/H)^0.5
RUNS = {"H1": ["H1_2"], "H2": ["H2_3", "H2_4"], "H3": ["H3_3", "H3_4"], "H4": ["H4_4", "H4_5"]}
TARGET = {"H1": 0.15, "H2": 0.15, "H3": 0.15, "H4": 0.20}


def prepare(args):
    os.makedirs(args.out, exist_ok=True)
    text = open(CASE).read()
    for n in args.resolutions:
        case = re.sub(r"^dp = .*$", "dp = %.10g" % (H / n), text, count=1, flags=re.M)
        case = re.sub(r"^gauge_interval = .*$", "gauge_interval = 0.0005", case, count=1, flags=re.M)
        path = os.path.join(args.out, "lobovsky_H%d.toml" % n)
        open(path, "w").write(case)
        print(path)


def lab(name):
    d = np.loadtxt(os.path.join(DATA, name + ".dat"), comments="#")
    keep = np.concatenate([[True], np.diff(d[:, 0]) > 0])
    return d[keep]


def armae_by_gauge(wave_analysis, run_dir, files):
    """ARMAE of the model water depth against one measured run per gauge."""
    with tempfile.TemporaryDirectory() as tmp:
        specs = []
        for gauge, name in files.items():
            d = lab(name)
            path = os.path.join(tmp, name + ".txt")
            np.savetxt(path, np.c_[d[:, 0] * TIME_SCALE, d[:, 1] * H])  # s, m
            specs += ["--text-gauge", "%s=%s" % (gauge, path)]
        cmd = [wave_analysis, os.path.join(run_dir, "gauges_elevation.nc"), *specs, "--variable",
               "water_depth", "--window", "0", "%.10g" % (6 * TIME_SCALE)]
        out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    result = json.loads(out)
    return {g["name"]: g["armae"] for g in result["gauges"]}


def pressure_peak(run_dir):
    p = netCDF4.Dataset(os.path.join(run_dir, "gauges_pressure.nc"))
    names = [str(s) for s in p["station_name"][:]]
    t = np.asarray(p["time"][:]) / TIME_SCALE
    s1 = np.asarray(p["pressure"][:, names.index("P1")]) / (RHO * G * H)
    window = (t > 2.0) & (t < 3.5)
    i = np.argmax(s1[window])
    measured = lab("sensor_1")
    mw = (measured[:, 0] > 2.0) & (measured[:, 0] < 3.5)
    j = np.argmax(measured[mw, 1])
    return s1[window][i], t[window][i], measured[mw, 1][j], measured[mw, 0][j]


def compare(args):
    lines = ["| run | dp | H1 | H2 | H3 | H4 | sensor 1 peak p/(rho g H) (measured) | t* of peak (measured) |",
             "|---|---|---:|---:|---:|---:|---:|---:|"]
    failed = False
    for run_dir in args.runs:
        per_run = {g: [] for g in RUNS}
        for k in range(2):
            files = {g: names[min(k, len(names) - 1)] for g, names in RUNS.items()}
            for g, score in armae_by_gauge(args.wave_analysis, run_dir, files).items():
                if k < len(RUNS[g]):
                    per_run[g].append(score)
        mean = {g: float(np.mean(v)) for g, v in per_run.items()}
        peak, t_peak, lab_peak, lab_t = pressure_peak(run_dir)
        attrs = netCDF4.Dataset(os.path.join(run_dir, "gauges_elevation.nc"))
        dp = attrs.getncattr("particle_spacing_m") if "particle_spacing_m" in attrs.ncattrs() else "?"
        lines.append("| %s | %s | %s | %.2f (%.2f) | %.3f (%.3f) |" % (
            os.path.basename(os.path.normpath(run_dir)), dp,
            " | ".join("%.3f" % mean[g] + (" / ".join([""] + ["%.3f" % s for s in per_run[g]]) if len(per_run[g]) > 1 else "")
                       for g in RUNS), peak, lab_peak, t_peak, lab_t))
        for g in RUNS:
            if mean[g] >= TARGET[g]:
                failed = True
        if abs(peak / lab_peak - 1) > 0.30 or abs(t_peak / lab_t - 1) > 0.05:
            failed = True
    table = "\n".join(lines)
    print(table)
    print("ARMAE: mean over the measured runs (each run after the slash); targets 0.15 (H1-H3), 0.20 (H4); "
          "peak within 30% in magnitude and 5% in time.")
    if args.markdown:
        open(args.markdown, "w").write(table + "\n")
    return 1 if failed else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("prepare")
    p.add_argument("out")
    p.add_argument("--resolutions", type=int, nargs="+", default=[60, 120])
    c = sub.add_parser("compare")
    c.add_argument("--wave-analysis", required=True)
    c.add_argument("runs", nargs="+")
    c.add_argument("--markdown")
    args = parser.parse_args()
    if args.command == "prepare":
        prepare(args)
        return 0
    return compare(args)


if __name__ == "__main__":
    sys.exit(main())
