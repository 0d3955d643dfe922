"""PNG quicklooks of a scenario's exported products, in the manner of the reference study's
figures: value-function contours at a departure time with an optimal path, t*, time to target,
velocity gain, same-time and eps rendezvous sets, t_r and the rendezvous trajectories, and a
mission's map and timeline (mission_figures.py). Reads
the exported GeoTIFFs, tideplan.gpkg and export.json, and flow.nc for the obstacles at each
figure's time (Debian's python3-gdal and matplotlib: run with /usr/bin/python3).

Obstacles change with the tide. A figure of one departure time draws the obstacle of the
forecast time nearest it (flow.nc's water_clearance <= 0 as a filled contour when flow.nc has
it, else its obstacle flags cell by cell); a figure over all departures (t*, time to target,
arrival, gain, t_r) fills what is an obstacle at every departure and hatches, lightly, what is
one at some departures only (intertidal flats), so that values mapped there stay visible.
The GeoPackage's land layer (the obstacles at the window start) is drawn as an outline only.
Usage: make_figures.py [--when-told] WORK_DIR
--when-told: import first, then wait for the line "draw" on stdin before reading the products
(the export stage starts this script while it still writes them, so that Python's imports
overlap that work); any other line, or none, ends it with status 0 and nothing drawn."""
import ctypes
import datetime
import json
import multiprocessing
import os
import re
import signal
import sys
import textwrap

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import ListedColormap  # noqa: E402
from matplotlib.patches import Circle, Patch, PathPatch  # noqa: E402
from matplotlib.path import Path  # noqa: E402
from osgeo import gdal, ogr  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import ensemble_figures  # noqa: E402
import energy_figures  # noqa: E402
import mission_figures  # noqa: E402

gdal.UseExceptions()
ogr.UseExceptions()

LAND = "#d9c8a9"
LAND_EDGE = "#8a7a5a"
FLATS = "#e9dcc3"


class Raster:
    def __init__(self, path, band=1):
        ds = gdal.Open(path)
        self.path = path
        self.meta = ds.GetMetadata()
        b = ds.GetRasterBand(band)
        self.data = b.ReadAsArray().astype(float)  # rows north to south
        self.units = b.GetUnitType()
        self.description = b.GetDescription()
        self.count = ds.RasterCount
        gt = ds.GetGeoTransform()
        nx, ny = ds.RasterXSize, ds.RasterYSize
        # Extent in km: left, right, bottom, top.
        self.extent = [gt[0] / 1e3, (gt[0] + nx * gt[1]) / 1e3, (gt[3] + ny * gt[5]) / 1e3, gt[3] / 1e3]
        self.x = (gt[0] + (np.arange(nx) + 0.5) * gt[1]) / 1e3
        self.y = (gt[3] + (np.arange(ny) + 0.5) * gt[5]) / 1e3

    def band(self, path, k):
        return gdal.Open(path).GetRasterBand(k)


def utc(iso):
    return datetime.datetime.strptime(iso.replace("Z", ""), "%Y-%m-%dT%H:%M" if iso.count(":") == 1 else "%Y-%m-%dT%H:%M:%S")


def hhmm(origin_iso, hours):
    t = utc(origin_iso) + datetime.timedelta(hours=float(hours))
    return t.strftime("%d %H:%M")


def layer_features(gpkg, name, where=None):
    ds = ogr.Open(gpkg)
    lyr = ds.GetLayerByName(name)
    if lyr is None:
        return []
    if where:
        lyr.SetAttributeFilter(where)
    out = []
    for f in lyr:
        g = f.GetGeometryRef()
        out.append(({k: f.GetField(k) for k in f.keys()}, g.Clone() if g else None))
    return out


def rings(geom):
    """Every ring of a (multi)polygon as an (n, 2) array in km."""
    out = []
    if geom is None:
        return out
    gtype = ogr.GT_Flatten(geom.GetGeometryType())
    if gtype == ogr.wkbPolygon:
        for k in range(geom.GetGeometryCount()):
            out.append(np.array(geom.GetGeometryRef(k).GetPoints())[:, :2] / 1e3)
    elif gtype in (ogr.wkbMultiPolygon, ogr.wkbGeometryCollection):
        for k in range(geom.GetGeometryCount()):
            out += rings(geom.GetGeometryRef(k))
    return out


