"""The figures of energy plans (docs/energy.md), for make_figures.py: energy_to_target.png,
the least energy to the target from each cell at its best departure for energy, with the
energy plan's path, the minimum-time plan's path from the same place and the battery budget's
edge; energy_schedule.png, the energy plan's speed through the water and energy used against
the time since departure, next to the minimum-time plan at full speed; energy_pareto.png, the
time-energy trade-off from the plan's place by time weight."""
import os

import numpy as np

import durations

ENERGY = "#00468c"
TIME = "#e67800"


def energy_map(f, Raster, layer_features, lines):
    """`Raster`, `layer_features`, `lines`: make_figures.py's readers."""
    plan = f.summary.get("energy")
    path = os.path.join(f.work, "energy_to_target.tif")
    if not plan or not os.path.exists(path):
        return
    r = Raster(path)
    data = np.ma.masked_invalid(r.data)
    if data.count() == 0:
        return
    fig, ax = f.axes(r, "Least energy to the target E(t*_E(x), x), the vehicle choosing its speed, leaving at its "
                        "best departure for energy")
    im = ax.imshow(data, extent=r.extent, origin="upper", cmap="viridis", zorder=1, interpolation="nearest")
    fig.colorbar(im, ax=ax, label="energy to target (Wh)", shrink=0.85)
    if plan.get("battery_wh"):
        ys = np.linspace(r.extent[3], r.extent[2], data.shape[0])
        xs = np.linspace(r.extent[0], r.extent[1], data.shape[1])
        ax.contour(xs, ys, data.filled(np.nan), levels=[plan["battery_wh"]], colors="white", linewidths=1.4,
                   zorder=5)
        ax.plot([], [], color="white", linewidth=1.4, label="battery budget %.0f Wh reached" % plan["battery_wh"])
    for a, g in layer_features(f.gpkg, "trajectories"):
        if a["plan"] != "energy":
            continue
        for n, seg in enumerate(lines(g)):
            ax.plot(seg[:, 0], seg[:, 1], color=ENERGY, linewidth=2.2, zorder=6,
                    label="energy plan, leaves %s: %.1f Wh, %s" % (
                        plan["departure"][5:16].replace("T", " "), plan["predicted_wh"], hours(plan["duration_s"]))
                    if n == 0 else None)
    p = plan["position"]
    ax.plot(p["x_m"] / 1e3, p["y_m"] / 1e3, "*", color="white", markeredgecolor="k", markersize=13, zorder=7,
            label="least-energy deployment (%.0f %% below full speed)" % (100 * plan["saving"]))
    f.finish(fig, ax, "energy_to_target.png", when="all", mapped=np.isfinite(r.data))


def hours(s):
    return "%d h %02d min" % durations.hours_minutes(s) if s is not None else "lost"


def energy_schedule(f, plt):
    plan = f.summary.get("energy")
    if not plan or not plan.get("schedule"):
        return
    s = np.array([[np.nan if v is None else v for v in row] for row in plan["schedule"]], dtype=float)
    t_h = s[:, 0] / 3600.0
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(8.5, 5.6), dpi=110, sharex=True)
    ax1.step(t_h, s[:, 1], where="post", color=ENERGY, linewidth=1.6, label="energy plan: speed through the water")
    tp = plan["time_plan"]
    top = f.summary["vehicle"]["speed_mps"]
    ax1.hlines(top, 0, tp["duration_s"] / 3600.0, color=TIME, linestyles="--", linewidth=1.4,
               label="minimum-time plan: full speed %.1f m/s" % top)
    ax1.set_ylabel("speed (m/s)")
    ax1.set_ylim(0, top * 1.15)
    ax1.legend(loc="lower right", fontsize=7)
    ax1.set_title("Energy plan from %s: the speed schedule and the energy it uses" % plan["departure"].replace("T", " "),
                  fontsize=10)
    ax2.plot(t_h, s[:, 2], color=ENERGY, linewidth=1.6,
             label="energy plan: %.1f Wh in %s" % (plan["flown_wh"], hours(plan["duration_s"])))
    ax2.plot([0, tp["duration_s"] / 3600.0], [0, tp["energy_wh"]], color=TIME, linestyle="--", linewidth=1.4,
             label="minimum-time plan from there (leaves %s): %.1f Wh in %s" % (
                 tp["departure"][11:16], tp["energy_wh"], hours(tp["duration_s"])))
    if plan.get("battery_wh"):
        ax2.axhline(plan["battery_wh"], color="#888", linewidth=1, linestyle=":", label="battery budget")
    ax2.set_xlabel("time since departure (h)")
    ax2.set_ylabel("energy used (Wh)")
    ax2.legend(loc="upper left", fontsize=7)
    fig.text(0.01, 0.005, "tideplan %s, scenario %s, times UTC" % (
        f.summary["provenance"].get("TIDEPLAN_VERSION", ""), f.name), fontsize=6, color="#555")
    fig.tight_layout()
    f.save(fig, "energy_schedule.png")


def energy_pareto(f, plt):
    """The time-energy trade-off from the energy plan's place: the least-cost plan at each time
    weight (vehicle.cost.pareto_time_weights), flown, and the minimum-time plan at full speed."""
    plan = f.summary.get("energy")
    points = [p for p in (plan or {}).get("pareto", []) if p.get("duration_s") and p.get("energy_wh")]
    if len(points) < 2:
        return
    tp = plan["time_plan"]
    fig, ax = plt.subplots(figsize=(7.5, 4.8), dpi=110)
    t = [p["duration_s"] / 3600.0 for p in points]
    e = [p["energy_wh"] for p in points]
    ax.plot(t, e, "o-", color=ENERGY, linewidth=1.6, label="least energy + weight x time, flown")
    for p, x, y in zip(points, t, e):
        ax.annotate("%g J/s, leaves %s" % (p["time_weight_j_per_s"], p["departure"][11:16]), (x, y),
                    xytext=(6, 4), textcoords="offset points", fontsize=7)
    ax.plot([tp["duration_s"] / 3600.0], [tp["energy_wh"]], "s", color=TIME, markersize=8,
            label="minimum-time plan at full speed (leaves %s)" % tp["departure"][11:16])
    if plan.get("battery_wh"):
        ax.axhline(plan["battery_wh"], color="#888", linewidth=1, linestyle=":", label="battery budget")
    ax.set_xlabel("time under way (h)")
    ax.set_ylabel("energy used (Wh)")
    ax.set_title("Time against energy from %.4f N, %.4f E: the trade-off by time weight" % (
        plan["position"]["lat"], plan["position"]["lon"]), fontsize=10)
    ax.legend(loc="upper right", fontsize=7)
    fig.text(0.01, 0.005, "tideplan %s, scenario %s, times UTC" % (
        f.summary["provenance"].get("TIDEPLAN_VERSION", ""), f.name), fontsize=6, color="#555")
    fig.tight_layout()
    f.save(fig, "energy_pareto.png")
