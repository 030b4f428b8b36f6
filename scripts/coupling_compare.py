#!/usr/bin/python3
"""Figure of a hybrid (propagator + SPH) run against the propagator's own
full-flume reference: surface elevation at each gauge, reference and SPH on
the reference's clock, annotated with the metrics that `wave_analysis`
computed (this script computes no metric itself: one implementation, in C++).

    coupling_compare.py --reference REF.nc --model SPH.nc [--model SPH2.nc ...]
                        --metrics METRICS.json [--metrics METRICS2.json ...]
                        --shift S [--window T0 T1] --output FIGURE.png

Gauge files are CF timeSeries NetCDF (variables time, x, station_name and the
surface elevation, found by its standard name).
The SPH clock starts at the boundary file's time offset: --shift S adds S
seconds to the model times (as wave_analysis --shift does).
Run it with Debian's /usr/bin/python3 (numpy, netCDF4, matplotlib).
"""
import argparse
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import netCDF4  # noqa: E402
import numpy as np  # noqa: E402


def read_gauges(path):
    """{name: (x, time, eta)} of a CF timeSeries gauge file."""
    try:
        with netCDF4.Dataset(path) as nc:
            nc.set_auto_mask(False)
            time = np.asarray(nc.variables["time"][:], dtype=float)
            x = np.asarray(nc.variables["x"][:], dtype=float)
            names = [str(n) for n in nc.variables["station_name"][:]]
            # The stages name it differently (eta, surface_elevation); the CF
            # standard name is the same.
            surface = [v for v in nc.variables.values()
                       if getattr(v, "standard_name", "") == "sea_surface_height_above_mean_sea_level"]
            eta = np.asarray(surface[0][:], dtype=float)
    except (OSError, KeyError, IndexError) as error:
        sys.exit(f"coupling_compare.py: {path}: {error}: expected a CF timeSeries gauge file with time, x, "
                 "station_name and sea_surface_height_above_mean_sea_level")
    return {name: (x[i], time, eta[:, i]) for i, name in enumerate(names)}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--reference", required=True)
    parser.add_argument("--model", action="append", required=True, help="SPH gauge file (repeatable)")
    parser.add_argument("--label", action="append", help="legend label per --model")
    parser.add_argument("--metrics", action="append", default=[], help="wave_analysis JSON per --model")
    parser.add_argument("--shift", type=float, default=0.0, help="seconds added to the model times")
    parser.add_argument("--window", type=float, nargs=2, help="the comparison window, shaded")
    parser.add_argument("--output", required=True)
    args = parser.parse_args()

    reference = read_gauges(args.reference)
    models = [read_gauges(path) for path in args.model]
    labels = args.label or [f"SPH {i + 1}" for i in range(len(models))]
    metrics = []
    for path in args.metrics:
        with open(path) as f:
            metrics.append({g["name"]: g for g in json.load(f)["gauges"]})

    # Gauges of the reference that the first model also has (by x), in order of x.
    pairs = []
    for name, (x, _, _) in sorted(reference.items(), key=lambda item: item[1][0]):
        for model_name, (mx, _, _) in models[0].items():
            if abs(mx - x) < 1e-3:
                pairs.append((name, x))
    if not pairs:
        sys.exit(f"coupling_compare.py: {args.model[0]}: no gauge at the x of a gauge of {args.reference}")

    fig, axes = plt.subplots(len(pairs), 1, figsize=(10, 2.4 * len(pairs)), sharex=True, squeeze=False)
    for ax, (name, x) in zip(axes[:, 0], pairs):
        _, t_ref, eta_ref = reference[name]
        ax.plot(t_ref, eta_ref, "k-", lw=1.4, label="propagator, full flume")
        for i, model in enumerate(models):
            match = [g for g in model.values() if abs(g[0] - x) < 1e-3]
            if not match:
                continue
            _, t_mod, eta_mod = match[0]
            text = labels[i]
            if i < len(metrics) and name in metrics[i]:
                m = metrics[i][name]
                text += f": ARMAE {m['armae']:.3f}, H ratio {m['height_ratio']:.3f}, lag {m['phase_lag_periods']:+.3f} T"
            ax.plot(t_mod + args.shift, eta_mod, lw=1.0, label=text)
        if args.window:
            ax.axvspan(args.window[0], args.window[1], color="0.92", zorder=0)
        ax.set_ylabel("eta [m]")
        ax.set_title(f"{name} (x = {x:.3f} m)", fontsize=9, loc="left")
        ax.legend(fontsize=7, loc="upper left")
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("time on the propagator's clock [s]")
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print(f"coupling_compare.py: wrote {args.output} ({len(pairs)} gauges)")


if __name__ == "__main__":
    main()
