#!/usr/bin/python3
"""Overlay surface-elevation time series of several gauge files in one PNG.

    plot_gauges.py FILE.nc [FILE2.nc ...] --output FIGURE.png
                   [--label NAME ...] [--shift S ...] [--gauge NAME ...]
                   [--window T0 T1] [--metrics METRICS.json] [--title TEXT]

Each FILE is a CF timeSeries NetCDF gauge file (time, eta and, for several
gauges, station_name and x) as both stages and wave_analysis use, or a text
file of two columns t [s], eta [m] (one gauge named after the file;
--text-scale converts its eta, e.g. 0.01 for centimetres). One panel per gauge
(matched by name across files, else by x within 1 mm), in order of x.

--shift S (one per FILE, or one for all) adds S seconds to that file's times,
as `wave_analysis --shift` does. --metrics takes the JSON that wave_analysis
printed and writes its ARMAE, height ratio and phase lag in each panel: this
script computes no metric itself (one implementation, in C++).
Run it with Debian's /usr/bin/python3 (numpy, netCDF4, matplotlib).
"""
import argparse
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

PROGRAM = "plot_gauges.py"


def fail(path, field, expected):
    """A clear error naming the file and the field; exit status 2."""
    sys.stderr.write(f"{PROGRAM}: error: {path}: {field + ': ' if field else ''}{expected}\n")
    sys.exit(2)


def read_netcdf(path):
    import netCDF4

    try:
        nc = netCDF4.Dataset(path)
    except OSError as error:
        fail(path, "", f"expected a readable NetCDF file ({error})")
    with nc:
        nc.set_auto_mask(False)
        for name in ("time", "eta"):
            if name not in nc.variables:
                fail(path, name, "missing variable (expected a CF timeSeries gauge file with time and eta)")
        time = np.asarray(nc.variables["time"][:], dtype=float)
        var = nc.variables["eta"]
        eta = np.asarray(var[:], dtype=float)
        dims = var.dimensions
        if eta.ndim == 1:
            eta = eta[:, None]
        elif dims[0] != "time":
            eta = eta.T  # (station, time) -> (time, station)
        count = eta.shape[1]
        names = [f"station_{i}" for i in range(count)]
        for v in nc.variables.values():
            if getattr(v, "cf_role", "") == "timeseries_id":
                raw = v[:]
                if v.dtype == "S1" or getattr(raw, "dtype", None) == np.dtype("S1"):
                    raw = netCDF4.chartostring(raw)
                names = [str(n).strip() for n in raw]
        x = np.asarray(nc.variables["x"][:], dtype=float) if "x" in nc.variables else np.full(count, np.nan)
    return [(names[i], float(x[i]), time, eta[:, i]) for i in range(count)]


def read_text(path, scale):
    rows = []
    with open(path) as f:
        for number, line in enumerate(f, 1):
            text = line.strip()
            if not text or text.startswith("#"):
                continue
            fields = text.replace(",", " ").replace(";", " ").split()
            try:
                rows.append((float(fields[0]), float(fields[1]) * scale))
            except (ValueError, IndexError):
                if rows:
                    fail(path, f"line {number}", "expected two numeric columns t [s], eta")
    if len(rows) < 2:
        fail(path, "", "expected at least two rows of t [s], eta")
    data = np.array(rows)
    name = os.path.splitext(os.path.basename(path))[0]
    return [(name, float("nan"), data[:, 0], data[:, 1])]


def read_gauges(path, scale):
    try:
        with open(path, "rb") as f:
            magic = f.read(4)
    except OSError as error:
        fail(path, "", f"cannot open the gauge file ({error.strerror})")
    if magic[:3] == b"CDF" or magic[1:4] == b"HDF":
        return read_netcdf(path)
    return read_text(path, scale)


