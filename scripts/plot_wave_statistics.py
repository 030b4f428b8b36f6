#!/usr/bin/python3
"""Wave height, period and setup along the flume from the propagator's wave
statistics tables (CSV written by wave_propagator: zero down-crossing
statistics per cell, computed by the C++ analysis; this script only plots).

    plot_wave_statistics.py STATS.csv [STATS2.csv ...] --output FIGURE.png
                            [--label NAME ...] [--height significant|mean|rms|max]
                            [--xlim X0 X1] [--title TEXT]

Three panels sharing x: the chosen wave height with the bed profile below it
(right axis), the zero-crossing mean period, and the mean setup.
Run it with Debian's /usr/bin/python3 (numpy, matplotlib).
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

PROGRAM = "plot_wave_statistics.py"
COLUMNS = ["x_m", "bed_z_m", "wave_count", "mean_height_m", "significant_height_m", "rms_height_m",
           "max_height_m", "mean_period_s", "significant_period_s", "setup_m"]


def fail(path, field, expected):
    sys.stderr.write(f"{PROGRAM}: error: {path}: {field + ': ' if field else ''}{expected}\n")
    sys.exit(2)


def read_table(path):
    try:
        with open(path) as f:
            lines = [line.strip() for line in f if line.strip() and not line.startswith("#")]
    except OSError as error:
        fail(path, "", f"cannot open the statistics table ({error.strerror})")
    if not lines:
        fail(path, "", "expected a header line and rows")
    header = lines[0].split(",")
    missing = [c for c in COLUMNS if c not in header]
    if missing:
        fail(path, "header", f"expected the columns {', '.join(missing)}")
    rows = []
    for number, line in enumerate(lines[1:], 2):
        try:
            rows.append([float(v) for v in line.split(",")])
        except ValueError:
            fail(path, f"data row {number}", "expected comma-separated numbers")
        if len(rows[-1]) != len(header):
            fail(path, f"data row {number}", f"expected {len(header)} values")
    data = np.array(rows)
    return {name: data[:, header.index(name)] for name in COLUMNS}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("tables", nargs="+")
    parser.add_argument("--output", required=True)
    parser.add_argument("--label", action="append")
    parser.add_argument("--height", choices=["significant", "mean", "rms", "max"], default="significant")
    parser.add_argument("--xlim", type=float, nargs=2)
    parser.add_argument("--title", default="")
    args = parser.parse_args()
    tables = [read_table(path) for path in args.tables]
    labels = args.label or [os.path.basename(path) for path in args.tables]
    if len(labels) != len(tables):
        fail("command line", "--label", f"expected one label per table ({len(tables)}), got {len(labels)}")

    fig, (ax_h, ax_t, ax_s) = plt.subplots(3, 1, figsize=(10, 8), sharex=True)
    bed = ax_h.twinx()
    key = f"{args.height}_height_m"
    for i, (table, label) in enumerate(zip(tables, labels)):
        waves = table["wave_count"] > 0  # cells with at least one complete wave
        x = table["x_m"]
        ax_h.plot(x[waves], table[key][waves], f"C{i}-", label=label)
        ax_t.plot(x[waves], table["mean_period_s"][waves], f"C{i}-")
        ax_s.plot(x, table["setup_m"], f"C{i}-")
        if i == 0:
            bed.fill_between(x, table["bed_z_m"], table["bed_z_m"].min() - 0.05 * np.ptp(table["bed_z_m"]) - 1e-3,
                             color="0.85", zorder=0)
            bed.plot(x, table["bed_z_m"], "k-", lw=0.8)
    ax_h.set_ylabel(f"H ({args.height}) [m]")
    bed.set_ylabel("bed z [m]")
    ax_t.set_ylabel("T mean [s]")
    ax_s.set_ylabel("setup [m]")
    ax_s.set_xlabel("x [m]")
    for ax in (ax_h, ax_t, ax_s):
        ax.grid(True, alpha=0.3)
    ax_h.set_zorder(bed.get_zorder() + 1)
    ax_h.patch.set_visible(False)
    ax_h.legend(loc="best", fontsize=8)
    if args.xlim:
        ax_s.set_xlim(*args.xlim)
    if args.title:
        fig.suptitle(args.title)
    fig.tight_layout()
    partial = args.output + ".partial.png"
    fig.savefig(partial, dpi=120)
    os.replace(partial, args.output)
    print(f"{PROGRAM}: wrote {args.output} ({len(tables)} tables)", file=sys.stderr)


if __name__ == "__main__":
    main()
