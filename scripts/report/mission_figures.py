"""The figures of a multi-stage mission (docs/missions.md), for make_figures.py:
mission_time.png, the least total mission time over the launch window with the optimal
schedule's legs (blue) and the greedy comparison's (dashed orange) and the sites to scale;
mission_timeline.png, a Gantt chart per schedule (legs, waits, surveys, the recovery and site
windows) above the forecast's water level at the recovery area, so that a wait can be read
against the tide that explains it; mission_comparison.png, both schedules' totals at every
launch time from the launch point."""
import datetime
import os

import numpy as np
from matplotlib.patches import Circle, Patch

import durations

LEG = {"optimal": "#00468c", "greedy": "#e67800"}
SURVEY = "#2ca02c"
WAIT = "#bbbbbb"


def utc(iso):
    """export.json's times: 2018-09-14T08:00Z or 2018-09-14T08:04:02Z, naive UTC as flow.nc's."""
    return datetime.datetime.strptime(iso.replace("Z", ""), "%Y-%m-%dT%H:%M" if iso.count(":") == 1 else "%Y-%m-%dT%H:%M:%S")


def mission_map(f, Raster, layer_features, lines):
    """`Raster`, `layer_features`, `lines`: make_figures.py's readers."""
    mission = f.summary.get("mission")
    path = os.path.join(f.work, "mission_time.tif")
    if not mission or not os.path.exists(path):
        return
    r = Raster(path)
    data = np.ma.masked_invalid(r.data / 3600.0)
    if data.count() == 0:
        return
    title = "Least total mission time from the best launch time (legs, waits and surveys)"
    fig, ax = f.axes(r, title)
    im = ax.imshow(data, extent=r.extent, origin="upper", cmap="viridis", zorder=1, interpolation="nearest")
    fig.colorbar(im, ax=ax, label="total mission time (h)", shrink=0.85)
    for s in mission["schedules"]:
        first = True
        for a, g in layer_features(f.gpkg, "trajectories"):
            if a["plan"] != ("mission" if s["name"] == "optimal" else "greedy"):
                continue
            for seg in lines(g):
                # The optimal legs wide beneath, the greedy ones thin and dashed on top: both show where they agree.
                optimal = s["name"] == "optimal"
                ax.plot(seg[:, 0], seg[:, 1], color=LEG[s["name"]], linewidth=2.4 if optimal else 1.2,
                        linestyle="-" if optimal else "--", zorder=6.4 if optimal else 6.5,
                        label=("%s schedule, %s" % (s["name"], total_text(s))) if first else None)
                first = False
        p = s["launch_position"]
        if s["name"] == "optimal":
            ax.plot(p["x_m"] / 1e3, p["y_m"] / 1e3, "*", color="white", markeredgecolor="k", markersize=13, zorder=7,
                    label="launch %s" % s["launch"][5:16].replace("T", " "))
    for stop in mission["schedules"][0]["stops"]:
        p = stop["position"]
        ax.add_patch(Circle((p["x_m"] / 1e3, p["y_m"] / 1e3), stop["radius_m"] / 1e3, facecolor="#00468c33",
                            edgecolor="#00468c", linewidth=1.2, zorder=6))
        ax.annotate(stop["name"], (p["x_m"] / 1e3, p["y_m"] / 1e3), xytext=(6, 6), textcoords="offset points",
                    fontsize=7, color="#00468c", zorder=7)
    f.finish(fig, ax, "mission_time.png", when="all", mapped=np.isfinite(r.data))


def total_text(s):
    if s["status"] != "reached" or s["total_s"] is None:
        return s["status"]
    return "total %d h %02d min" % durations.hours_minutes(s["total_s"])


def recovery_water_level(f, stop):
    """The forecast's water level at the model cell nearest the recovery area's centre
    (forecast.nc), as (times, metres); None without forecast.nc."""
    path = os.path.join(f.work, "forecast.nc")
    if not os.path.exists(path):
        return None
    import xarray  # only here: the map figures do not need it

    with xarray.open_dataset(path) as ds:
        if "water_level" not in ds:
            return None
        p = stop["position"]
        d = (ds["lon"].values - p["lon"]) ** 2 + (ds["lat"].values - p["lat"]) ** 2
        if "in_domain" in ds:
            d = np.where(ds["in_domain"].values == 1, d, np.inf)
        row, col = np.unravel_index(int(np.argmin(d)), d.shape)
        level = ds["water_level"].values[:, row, col]
        times = [datetime.datetime.utcfromtimestamp(float(t)) for t in
                 ds["time"].values.astype("datetime64[s]").astype("int64")]
    return times, level


