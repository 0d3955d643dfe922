#!/usr/bin/python3
"""Overview figure of a Delft3D-FLOW map file (the synthetic Sado forecast): land, depth and
current arrows at peak flood and peak ebb, so that a person can check the currents at a glance.

Run with Debian's interpreter (python3-gdal, python3-matplotlib):
    /usr/bin/python3 scripts/forecast_overview.py [--map out/sado/synthetic/sado-map.nc]
        [--land scenarios/sado/land_mask_1arcsec.tif] [--out out/sado/forecast_overview.png]
Reads NetCDF through GDAL's netCDF driver (every variable the same way, so row order agrees).
"""
import argparse
import datetime as dt
import os
import warnings

import numpy as np
from osgeo import gdal

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402

gdal.UseExceptions()
# The netCDF driver warns about the layer dimension (no coordinate variable); it is not used.
gdal.PushErrorHandler("CPLQuietErrorHandler")


def read(path, var):
    ds = gdal.Open(f'NETCDF:"{path}":{var}')
    return ds.ReadAsArray()


def centre_currents(u1, v1, kfu, kfv, alfas):
    """Staggered grid-direction velocities -> east/north at centres (mean of wet faces)."""
    def centre(face, wet, axis):
        f = np.where(wet > 0, face, 0.0)
        w = (wet > 0).astype(float)
        pf, pw = np.zeros_like(f), np.zeros_like(w)
        if axis == 1:
            pf[:, 1:], pw[:, 1:] = f[:, :-1], w[:, :-1]
        else:
            pf[1:, :], pw[1:, :] = f[:-1, :], w[:-1, :]
        n = w + pw
        return np.where(n > 0, (f + pf) / np.maximum(n, 1), 0.0)
    # GDAL may present rows bottom-up; the staggering is along the file's n index, so undo
    # any flip by checking which way YZ runs is done by the caller.
    uc = centre(u1, kfu, 1)
    vc = centre(v1, kfv, 0)
    a = np.radians(alfas)
    return uc * np.cos(a) - vc * np.sin(a), uc * np.sin(a) + vc * np.cos(a)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--map", default="out/sado/synthetic/sado-map.nc")
    ap.add_argument("--land", default="scenarios/sado/land_mask_1arcsec.tif")
    ap.add_argument("--out", default="out/sado/forecast_overview.png")
    ap.add_argument("--every", type=int, default=6, help="arrow every N cells")
    args = ap.parse_args()

    xz, yz = read(args.map, "XZ"), read(args.map, "YZ")
    flip = yz[0, :].mean() > yz[-1, :].mean()  # GDAL showed rows north-first: restore file order
    fix = (lambda a: a[..., ::-1, :]) if flip else (lambda a: a)
    xz, yz = fix(xz), fix(yz)
    kcs, dps = fix(read(args.map, "KCS")), fix(read(args.map, "DPS0"))
    alfas = fix(read(args.map, "ALFAS"))
    s1 = fix(read(args.map, "S1"))
    ds = gdal.Open(f'NETCDF:"{args.map}":S1')
    md = ds.GetMetadata()
    times = np.array([float(x) for x in md["NETCDF_DIM_time_VALUES"].strip("{}").split(",")])
    units = md["time#units"]  # "seconds since YYYY-MM-DD[ hh:mm:ss]", as the reader requires
    if not units.startswith("seconds since "):
        raise SystemExit(f"{args.map}: variable 'time': units '{units}' (expected seconds since <date>)")
    epoch = dt.datetime.fromisoformat(units[len("seconds since "):].strip().replace("Z", "")).replace(
        tzinfo=dt.timezone.utc)
    active = kcs > 0
    level = np.array([s1[k][active].mean() for k in range(s1.shape[0])])
    rate = np.gradient(level, times)
    k_flood, k_ebb = int(np.argmax(rate)), int(np.argmin(rate))

    u1_ds, v1_ds = gdal.Open(f'NETCDF:"{args.map}":U1'), gdal.Open(f'NETCDF:"{args.map}":V1')
    kfu_ds, kfv_ds = gdal.Open(f'NETCDF:"{args.map}":KFU'), gdal.Open(f'NETCDF:"{args.map}":KFV')

    def currents(k):
        band = lambda d: fix(d.GetRasterBand(k + 1).ReadAsArray())
        return centre_currents(band(u1_ds), band(v1_ds), band(kfu_ds), band(kfv_ds), alfas)

    land = gdal.Open(args.land)
    la, gt = land.ReadAsArray(), land.GetGeoTransform()
    ext = [gt[0], gt[0] + gt[1] * la.shape[1], gt[3] + gt[5] * la.shape[0], gt[3]]

    fig, axes = plt.subplots(1, 2, figsize=(17, 7.2), constrained_layout=True)
    depth = np.ma.masked_where(~active, dps)
    for ax, k, label in ((axes[0], k_flood, "peak flood"), (axes[1], k_ebb, "peak ebb")):
        ue, vn = currents(k)
        speed = np.hypot(ue, vn)
        when = (epoch + dt.timedelta(seconds=times[k])).strftime("%Y-%m-%d %H:%M UTC")
        with warnings.catch_warnings():
            # A curvilinear grid's centres do not increase along rows; "nearest" still draws
            # each cell around its centre, which is all an overview needs.
            warnings.simplefilter("ignore", UserWarning)
            pc = ax.pcolormesh(xz, yz, depth, cmap="Blues", vmin=-2, vmax=40, shading="nearest")
        ax.imshow(np.ma.masked_where(la == 0, la), extent=ext, cmap=ListedColormap(["#c9b98f"]),
                  interpolation="nearest", zorder=2)
        e = args.every
        sl = (slice(e // 2, None, e), slice(e // 2, None, e))
        show = active[sl] & (speed[sl] > 0.01)
        q = ax.quiver(xz[sl][show], yz[sl][show], ue[sl][show], vn[sl][show], speed[sl][show],
                      cmap="autumn_r", clim=(0, 2), scale=25, width=0.0025, zorder=3)
        ax.set_xlim(xz[active].min(), xz[active].max())
        ax.set_ylim(yz[active].min(), yz[active].max())
        ax.set_aspect(1 / np.cos(np.radians(38.45)))
        mouth = speed[(xz > -8.935) & (xz < -8.905) & (yz > 38.485) & (yz < 38.51) & active]
        ax.set_title(f"{label}: {when}, level {level[k]:+.2f} m, d(eta)/dt {rate[k] * 3600:+.2f} m/h,"
                     f" max speed in the mouth {mouth.max():.2f} m/s", fontsize=10)
        ax.set_xlabel("longitude (degrees east)")
        ax.set_ylabel("latitude (degrees north)")
        ax.quiverkey(q, 0.08, 0.04, 1.0, "1 m/s", coordinates="axes", zorder=4)
    fig.colorbar(pc, ax=axes[0], shrink=0.8, label="bed depth below mean sea level (m)", location="left")
    fig.colorbar(q, ax=axes[1], shrink=0.8, label="current speed (m/s)")
    fig.suptitle("Synthetic Sado forecast (SYNTHETIC currents from continuity, not a model run); "
                 "shoreline GSHHG 2.3.7 (LGPL-3+)", fontsize=11)
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    fig.savefig(args.out, dpi=100)
    print(f"wrote {args.out} (flood step {k_flood}, ebb step {k_ebb})")


if __name__ == "__main__":
    main()
