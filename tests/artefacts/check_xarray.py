"""The NetCDF artefacts opened as a scientist would, with xarray's CF decoding (Debian's
python3-xarray): every time decodes to a UTC datetime in the window's years, every data
variable has units or is a flag with flag_values/flag_meanings, the grid mapping has a CF
grid_mapping_name, coordinates have no _FillValue, and no unreachable value of the value
function decodes as a number. Usage: check_xarray.py FILE.nc... (exit 1 naming each failure)."""
import sys
import warnings

import numpy as np
import xarray as xr

failures = []


def check(ok, what):
    print(("ok    " if ok else "FAIL  ") + what, file=sys.stderr)
    if not ok:
        failures.append(what)


def check_file(path):
    raw = xr.open_dataset(path, decode_cf=False, decode_times=False)
    ds = xr.open_dataset(path)
    name = path.rsplit("/", 1)[-1]
    check(raw.attrs.get("Conventions") == "CF-1.8", "%s: Conventions CF-1.8" % name)
    for v in raw.variables:
        units = raw[v].attrs.get("units", "")
        if " since " in units:
            values = ds[v].values
            check(np.issubdtype(values.dtype, np.datetime64), "%s: %s decodes to datetimes" % (name, v))
            finite = values[~np.isnat(values)] if np.issubdtype(values.dtype, np.datetime64) else []
            if len(finite):
                years = finite.astype("datetime64[Y]").astype(int) + 1970
                check(years.min() > 1990 and years.max() < 2100, "%s: %s in plausible years (%d-%d)" % (
                    name, v, years.min(), years.max()))
    for v in raw.data_vars:
        a = raw[v].attrs
        if v == "crs":
            check("grid_mapping_name" in a, "%s: crs has a CF grid_mapping_name" % name)
            continue
        if raw[v].dtype.kind in "SU" or raw[v].dtype == np.dtype("S1"):
            continue  # names
        flags = "flag_values" in a or "flag_masks" in a
        check("units" in a or flags or a.get("cf_role") or v.endswith(("_points", "_plan", "_role", "_status")),
              "%s: %s has units or flag_values" % (name, v))
        if flags:
            check("flag_meanings" in a, "%s: %s has flag_meanings" % (name, v))
            check(np.asarray(a["flag_values"]).dtype == raw[v].dtype,
                  "%s: %s flag_values of the variable's type" % (name, v))
    for c in raw.coords:
        check("_FillValue" not in raw[c].encoding and "_FillValue" not in raw[c].attrs,
              "%s: coordinate %s has no _FillValue" % (name, c))
    if "value_function" in raw:
        m = float(raw.attrs["unreachable_value_s"])
        v = ds["value_function"].values
        finite = v[np.isfinite(v)]
        check(finite.size > 0 and finite.max() < 0.5 * m,
              "value.nc: no unreachable cell decodes as a number (largest %.0f s, M %.0f s)" % (finite.max(), m))
        check(np.isnan(v).any(), "value.nc: unreachable cells decode as missing")
    if "trajectory_time" in raw:
        check(raw.attrs.get("featureType") == "trajectory", "maps.nc: featureType = trajectory")


def main():
    warnings.simplefilter("ignore", RuntimeWarning)  # NaN times (padding) cast by xarray's decoder
    for path in sys.argv[1:]:
        check_file(path)
    print("%d checks failed" % len(failures) if failures else "all checks passed", file=sys.stderr)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