def find(gauges, name, x):
    for gauge in gauges:
        if gauge[0] == name:
            return gauge
    for gauge in gauges:
        if np.isfinite(x) and np.isfinite(gauge[1]) and abs(gauge[1] - x) <= 1e-3:
            return gauge
    return None


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("files", nargs="+", help="gauge files (CF timeSeries NetCDF or two-column text)")
    parser.add_argument("--output", required=True, help="PNG to write")
    parser.add_argument("--label", action="append", help="legend label per file (default: file name)")
    parser.add_argument("--shift", type=float, action="append", help="seconds added to the times (per file or one for all)")
    parser.add_argument("--gauge", action="append", help="plot only these gauges (names of the first file)")
    parser.add_argument("--window", type=float, nargs=2, metavar=("T0", "T1"), help="time axis limits, s")
    parser.add_argument("--metrics", help="wave_analysis JSON to annotate the panels with")
    parser.add_argument("--text-scale", type=float, default=1.0, help="factor to metres for text files' eta")
    parser.add_argument("--title", default="")
    args = parser.parse_args()

    files = [read_gauges(path, args.text_scale) for path in args.files]
    labels = args.label or [os.path.basename(path) for path in args.files]
    if len(labels) != len(files):
        fail("command line", "--label", f"expected one label per file ({len(files)}), got {len(labels)}")
    shifts = args.shift or [0.0]
    if len(shifts) == 1:
        shifts = shifts * len(files)
    if len(shifts) != len(files):
        fail("command line", "--shift", f"expected one shift, or one per file ({len(files)}), got {len(shifts)}")
    metrics = {}
    if args.metrics:
        try:
            with open(args.metrics) as f:
                metrics = {g["name"]: g for g in json.load(f)["gauges"]}
        except (OSError, ValueError, KeyError) as error:
            fail(args.metrics, "gauges", f"expected the JSON printed by wave_analysis ({error})")

    panels = sorted(files[0], key=lambda g: (g[1] if np.isfinite(g[1]) else 0.0))
    if args.gauge:
        missing = [name for name in args.gauge if name not in [g[0] for g in panels]]
        if missing:
            fail(args.files[0], "station_name", f"expected gauges {', '.join(missing)} in the file")
        panels = [g for g in panels if g[0] in args.gauge]

    fig, axes = plt.subplots(len(panels), 1, figsize=(10, 2.2 * len(panels) + 0.6), sharex=True, squeeze=False)
    styles = ["k-", "C0-", "C1--", "C2-.", "C3:", "C4-"]
    for ax, (name, x, _, _) in zip(axes[:, 0], panels):
        for i, gauges in enumerate(files):
            gauge = find(gauges, name, x)
            if gauge is None:
                continue
            _, _, time, eta = gauge
            ax.plot(time + shifts[i], eta, styles[i % len(styles)], lw=1.2 if i == 0 else 1.0, label=labels[i])
        title = name + (f"  x = {x:g} m" if np.isfinite(x) else "")
        ax.set_title(title, fontsize=9, loc="left")
        ax.set_ylabel("eta [m]")
        ax.grid(True, alpha=0.3)
        if name in metrics:
            m = metrics[name]

            def fmt(value, spec):
                return "n/a" if value is None else format(value, spec)

            ax.text(0.99, 0.95, f"ARMAE {fmt(m.get('armae'), '.3f')}   H ratio {fmt(m.get('height_ratio'), '.3f')}   "
                    f"phase {fmt(m.get('phase_lag_periods'), '+.3f')} T",
                    transform=ax.transAxes, ha="right", va="top", fontsize=8,
                    bbox=dict(boxstyle="round", fc="white", alpha=0.8))
        if args.window:
            ax.set_xlim(*args.window)
    axes[0, 0].legend(loc="upper left", fontsize=8, ncol=len(files))
    axes[-1, 0].set_xlabel("time [s]")
    if args.title:
        fig.suptitle(args.title)
    fig.tight_layout()
    partial = args.output + ".partial.png"  # atomic: never a half-written figure under the real name
    fig.savefig(partial, dpi=120)
    os.replace(partial, args.output)
    print(f"{PROGRAM}: wrote {args.output} ({len(panels)} gauges, {len(files)} files)", file=sys.stderr)


if __name__ == "__main__":
    main()