def lines(geom):
    out = []
    if geom is None:
        return out
    gtype = ogr.GT_Flatten(geom.GetGeometryType())
    if gtype == ogr.wkbLineString:
        pts = geom.GetPoints()
        if pts:
            out.append(np.array(pts)[:, :2] / 1e3)
    else:
        for k in range(geom.GetGeometryCount()):
            out += lines(geom.GetGeometryRef(k))
    return out


def draw_polygons(ax, geoms, **kw):
    verts, codes = [], []
    for g in geoms:
        for r in rings(g):
            if len(r) < 3:
                continue
            verts += list(r)
            codes += [Path.MOVETO] + [Path.LINETO] * (len(r) - 2) + [Path.CLOSEPOLY]
    if verts:
        ax.add_patch(PathPatch(Path(verts, codes), **kw))


def cf_time_origin(units):
    """(seconds per unit, origin) of CF time units '<unit> since <date>'."""
    m = re.match(r"\s*(\w+)\s+since\s+(\d{4}-\d{1,2}-\d{1,2})(?:[T ](\d{1,2}):(\d{2})(?::(\d{2}(?:\.\d*)?))?)?", units or "")
    if not m:
        raise ValueError("time units %r" % units)
    per = {"seconds": 1, "second": 1, "s": 1, "minutes": 60, "minute": 60, "min": 60, "hours": 3600,
           "hour": 3600, "h": 3600, "days": 86400, "day": 86400, "d": 86400}[m.group(1).lower()]
    origin = datetime.datetime.strptime(m.group(2), "%Y-%m-%d")
    origin += datetime.timedelta(hours=int(m.group(3) or 0), minutes=int(m.group(4) or 0),
                                 seconds=float(m.group(5) or 0))
    return per, origin


class Obstacles:
    """flow.nc's obstacles at its forecast times (docs/artefacts.md): `water_clearance` (m to
    the nearest obstacle boundary, > 0 in water) when flow.nc has it, else the `obstacle`
    flags (1 = obstacle). Rows north to south, as the GeoTIFFs (GDAL's netCDF driver flips
    flow.nc's south-to-north rows)."""

    def __init__(self, path):
        self.clearance = None  # (time, y, x) float, or None
        self.closed = None  # (time, y, x) bool: an obstacle at that forecast time
        self.times = []  # forecast times (datetime); [None] for a static obstacle
        if not os.path.exists(path):
            return
        names = {name.rsplit(":", 1)[-1]: name for name, _ in gdal.Open(path).GetSubDatasets()}
        var = next((v for v in ("water_clearance", "obstacle") if v in names), None)
        if var is None:
            return  # all water
        ds = gdal.Open(names[var])
        meta = ds.GetMetadata()
        data = ds.ReadAsArray()
        if data.ndim == 2:
            data = data[np.newaxis]
        if var == "water_clearance":
            fill = ds.GetRasterBand(1).GetNoDataValue()
            self.clearance = data.astype(float)
            if fill is not None:
                self.clearance[data == fill] = np.nan
            self.closed = ~(self.clearance > 0)  # NaN counts as closed
        else:
            self.closed = data == 1
        for k in range(1, ds.RasterCount + 1):
            t = ds.GetRasterBand(k).GetMetadataItem("NETCDF_DIM_time")
            if t is None:
                self.times.append(None)
            else:
                per, origin = cf_time_origin(meta.get("time#units"))
                self.times.append(origin + datetime.timedelta(seconds=float(t) * per))
        gt = ds.GetGeoTransform()
        nx, ny = ds.RasterXSize, ds.RasterYSize
        self.x = (gt[0] + (np.arange(nx) + 0.5) * gt[1]) / 1e3
        self.y = (gt[3] + (np.arange(ny) + 0.5) * gt[5]) / 1e3
        self.extent = [gt[0] / 1e3, (gt[0] + nx * gt[1]) / 1e3, (gt[3] + ny * gt[5]) / 1e3, gt[3] / 1e3]

    def __bool__(self):
        return self.closed is not None

    def nearest(self, when):
        """Index of the forecast time nearest `when` (datetime)."""
        if self.times[0] is None or len(self.times) == 1:
            return 0
        return int(np.argmin([abs((t - when).total_seconds()) for t in self.times]))

    def draw_at(self, ax, k, zorder=3):
        """The obstacle at forecast time k, filled."""
        if self.clearance is not None:
            c = np.where(np.isnan(self.clearance[k]), -1.0, self.clearance[k])
            if (c <= 0).any():
                ax.contourf(self.x, self.y, c, levels=[min(float(c.min()), -1.0) - 1, 0], colors=[LAND], zorder=zorder)
                ax.contour(self.x, self.y, c, levels=[0], colors=[LAND_EDGE], linewidths=0.4, zorder=zorder)
        else:
            ax.imshow(np.ma.masked_where(~self.closed[k], np.ones(self.closed[k].shape)), extent=self.extent,
                      origin="upper", cmap=ListedColormap([LAND]), vmin=0, vmax=1, interpolation="nearest",
                      zorder=zorder)

    def draw_over(self, ax, ks, zorder=3):
        """Over forecast times ks: filled where an obstacle at all of them; lightly shaded and
        hatched where one at some of them only, so values mapped there stay visible."""
        ks = sorted(set(ks))
        always = self.closed[ks].all(axis=0)
        sometimes = self.closed[ks].any(axis=0) & ~always
        if self.clearance is not None:
            c = np.where(np.isnan(self.clearance[ks]), -1.0, self.clearance[ks])
            lowest, highest = c.min(axis=0), c.max(axis=0)  # <= 0: closed at some / all times
        else:
            lowest, highest = np.where(sometimes | always, -1.0, 1.0), np.where(always, -1.0, 1.0)
        if sometimes.any():
            with plt.rc_context({"hatch.color": LAND_EDGE, "hatch.linewidth": 0.5}):
                ax.contourf(self.x, self.y, lowest, levels=[float(lowest.min()) - 1, 0], colors=[FLATS], alpha=0.3,
                            hatches=["////"], zorder=zorder)
        if always.any():
            if self.clearance is not None:
                ax.contourf(self.x, self.y, highest, levels=[float(highest.min()) - 1, 0], colors=[LAND],
                            zorder=zorder + 0.1)
                ax.contour(self.x, self.y, highest, levels=[0], colors=[LAND_EDGE], linewidths=0.4, zorder=zorder + 0.1)
            else:
                ax.imshow(np.ma.masked_where(~always, np.ones(always.shape)), extent=self.extent, origin="upper",
                          cmap=ListedColormap([LAND]), vmin=0, vmax=1, interpolation="nearest", zorder=zorder + 0.1)
        return always, sometimes


