#!/usr/bin/python3
"""Opens a hycoast boundary file and a gauge file with xarray, as a user
would, and checks that CF decoding works: time decodes to datetime64 (seconds
since the nominal epoch 2000-01-01, SCHEMA.md), sigma is an
ocean_sigma_coordinate whose formula_terms give back z_interface, station
names are the timeseries_id. Exit 0 when every check passes.

With RESAVED, the boundary file is also written back with xarray's
to_netcdf (as a user archiving an edited copy would); with CLASSIC also as a
classic-format (CDF-1) copy, station names as a char array (the classic
format has no string type); the C++ test then reads the copies with read_file.

Usage: check_netcdf_python.py BOUNDARY_FILE GAUGE_FILE DT [RESAVED [CLASSIC]]
"""
import sys

import numpy as np
import xarray as xr


def fail(message):
    print("check_netcdf_python: " + message, file=sys.stderr)
    sys.exit(1)


def formula_terms(attribute):
    words = attribute.split()
    return {words[i].rstrip(":"): words[i + 1] for i in range(0, len(words), 2)}


def check_time(ds, dt, name):
    time = ds["time"]
    if not np.issubdtype(time.dtype, np.datetime64):
        fail(f"{name}: time decoded as {time.dtype}, expected datetime64")
    if time.values[0] != np.datetime64("2000-01-01T00:00:00"):
        fail(f"{name}: time[0] = {time.values[0]}, expected the epoch 2000-01-01T00:00:00")
    seconds = (time.values - time.values[0]) / np.timedelta64(1, "s")
    expected = dt * np.arange(time.size)
    if np.max(np.abs(seconds - expected)) > 1e-6:
        fail(f"{name}: decoded time steps differ from {dt} s by {np.max(np.abs(seconds - expected))} s")


def main():
    boundary_path, gauge_path, dt = sys.argv[1], sys.argv[2], float(sys.argv[3])
    ds = xr.open_dataset(boundary_path)
    check_time(ds, dt, boundary_path)
    for name in ("Conventions", "featureType", "title", "summary", "history", "source", "date_created",
                 "hycoast_format_version", "hycoast_case_file", "hycoast_case_file_sha256"):
        if name not in ds.attrs:
            fail(f"{boundary_path}: global attribute {name} missing")
    if ds.attrs["featureType"] != "timeSeriesProfile":
        fail("featureType is not timeSeriesProfile")
    for var in ("sigma", "sigma_interface"):
        if ds[var].attrs.get("standard_name") != "ocean_sigma_coordinate":
            fail(f"{var}: standard_name is not ocean_sigma_coordinate")
    if "sigma" not in ds.coords or "sigma_interface" not in ds.coords:
        fail("sigma and sigma_interface must be coordinates of the data variables")
    # Decode the sigma coordinate by its formula_terms: z = eta + sigma * (depth + eta) (CF appendix D).
    terms = formula_terms(ds["sigma_interface"].attrs["formula_terms"])
    sigma, eta, depth = ds[terms["sigma"]], ds[terms["eta"]], ds[terms["depth"]]
    z = eta + sigma * (depth + eta)
    error = float(np.max(np.abs(z.transpose("time", "station", "interface").values - ds["z_interface"].values)))
    if error > 1e-12:
        fail(f"z from formula_terms differs from z_interface by {error} m")
    bounds = ds[ds["sigma"].attrs["bounds"]].values
    if not np.allclose(bounds[:, 0], ds["sigma_interface"].values[:-1]) or \
       not np.allclose(bounds[:, 1], ds["sigma_interface"].values[1:]):
        fail("sigma_bounds are not the interfaces around each layer")
    for var in ds.data_vars:
        if ds[var].dtype.kind == "f" and "units" not in ds[var].attrs:
            fail(f"{var}: no units")
    names = [str(n) for n in ds["station_name"].values]
    if ds["station_name"].attrs.get("cf_role") != "timeseries_id" or len(set(names)) != len(names):
        fail("station_name is not a unique timeseries_id")

    gauges = xr.open_dataset(gauge_path)
    check_time(gauges, dt, gauge_path)
    if gauges.attrs.get("featureType") != "timeSeries":
        fail("gauge file featureType is not timeSeries")
    if gauges["station_name"].attrs.get("cf_role") != "timeseries_id":
        fail("gauge station_name has no cf_role timeseries_id")
    if len(sys.argv) > 4:
        ds.load()
        ds.to_netcdf(sys.argv[4])
    if len(sys.argv) > 5:
        classic = ds.copy()
        classic["station_name"] = classic["station_name"].astype("S")
        classic.to_netcdf(sys.argv[5], format="NETCDF3_CLASSIC")
    print(f"check_netcdf_python: ok ({ds.sizes['time']} records, {ds.sizes['station']} stations, "
          f"{ds.sizes['layer']} layers; max |z(formula_terms) - z_interface| = {error:.1e} m)")


if __name__ == "__main__":
    main()