def mission_timeline(f, plt):
    import matplotlib.dates as mdates

    mission = f.summary.get("mission")
    if not mission or not mission["schedules"]:
        return
    schedules = mission["schedules"]
    fig, (ax, tide) = plt.subplots(2, 1, figsize=(9.5, 5.2), dpi=110, sharex=True,
                                   gridspec_kw={"height_ratios": [max(2, len(schedules) + 0.6), 1.4]})
    num = mdates.date2num

    def bar(y, a, b, **kw):
        ax.barh(y, num(b) - num(a), left=num(a), height=0.5, edgecolor="white", **kw)

    ends = []
    for row, s in enumerate(schedules):
        y = len(schedules) - 1 - row
        t = utc(s["launch"])
        ends.append(t)
        for stop in s["stops"]:
            if stop["arrival"] is None:
                break
            arrival = utc(stop["arrival"])
            bar(y, t, arrival, color=LEG[s["name"]])
            t = arrival
            ends.append(t)
            if stop["survey_start"] is None:
                break
            start, end = utc(stop["survey_start"]), utc(stop["survey_end"])
            if start > arrival:
                bar(y, arrival, start, color=WAIT, hatch="///")
            if end > start:
                bar(y, start, end, color=SURVEY)
                ax.text(num(start + (end - start) / 2), y + 0.3, stop["name"], ha="center", va="bottom", fontsize=6.5)
            t = end
            ends.append(t)
        ax.text(num(t), y, "  " + total_text(s), va="center", fontsize=7)
    stops = schedules[0]["stops"]
    for stop in stops:
        w0, w1 = stop["window"]
        if w0 and w1:
            recovery = stop is stops[-1]
            ax.axvspan(num(utc(w0)), num(utc(w1)), color="#e41a1c" if recovery else SURVEY,
                       alpha=0.12 if recovery else 0.15, zorder=0)
            ends.extend([utc(w0), utc(w1)])
    lo, hi = min(ends) - datetime.timedelta(minutes=30), max(ends) + datetime.timedelta(minutes=90)
    ax.set_xlim(num(lo), num(hi))
    ax.set_yticks(range(len(schedules)))
    ax.set_yticklabels([s["name"] for s in reversed(schedules)])
    ax.set_ylim(-0.7, len(schedules) + 0.4)
    ax.set_title("Mission timeline from the launch at %s UTC" % schedules[0]["launch"][:16].replace("T", " "),
                 fontsize=10)
    handles = [Patch(color=LEG["optimal"], label="leg (optimal)"), Patch(color=LEG["greedy"], label="leg (greedy)"),
               Patch(facecolor=WAIT, hatch="///", label="wait"), Patch(color=SURVEY, label="survey"),
               Patch(color=SURVEY, alpha=0.15, label="site window"),
               Patch(color="#e41a1c", alpha=0.12, label="recovery window")]
    ax.legend(handles=handles, loc="upper left", fontsize=6.5, ncol=6, framealpha=0.85)
    level = recovery_water_level(f, stops[-1])
    if level:
        times, metres = level
        keep = [k for k, tt in enumerate(times) if lo <= tt <= hi]
        tide.plot([num(times[k]) for k in keep], [metres[k] for k in keep], color="#1f77b4", linewidth=1.2)
        tide.set_ylabel("water level (m)", fontsize=7)
        tide.set_title("the forecast's water level at the recovery area (forecast.nc)", fontsize=8)
        tide.grid(alpha=0.3)
    tide.xaxis.set_major_locator(mdates.HourLocator(interval=max(1, int((hi - lo).total_seconds() // 3600 // 10))))
    tide.xaxis.set_major_formatter(mdates.DateFormatter("%d %H:%M"))
    tide.set_xlabel("time (UTC)")
    fig.tight_layout()
    f.save(fig, "mission_timeline.png")


def mission_comparison(f, plt):
    """Total mission time against launch time from the launch point, both schedules; the
    launch times at which the greedy schedule misses a window marked on the axis."""
    mission = f.summary.get("mission")
    rows = (mission or {}).get("by_launch_time") or []
    if not rows:
        return
    t = [utc(r["launch"]) for r in rows]
    fig, ax = plt.subplots(figsize=(8.5, 3.6), dpi=110)
    for name, key in (("optimal", "optimal_s"), ("greedy", "greedy_s")):
        ys = [r[key] / 3600.0 if r[key] is not None else np.nan for r in rows]
        ax.plot(t, ys, "-o" if name == "optimal" else "--s", color=LEG[name], markersize=3, linewidth=1.3,
                label="%s schedule" % name)
    missed = [tt for tt, r in zip(t, rows) if r["greedy_s"] is None and r["optimal_s"] is not None]
    if missed:
        ax.plot(missed, [ax.get_ylim()[0]] * len(missed), "x", color=LEG["greedy"], markersize=6, clip_on=False,
                label="greedy misses a window (%d launch times)" % len(missed))
    ax.set_xlabel("launch time (UTC)")
    ax.set_ylabel("total mission time (h)")
    p = mission["schedules"][0]["launch_position"]
    ax.set_title("Total mission time by launch time from the launch point (%.4f, %.4f)" % (p["lon"], p["lat"]),
                 fontsize=10)
    ax.legend(fontsize=7, loc="upper right")
    ax.grid(alpha=0.3)
    fig.autofmt_xdate()
    fig.tight_layout()
    f.save(fig, "mission_comparison.png")
