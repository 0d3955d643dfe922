"""The figures of an ensemble of forecasts (docs/ensembles.md), for make_figures.py:
ensemble_arrivals.png, the histogram of the best deployment's arrival times over the members,
flown by each member's own feedback law and by the central plan's headings, against the
central forecast's promise and the deadline; ensemble_fragility.png, where the central plan is
fragile: how much longer than the central forecast promises the 90th-percentile member takes
when leaving at the central t*, with the cells from which some member cannot arrive outlined."""
import datetime
import os

import numpy as np

from mission_figures import utc


def ensemble_arrivals(f, plt):
    e = f.summary.get("ensemble")
    plan = (e or {}).get("plan")
    if not plan:
        return
    import matplotlib.dates as mdates

    leave = utc(plan["departure"])
    central = leave + datetime.timedelta(seconds=plan["central_time_s"])
    fig, ax = plt.subplots(figsize=(8.5, 3.8), dpi=110)
    series = [("own", "steered by each member's own value function", "#00468c"),
              ("headings", "the central plan's headings, then homing", "#e67800")]
    arrivals = {}
    for key, label, colour in series:
        values = plan["own_feedback_s" if key == "own" else "plan_headings_s"]
        arrivals[key] = [leave + datetime.timedelta(seconds=v) for v in values if v is not None]
    every = arrivals["own"] + arrivals["headings"] + [central]
    lo, hi = min(every), max(every)
    span = max((hi - lo).total_seconds(), 600.0)
    edges = [mdates.date2num(lo - datetime.timedelta(seconds=0.02 * span)) + k * (1.04 * span / 86400.0) / 16
             for k in range(17)]
    for key, label, colour in series:
        values = plan["own_feedback_s" if key == "own" else "plan_headings_s"]
        missed = sum(v is None for v in values)
        ax.hist([mdates.date2num(t) for t in arrivals[key]], bins=edges, color=colour, alpha=0.55,
                label="%s (%d of %d arrive%s)" % (label, len(arrivals[key]), len(values),
                                                  ", %d aground or late" % missed if missed else ""))
    ax.axvline(mdates.date2num(central), color="k", linewidth=1.5,
               label="central forecast: arrives %s" % central.strftime("%H:%M"))
    if e.get("deadline"):
        deadline = utc(e["deadline"])
        if lo - datetime.timedelta(hours=1) <= deadline <= hi + datetime.timedelta(hours=1):
            ax.axvline(mdates.date2num(deadline), color="#b00000", linestyle="--", linewidth=1.3,
                       label="deadline %s" % deadline.strftime("%H:%M"))
    ax.xaxis_date()
    ax.xaxis.set_major_formatter(mdates.DateFormatter("%d %H:%M"))
    ax.set_xlabel("arrival at the target (UTC)")
    ax.set_ylabel("members")
    ax.yaxis.get_major_locator().set_params(integer=True)
    ax.set_title("The best deployment (leave %s UTC) in %d forecast members" % (leave.strftime("%d %H:%M"), e["members"]),
                 fontsize=10)
    ax.legend(fontsize=7, loc="upper right")
    ax.grid(alpha=0.3)
    fig.autofmt_xdate()
    fig.tight_layout()
    f.save(fig, "ensemble_arrivals.png")


def ensemble_fragility(f, Raster):
    e = f.summary.get("ensemble")
    path = os.path.join(f.work, "central_plan_excess.tif")
    if not e or not os.path.exists(path):
        return
    r = Raster(path)
    data = np.ma.masked_invalid(r.data / 60.0)
    if data.count() == 0:
        return
    fig, ax = f.axes(r, "Where the central plan is fragile: the p90 member's extra time, leaving at the central t*")
    vmax = max(1.0, float(np.nanpercentile(np.abs(r.data / 60.0), 98)))
    im = ax.imshow(data, extent=r.extent, origin="upper", cmap="RdBu_r", vmin=-vmax, vmax=vmax, zorder=1,
                   interpolation="nearest")
    fig.colorbar(im, ax=ax, label="p90 member minus central forecast (min)", shrink=0.85)
    prob_path = os.path.join(f.work, "central_plan_arrive_probability.tif")
    if os.path.exists(prob_path):
        p = Raster(prob_path)
        some_fail = np.where(np.isfinite(p.data), (p.data < 1).astype(float), 0.0)
        if some_fail.any():
            ax.contour(some_fail, levels=[0.5], extent=r.extent, origin="upper", colors="k", linewidths=0.9, zorder=5)
            ax.plot([], [], color="k", linewidth=0.9, label="some member cannot arrive (central t*)")
    plan = e.get("plan")
    if plan:
        pos = plan["position"]
        ax.plot(pos["x_m"] / 1e3, pos["y_m"] / 1e3, "*", color="white", markeredgecolor="k", markersize=13, zorder=7,
                label="best deployment")
    f.finish(fig, ax, "ensemble_fragility.png", when="all", mapped=np.isfinite(r.data))