class Figures:
    def __init__(self, work):
        self.work = work
        self.gpkg = os.path.join(work, "tideplan.gpkg")
        with open(os.path.join(work, "export.json")) as f:
            self.summary = json.load(f)
        self.out = os.path.join(work, "figures")
        os.makedirs(self.out, exist_ok=True)
        self.land = [g for _, g in layer_features(self.gpkg, "land")]
        self.target = self.summary["target"]
        self.name = self.summary["scenario"]
        self.written = []
        self.hidden = []  # (file, fraction of the mapped cells under an opaque obstacle fill)
        self.obstacles = Obstacles(os.path.join(work, "flow.nc"))
        # The departures the maps over all departures stand for: value.tif's layers, within
        # the allowed departures when the scenario restricts them.
        ds = gdal.Open(os.path.join(work, "value.tif"))
        self.departures = [utc(ds.GetRasterBand(k).GetDescription()) for k in range(1, ds.RasterCount + 1)]
        allowed = [(utc(a) if a else None, utc(b) if b else None) for a, b in self.summary.get("allowed_departures", [])]
        if allowed:
            inside = [t for t in self.departures
                      if any((a is None or a <= t) and (b is None or t <= b) for a, b in allowed)]
            self.allowed_departures = inside or self.departures
        else:
            self.allowed_departures = self.departures

    def axes(self, r, title):
        fig, ax = plt.subplots(figsize=(8.5, 6.2), dpi=110)
        ax.set_facecolor("#f4f4f4")
        ax.set_xlim(r.extent[0], r.extent[1])
        ax.set_ylim(r.extent[2], r.extent[3])
        ax.set_aspect("equal")
        ax.set_xlabel("x (km, %s)" % self.crs_name(r))
        ax.set_ylabel("y (km)")
        ax.set_title("\n".join(textwrap.fill(line, 80) for line in title.split("\n")), fontsize=10)  # wrap, not clip
        return fig, ax

    def crs_name(self, r):
        srs = gdal.Open(r.path).GetSpatialRef()
        return srs.GetName() if srs else "projected"

    def draw_obstacles(self, ax, when, mapped):
        """The obstacles at `when` (a datetime: the forecast time nearest it) or over all the
        allowed departures (`when` = "all"); the land layer as an outline. Returns the legend
        handles and the share of the `mapped` cells (bool array) under an opaque fill (None when
        not known)."""
        handles = []
        closed = None
        if self.obstacles:
            if when == "all":
                ks = [self.obstacles.nearest(t) for t in self.allowed_departures]
                closed, sometimes = self.obstacles.draw_over(ax, ks)
                handles.append(Patch(facecolor=LAND, edgecolor=LAND_EDGE, linewidth=0.4,
                                     label="obstacle at every departure"))
                if sometimes.any():
                    handles.append(Patch(facecolor=FLATS, edgecolor=LAND_EDGE, hatch="////", linewidth=0.4,
                                         label="obstacle at some departures only (drying flats)"))
            else:
                k = self.obstacles.nearest(when)
                self.obstacles.draw_at(ax, k)
                closed = self.obstacles.closed[k]
                t = self.obstacles.times[k]
                handles.append(Patch(facecolor=LAND, edgecolor=LAND_EDGE, linewidth=0.4, label="obstacle at %s" % (
                    t.strftime("%d %H:%M") if t else "all times")))
            draw_polygons(ax, self.land, facecolor="none", edgecolor=LAND_EDGE, linewidth=0.6, linestyle=":", zorder=4)
            if self.land:
                handles.append(Patch(facecolor="none", edgecolor=LAND_EDGE, linestyle=":",
                                     label="obstacle at the window start (land layer)"))
        else:  # no flow.nc: the land layer, filled
            draw_polygons(ax, self.land, facecolor=LAND, edgecolor=LAND_EDGE, linewidth=0.4, zorder=3)
        hidden = None
        if mapped is not None and closed is not None and closed.shape == mapped.shape and mapped.any():
            hidden = float((closed & mapped).sum()) / mapped.sum()
        return handles, hidden

    def finish(self, fig, ax, file, legend=True, when=None, mapped=None):
        """`when`: the figure's departure time (datetime), or "all" for a map over all departures."""
        handles, hidden = self.draw_obstacles(ax, when if when is not None else "all", mapped)
        t = self.target
        ax.add_patch(Circle((t["x_m"] / 1e3, t["y_m"] / 1e3), max(t["radius_m"] / 1e3, 0.05), facecolor="none",
                            edgecolor="red", linewidth=1.5, zorder=6))
        ax.plot(t["x_m"] / 1e3, t["y_m"] / 1e3, "r+", markersize=10, zorder=6, label="target")
        if legend:
            ax.legend(handles=ax.get_legend_handles_labels()[0] + handles, loc="lower left", fontsize=7,
                      framealpha=0.85)
        fig.text(0.01, 0.005, "tideplan %s, scenario %s, times UTC" % (
            self.summary["provenance"].get("TIDEPLAN_VERSION", ""), self.name), fontsize=6, color="#555")
        fig.tight_layout()
        self.save(fig, file)
        if hidden is not None:
            self.hidden.append((file, hidden))

    def save(self, fig, file):
        """Under a temporary name first: a run killed here leaves the last good figure."""
        path = os.path.join(self.out, file)
        tmp = os.path.join(self.out, ".tmp-%d-%s" % (os.getpid(), file))
        try:
            # zlib level 1, not 6: the export's 25 PNGs took 0.23 s to encode at 6; at 1 they are
            # 6 % larger (1.7 MB in all for the Sado job) and about 0.1 s sooner.
            fig.savefig(tmp, format="png", pil_kwargs={"compress_level": 1})
            os.replace(tmp, path)
        except BaseException:  # SystemExit too: a SIGTERM'd worker (_end_with_parent)
            if os.path.exists(tmp):
                os.remove(tmp)
            raise
        finally:
            plt.close(fig)
        self.written.append(file)

    def value_contours(self):
        # The departure layer nearest export.value_contours_after past the window start (the
        # study's figure: 1 h 10 after low water), level curves export.value_contours_step apart.
        setting = self.summary.get("value_contours", {})
        ds = gdal.Open(os.path.join(self.work, "value.tif"))
        times = [utc(ds.GetRasterBand(k).GetDescription()) for k in range(1, ds.RasterCount + 1)]
        want = times[0] + datetime.timedelta(seconds=float(setting.get("after_window_start_s", 4200)))
        band = 1 + int(np.argmin([abs((t - want).total_seconds()) for t in times]))
        r = Raster(os.path.join(self.work, "value.tif"), band)
        hours = r.data / 3600.0
        fig, ax = self.axes(r, "Value function V(t, x) at departure %s: least time to the target (h)" % r.description)
        finite = hours[np.isfinite(hours)]
        if finite.size:
            step = float(setting["step_s"]) / 3600.0 if "step_s" in setting else nice_step(finite.max())
            levels = np.arange(0, finite.max() + step, step)
            cs = ax.contourf(r.x, r.y, hours, levels=levels, cmap="viridis", zorder=1)
            ax.contour(r.x, r.y, hours, levels=levels, colors="k", linewidths=0.4, zorder=2)
            fig.colorbar(cs, ax=ax, label="time to target (h)", shrink=0.85)
        # No path here: the best deployment leaves at t*, not at this figure's departure, and a
        # path drawn over another departure's isochrones would read as following them.
        self.finish(fig, ax, "value_contours.png", when=utc(r.description), mapped=np.isfinite(r.data))

    def scalar_map(self, tif, file, title, cmap, label, symmetric=False, hours_since=False, scale=1.0):
        path = os.path.join(self.work, tif)
        if not os.path.exists(path):
            return
        r = Raster(path)
        data = np.ma.masked_invalid(r.data * scale)
        if data.count() == 0:
            return
        fig, ax = self.axes(r, title)
        vmin, vmax = float(data.min()), float(data.max())
        if symmetric:
            m = max(abs(vmin), abs(vmax), 1e-6)
            vmin, vmax = -m, m
        im = ax.imshow(data, extent=r.extent, origin="upper", cmap=cmap, vmin=vmin, vmax=vmax, zorder=1,
                       interpolation="nearest")
        cb = fig.colorbar(im, ax=ax, label=label, shrink=0.85)
        if hours_since:
            origin = r.meta["TIME_ORIGIN"]
            cb.set_ticks(cb.get_ticks()[(cb.get_ticks() >= vmin) & (cb.get_ticks() <= vmax)])
            cb.set_ticklabels([hhmm(origin, h) for h in cb.get_ticks()])
        best = self.summary.get("best_deployment")
        if best and tif in ("deploy_time.tif", "time_to_target.tif", "velocity_gain.tif"):
            p = best["position"]
            ax.plot(p["x_m"] / 1e3, p["y_m"] / 1e3, "*", color="white", markeredgecolor="k", markersize=13, zorder=7,
                    label="best deployment %s" % best["departure"])
        self.finish(fig, ax, file, when="all", mapped=np.isfinite(r.data))

    def rendezvous(self, only=None):
        """The band and t_r figures of each rendezvous follower, or of follower `only` alone."""
        for k, r in enumerate(self.summary["rendezvous"]):
            if only is not None and k != only:
                continue
            stem = safe(r["plan"]) + "_" + safe(r["follower"])
            band_tif = os.path.join(self.work, stem + "_band.tif")
            if not os.path.exists(band_tif):
                continue
            mismatch = Raster(band_tif, 2)
            fig, ax = self.axes(mismatch, "Rendezvous %s / %s: leader leaves %s, arrives %s\n"
                                "same-time set (black) and band |mismatch| <= %.0f min (red)" % (
                                    r["plan"], r["follower"], r["leader_departure"], r["leader_arrival"],
                                    r["band_s"] / 60))
            m = np.ma.masked_invalid(mismatch.data / 60.0)
            if m.count():
                lim = max(abs(float(m.min())), abs(float(m.max())), 1e-6)
                im = ax.imshow(m, extent=mismatch.extent, origin="upper", cmap="RdBu_r", vmin=-lim, vmax=lim, zorder=1)
                fig.colorbar(im, ax=ax, label="arrival mismatch Vf(t1, x) - V1 (min), > 0 late", shrink=0.85)
            bands = [g for a, g in layer_features(self.gpkg, "rendezvous_bands")
                     if a["plan"] == r["plan"] and a["follower"] == r["follower"]]
            draw_polygons(ax, bands, facecolor="#e41a1c55", edgecolor="#e41a1c", linewidth=0.8, zorder=4)
            for a, g in layer_features(self.gpkg, "rendezvous_level_sets"):
                if a["plan"] == r["plan"] and a["follower"] == r["follower"]:
                    for s in lines(g):
                        ax.plot(s[:, 0], s[:, 1], "k-", linewidth=1.4, zorder=5)
            self.draw_plan_paths(ax, r["plan"])
            self.finish(fig, ax, "rendezvous_%s.png" % stem, when=utc(r["leader_departure"]),
                        mapped=np.isfinite(mismatch.data))

            tr = Raster(os.path.join(self.work, stem + "_tr.tif"), 1)
            data = np.ma.masked_invalid(tr.data)
            if data.count():
                fig, ax = self.axes(tr, "Rendezvous %s / %s: free departure t_r to arrive with the leader at %s" % (
                    r["plan"], r["follower"], r["leader_arrival"]))
                im = ax.imshow(data, extent=tr.extent, origin="upper", cmap="plasma", zorder=1)
                cb = fig.colorbar(im, ax=ax, label="t_r (UTC, day hh:mm)", shrink=0.85)
                ticks = [t for t in cb.get_ticks() if data.min() <= t <= data.max()]
                cb.set_ticks(ticks)
                cb.set_ticklabels([hhmm(tr.meta["TIME_ORIGIN"], t) for t in ticks])
                self.draw_plan_paths(ax, r["plan"])
                self.finish(fig, ax, "tr_%s.png" % stem, when="all", mapped=np.isfinite(tr.data))

    def draw_plan_paths(self, ax, plan, k=0, with_plan=False):
        """The plan's paths, a colour each from the k-th on; returns the next colour's index."""
        colours = ["#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b", "#e377c2", "#17becf"]
        for a, g in layer_features(self.gpkg, "trajectories"):
            if a["plan"] != plan:
                continue
            label = "%s%s (%s, leaves %s" % (plan + ": " if with_plan else "", a["vehicle"], a["role"],
                                            a["departure_iso"])
            label += ", arrives %s)" % a["arrival_iso"] if a.get("arrival_iso") else ")"
            for n, s in enumerate(lines(g)):
                ax.plot(s[:, 0], s[:, 1], color=colours[k % len(colours)], linewidth=1.6, zorder=6,
                        label=label if n == 0 else None)
                ax.plot(s[0, 0], s[0, 1], "o", color=colours[k % len(colours)], zorder=6)
            k += 1
        return k

    def trajectories(self):
        plans = sorted({r["plan"] for r in self.summary["rendezvous"]})
        if not plans:
            return
        r = Raster(os.path.join(self.work, "time_to_target.tif"))
        fig, ax = self.axes(r, "Rendezvous trajectories (%s)" % ", ".join(plans))
        ax.imshow(np.ma.masked_invalid(r.data), extent=r.extent, origin="upper", cmap="Greys", alpha=0.35, zorder=1)
        k = 0
        for p in plans:  # one colour per path across the plans, each labelled with its plan
            k = self.draw_plan_paths(ax, p, k, with_plan=len(plans) > 1)
        self.finish(fig, ax, "rendezvous_trajectories.png", when="all", mapped=np.isfinite(r.data))


def safe(name):
    return "".join(c if c.isalnum() or c in "-_." else "-" for c in name)


def nice_step(vmax_h):
    for s in (0.25, 0.5, 1, 2, 3, 6, 12, 24):
        if vmax_h / s <= 14:
            return s
    return 48


# Each figure is a job; worker processes draw them side by side (matplotlib is most of the
# export stage's time), forked once Figures has read the products. The longest come first.
def figure_jobs(f):
    rendezvous = [lambda f, k=k: f.rendezvous(k) for k in range(len(f.summary["rendezvous"]))]
    return rendezvous + [
        lambda f: f.value_contours(),
        lambda f: f.trajectories(),
        lambda f: f.scalar_map("deploy_time.tif", "deploy_time.png", "Best departure time t*(x) (UTC)", "viridis",
                               "t* (UTC, day hh:mm)", hours_since=True),
        lambda f: f.scalar_map("time_to_target.tif", "time_to_target.png",
                               "Time to target V(t*(x), x) when leaving at t*", "viridis", "time to target (h)",
                               scale=1 / 3600.0),
        lambda f: f.scalar_map("arrival_time.tif", "arrival_time.png", "Arrival time t* + V (UTC)", "viridis",
                               "arrival (UTC, day hh:mm)", hours_since=True),
        lambda f: f.scalar_map("velocity_gain.tif", "velocity_gain.png",
                               "Velocity gain s / (r V) - 1 of the optimal path from t*", "RdBu_r",
                               "velocity gain (1; > 0 the current helps)", symmetric=True),
        lambda f: mission_figures.mission_map(f, Raster, layer_features, lines),
        lambda f: mission_figures.mission_timeline(f, plt),
        lambda f: mission_figures.mission_comparison(f, plt),
        lambda f: energy_figures.energy_map(f, Raster, layer_features, lines),
        lambda f: energy_figures.energy_schedule(f, plt),
        lambda f: energy_figures.energy_pareto(f, plt),
        lambda f: f.scalar_map("energy_saving.tif", "energy_saving.png",
                               "Energy saved against the minimum-time plan at full speed (each at its best departure)",
                               "viridis", "share of the full-speed energy saved"),
        lambda f: f.scalar_map("depth_saving.tif", "depth_saving.png",
                               "Time saved choosing the travel depth against the best single depth held",
                               "viridis", "time saved (min)", scale=1 / 60.0),
        lambda f: f.scalar_map("depth_at_departure.tif", "depth_at_departure.png",
                               "Travel depth to dive to at the best departure t*_D", "cividis_r", "depth (m)"),
        lambda f: f.scalar_map("depth_vs_depth_average.tif", "depth_vs_depth_average.png",
                               "The plan on the depth-averaged current minus the depth plan (each at its t*)",
                               "RdBu_r", "difference (min; > 0: the depth plan is faster)", symmetric=True,
                               scale=1 / 60.0),
        lambda f: ensemble_figures.ensemble_arrivals(f, plt),
        lambda f: ensemble_figures.ensemble_fragility(f, Raster),
    ]


_figures = None  # the products, read once before the workers fork
_jobs = []


def _exit_on_sigterm(signum, frame):
    sys.exit(128 + signum)  # unwinds through save(), which removes its temporary file


def _end_with_parent():
    """A worker ends when the export stage's python does (SIGTERM'd with the stage), so that
    no figure is still being drawn after it: prctl(PR_SET_PDEATHSIG, SIGTERM)."""
    signal.signal(signal.SIGTERM, _exit_on_sigterm)
    ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGTERM)
    if os.getppid() == 1:
        os._exit(1)


def _draw(k):
    _figures.written, _figures.hidden = [], []
    _jobs[k](_figures)
    return _figures.written, _figures.hidden


def main():
    global _figures, _jobs
    args = sys.argv[1:]
    told = bool(args) and args[0] == "--when-told"
    if told:
        args = args[1:]
    if len(args) != 1:
        print(__doc__, file=sys.stderr)
        return 2
    if told and sys.stdin.readline().strip() != "draw":
        return 0  # the export failed before its products were complete: nothing to draw
    f = _figures = Figures(args[0])
    _jobs = figure_jobs(f)
    workers = max(1, min(len(os.sched_getaffinity(0)), 4))
    # Closed, not terminated, when every figure is drawn: terminate() SIGTERMs workers that wait
    # for a task on the queue's lock, which the pool holds while it ends, and a worker whose
    # SIGTERM handler then unwinds could wait on that lock for ever (seen once under load, the
    # export stage hung with its make_figures.py). A closed pool's workers take their sentinel
    # and end; terminate() stays for a failure, where the stage fails anyway.
    pool = multiprocessing.get_context("fork").Pool(workers, initializer=_end_with_parent)
    try:
        drawn = pool.map(_draw, range(len(_jobs)), chunksize=1)
        pool.close()
    except BaseException:
        pool.terminate()
        raise
    finally:
        pool.join()
    f.written = [w for written, _ in drawn for w in written]
    f.hidden = [h for _, hidden in drawn for h in hidden]
    print("make_figures: wrote %s" % ", ".join(f.written), file=sys.stderr)
    if f.hidden:
        print("make_figures: mapped cells under an obstacle fill: %s" % ", ".join(
            "%s %.1f %%" % (name, 100 * h) for name, h in f.hidden), file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
