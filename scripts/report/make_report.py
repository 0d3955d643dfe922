"""report.html: one self-contained page (figures embedded as base64, no external links) an
operator opens offline: the recommendation (best deployment), the rendezvous plans, the
figures, provenance and stage timings. Reads export.json, run.json and figures/*.png of a
staging or output folder. Usage: make_report.py WORK_DIR"""
import base64
import datetime
import html
import json
import os
import re
import sys

import durations

FIGURE_ORDER = ["energy_schedule", "energy_pareto", "qgis_energy", "energy_to_target", "energy_saving",
                "qgis_depth", "depth_saving", "depth_at_departure", "depth_vs_depth_average", "mission_timeline", "mission_comparison", "qgis_mission", "mission_time", "ensemble_arrivals",
                "ensemble_fragility", "qgis_time_to_target", "qgis_rendezvous",
                "value_contours", "deploy_time", "time_to_target",
                "arrival_time", "velocity_gain"]

# What each figure shows, by its name (rendezvous and t_r figures by prefix).
CAPTIONS = {
    "qgis_time_to_target": "tideplan.qgs as QGIS draws it: time to target V(t*, x) with the optimal paths, "
                           "isochrones (labelled), the target disc and the departure points.",
    "qgis_rendezvous": "tideplan.qgs as QGIS draws it: the rendezvous bands (semi-transparent, one colour per "
                       "follower), the same-time arrival lines and the plans' paths.",
    "value_contours": "Least time to target V(t, x) for leaving at the departure in the title (the study's figure: "
                      "export.value_contours_after past the window start), level curves export.value_contours_step apart.",
    "deploy_time": "Best departure time t*(x) from each cell (UTC clock time).",
    "time_to_target": "Time to target V(t*(x), x) when leaving each cell at its best departure time.",
    "arrival_time": "Arrival time t* + V at the target from each cell (UTC clock time).",
    "velocity_gain": "Velocity gain s / (r V) - 1: how much the currents shorten the trip (negative: they oppose).",
    "rendezvous_trajectories": "The rendezvous plans' paths, leader and followers, to the target.",
    "forecast_overview": "The forecast: land, depth and the currents at peak flood and ebb.",
    "qgis_mission": "tideplan.qgs as QGIS draws it: total mission time with the optimal (blue) and greedy (dashed "
                    "orange) legs, the sites to scale and the stops labelled with their survey start.",
    "mission_timeline": "The mission from its launch: legs, waits and surveys of the optimal schedule (one value "
                        "function over all the stages) and of the greedy one (each leg as early as possible), the "
                        "recovery window shaded, and the forecast's water level at the recovery area beneath.",
    "mission_comparison": "Total mission time by launch time from the launch point: the optimal schedule and the "
                          "greedy one; crosses where flying each leg as early as possible misses a window.",
    "energy_to_target": "Least energy to the target from each cell at its best departure for energy, the vehicle "
                        "choosing its speed, with the energy plan's path and the battery budget's edge (white).",
    "energy_schedule": "The energy plan's speed schedule (speed through the water to hold from each waypoint) and "
                       "the energy it uses, against the minimum-time plan at full speed from the same place.",
    "qgis_energy": "tideplan.qgs as QGIS draws it: the least energy to the target at each cell's best departure for "
                   "energy, with the energy plan's and the minimum-time deployment's paths.",
    "energy_pareto": "The time-energy trade-off from the energy plan's place: the least-cost plan at each time weight "
                     "(what a second under way is worth in joules), flown, against the minimum-time plan at full speed.",
    "energy_saving": "Share of the energy the energy plan saves against the minimum-time plan at full speed, "
                     "each leaving at its own best departure.",
    "mission_time": "Least total mission time from each cell at its best launch time, with the optimal (blue) and "
                    "greedy (dashed orange) legs and the sites to scale.",
}
CAPTIONS.update({
    "depth_saving": "Time the vehicle saves by choosing its travel depth on the way (diving where the ebb runs "
                    "slower at depth, climbing where the surface carries it), against the best single depth held "
                    "throughout; each leaving at its own best departure.",
    "qgis_depth": "tideplan.qgs as QGIS draws it: the time choosing the travel depth saves against the best single "
                  "depth held, with the depth plans' paths.",
    "depth_at_departure": "The travel depth to dive to after launch, leaving at the best departure t*_D.",
    "depth_vs_depth_average": "The plan on the depth-averaged current (what a 2-D plan sees) minus the depth plan: "
                              "red where the 2-D plan promises a slower trip, blue a faster one than any depth gives.",
    "ensemble_arrivals": "The best deployment's arrival time in each forecast member: steered by the member's own "
                         "value function (what a vehicle re-planning on that forecast would do) and flown by the "
                         "central plan's headings (what a vehicle that does not re-plan would do); the central "
                         "forecast's promise and the deadline as lines.",
    "ensemble_fragility": "Where the central plan is fragile: leaving each cell at the central forecast's t*, how much "
                          "longer the 90th-percentile member takes than the central forecast promises; outlined, "
                          "the cells from which some member cannot arrive at all.",
})
PREFIX_CAPTIONS = [
    ("rendezvous_", "Rendezvous %s: arrival mismatch when leaving with the leader, the same-time line and the "
                    "band within eps, with the plan's paths."),
    ("tr_", "Rendezvous %s: the departure t_r at which the follower arrives with the leader."),
]


def caption(name):
    stem = name[:-4]
    if stem in CAPTIONS:
        return CAPTIONS[stem]
    for prefix, text in PREFIX_CAPTIONS:
        if stem.startswith(prefix):
            return text % stem[len(prefix):].replace("_", " / ", 1)
    return stem


def load(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def esc(v):
    return html.escape("" if v is None else str(v))


def duration(s):
    if s is None:
        return "-"
    h, m = durations.hours_minutes(s)
    return "%dh %02dmin" % (h, m) if h else "%d min" % m


ISO_TIME = re.compile(r"^\d{4}-\d\d-\d\dT[\d:]+Z$")


def cell(c):
    # Hashes and paths may break anywhere; words never do, and a time or a short name
    # ("deployment/lauv-1", which a narrow column would break at its hyphen) stays on one line.
    text = "" if c is None else str(c)
    if ISO_TIME.match(text) or (" " not in text and len(text) <= 24):
        return "<td class=nobreak>%s</td>" % esc(text)
    return "<td class=long>%s</td>" % esc(text) if " " not in text else "<td>%s</td>" % esc(text)


def nobreak(text):
    """Text that stays on one line in running prose: a time is read whole."""
    return "<span class=nobreak>%s</span>" % esc(text)


def table(rows, head):
    out = ["<table><tr>" + "".join("<th>%s</th>" % esc(h) for h in head) + "</tr>"]
    for r in rows:
        out.append("<tr>" + "".join(cell(c) for c in r) + "</tr>")
    return "\n".join(out + ["</table>"])


def position(p):
    return "%.5f N, %.5f E (x %.0f m, y %.0f m)" % (p["lat"], p["lon"], p["x_m"], p["y_m"]) if p else "-"


def figures(work):
    folder = os.path.join(work, "figures")
    if not os.path.isdir(folder):
        return []
    names = sorted(n for n in os.listdir(folder) if n.endswith(".png") and not n.startswith("."))
    names.sort(key=lambda n: (FIGURE_ORDER.index(n[:-4]) if n[:-4] in FIGURE_ORDER else len(FIGURE_ORDER), n))
    out = []
    for n in names:
        with open(os.path.join(folder, n), "rb") as f:
            out.append((n, base64.b64encode(f.read()).decode("ascii")))
    return out


def energy_section(e):
    """The energy plan: what it saves against full speed and what it costs in time."""
    out = ["<h2>Energy plan: least energy, the vehicle choosing its speed</h2>"]
    tp = e["time_plan"]
    weight = e.get("time_weight_j_per_s") or 0
    out.append("<div class=best><p><b>Deploy at %s</b></p><p><b>Leave at %s UTC</b>, arrive after <b>%s</b> using "
               "<b>%.1f Wh</b> (E predicts %.1f Wh), at %.1f to %.1f m/s through the water (the speed schedule is in "
               "the waypoints).</p><p>Against the minimum-time plan at full speed from the same place (leaving at %s, "
               "%s, %.1f Wh): <b>%.0f %% less energy</b> for <b>%s longer</b> under way.</p>"
               "<p class=meta>Least %s over %d candidate cells%s.</p></div>" % (
                   esc(position(e["position"])), nobreak(e["departure"]), esc(duration(e["duration_s"])),
                   e["flown_wh"] or float("nan"), e["predicted_wh"], e["min_speed_mps"] or 0, e["max_speed_mps"] or 0,
                   nobreak(tp["departure"]), esc(duration(tp["duration_s"])), tp["energy_wh"], 100 * e["saving"],
                   esc(duration((e["duration_s"] or 0) - tp["duration_s"])),
                   "energy" if not weight else "energy plus %g J per second under way" % weight,
                   e.get("candidate_cells", 0),
                   "; battery budget %.0f Wh" % e["battery_wh"] if e.get("battery_wh") else ""))
    rows = [("%g J/s" % p["time_weight_j_per_s"], p["departure"], duration(p["duration_s"]),
             "%.1f" % p["energy_wh"] if p.get("energy_wh") is not None else "lost") for p in e.get("pareto", [])]
    if len(rows) > 1:
        rows.append(("minimum time (full speed)", tp["departure"], duration(tp["duration_s"]), "%.1f" % tp["energy_wh"]))
        out.append("<p>The trade-off from the same place: the plan of least energy plus the time weight times the "
                   "time under way, for each weight.</p>")
        out.append(table(rows, ["time weight", "leaves (UTC)", "under way", "energy (Wh)"]))
    return out


def depth_section(d):
    """Travel depth: the depth plan, and where and by how much choosing the depth beats the best
    single depth."""
    def short(s):
        return "%.0f s" % s if s is not None and abs(s) < 60 else duration(s)
    depths = ", ".join("%g m" % z for z in d["depths_m"])
    starts = ", ".join("%g m: %d" % (z, c) for z, c in zip(d["depths_m"], d["cells_starting_at"]))
    out = ["<h2>Travel depth: the vehicle choosing its depth</h2>"]
    plan = d.get("plan")
    if plan:
        fixed = ("holding %g m from the same place (leaving at %s) takes %s" % (
            plan["fixed_depth_m"], nobreak(plan["fixed_departure"]), esc(duration(plan["fixed_duration_s"])))
                 if plan.get("fixed_duration_s") is not None else "no single depth held reaches the target from there")
        out.append("<div class=best><p><b>Deploy at %s</b></p><p><b>Leave at %s UTC</b>, dive to <b>%g m</b>: "
                   "arrive after <b>%s</b> (L predicts %s) with %d change%s of depth on the way (the depth to hold "
                   "from each waypoint is in waypoints/depth_*.csv); %s.</p></div>" % (
                       esc(position(plan["position"])), nobreak(plan["departure"]), plan["start_depth_m"],
                       esc(duration(plan["duration_s"])), esc(duration(plan["predicted_s"])), plan["depth_changes"],
                       "" if plan["depth_changes"] == 1 else "s", fixed))
    out.append("<p>Travelling at %s below the surface, diving and climbing at %.2f m/s where that pays: of %d cells "
               "that reach the target, choosing the depth saves <b>more than a minute in %d</b> against the best "
               "single depth held throughout; <b>at most %s (%.0f %%)</b>, from %s. Median %s, 95th percentile "
               "%s.</p><p>Against the plan on the depth-averaged current (a 2-D plan): median %s %s; more than a "
               "minute apart in %d cells.</p><p class=meta>Best depth to dive to at t*_D, cells: %s.</p>" % (
                   esc(depths), d["vertical_speed_mps"], d["cells"], d["cells_saving_minute"],
                   esc(short(d["max_saving_s"])), 100 * d["max_saving_share"], esc(position(d["max_saving_position"])),
                   esc(short(max(0, d["median_saving_s"]))), esc(short(max(0, d["p95_saving_s"]))),
                   esc(short(abs(d["median_vs_depth_average_s"]))),
                   "faster choosing the depth" if d["median_vs_depth_average_s"] >= 0 else "slower choosing the depth",
                   d["cells_depth_average_off_minute"], esc(starts)))
    return out


def mission_section(mission):
    """The mission plan: per schedule and stop its times, and what planning it as one value
    function gained over flying each leg as early as possible."""
    out = ["<h2>Recommendation: mission plan</h2>"]
    schedules = mission.get("schedules", [])
    if not schedules:
        return out + ["<p class=warn>No launch can complete the mission inside its windows.</p>"]
    optimal = schedules[0]
    p = optimal["launch_position"]
    if optimal["status"] == "reached":
        out.append("<div class=best><p><b>Launch at %s UTC</b> from %s; recovered at <b>%s UTC</b>, total <b>%s</b>.</p>"
                   "</div>" % (nobreak(optimal["launch"]), esc(position(p)), nobreak(optimal["end"]),
                               esc(duration(optimal["total_s"]))))
    else:
        out.append("<p class=warn>The optimal schedule from %s at %s is %s.</p>" % (
            esc(position(p)), esc(optimal["launch"]), esc(optimal["status"])))
    rows = []
    for s in schedules:
        for stop in s["stops"]:
            window = "%s to %s" % tuple(w or "-" for w in stop["window"]) if any(stop["window"]) else "any time"
            rows.append((s["name"], stop["name"], stop["arrival"] or "-", duration(stop["wait_s"]),
                         stop["survey_start"] or "-", stop["survey_end"] or "-", duration(stop["survey_s"]),
                         "%.0f" % stop["leg_length_m"] if stop["leg_length_m"] is not None else "-", window,
                         "yes" if stop["window_met"] else "no"))
    out.append(table(rows, ["schedule", "stop", "arrives (UTC)", "waits", "survey starts (UTC)", "survey ends (UTC)",
                            "survey", "leg length (m)", "arrival window", "window met"]))
    greedy = next((s for s in schedules if s["name"] == "greedy"), None)
    if greedy:
        if greedy["status"] == "reached" and optimal["status"] == "reached":
            saved = greedy["total_s"] - optimal["total_s"]
            if abs(saved) <= 0.005 * optimal["total_s"]:
                verdict = "the same within the plans' accuracy (%+.0f s)" % -saved
            else:
                verdict = "planning it as one value function saves <b>%s</b>" % esc(duration(saved))
            out.append("<p>Flown greedily from the same launch (each leg as early and as fast as possible), the "
                       "mission takes %s: %s.</p>" % (esc(duration(greedy["total_s"])), verdict))
        else:
            out.append("<p>Flown greedily from the same launch the mission is %s (it misses a window).</p>" %
                       esc(greedy["status"]))
    rows = mission.get("by_launch_time") or []
    both = [r for r in rows if r["optimal_s"] is not None and r["greedy_s"] is not None]
    only = [r for r in rows if r["optimal_s"] is not None and r["greedy_s"] is None]
    if rows:
        text = "Over the %d allowed launch times from this point: " % len(rows)
        if both:
            most = max(both, key=lambda r: r["greedy_s"] - r["optimal_s"])
            saved = max(0.0, most["greedy_s"] - most["optimal_s"])
            text += "where both complete the mission, the optimal plan is shorter by up to %s (leaving at %s); " % (
                esc(duration(saved) if saved >= 60 else "%.0f s" % saved), esc(most["launch"]))
        text += "at %d launch times only the optimal plan completes it inside its windows." % len(only)
        out.append("<p>%s</p>" % text)
    return out


def ensemble_section(e):
    """Forecast uncertainty: the best deployment over the members, and the rendezvous odds."""
    out = ["<h2>Forecast uncertainty: %d members</h2>" % e["members"]]
    plan = e.get("plan")
    if not plan:
        return out + ["<p class=warn>No best deployment to fly in the members.</p>"]
    central = plan["central_time_s"]
    rows = []
    for key, label in (("own_feedback_s", "re-planned on each member (its own value function)"),
                       ("plan_headings_s", "the central plan's headings, then homing")):
        values = plan[key]
        done = sorted(v for v in values if v is not None)
        if done:
            rank = -(-9 * len(values) // 10)  # nearest rank, ceil(0.9 n); members that do not arrive rank last
            p90 = done[rank - 1] if rank <= len(done) else None
            rows.append((label, "%d of %d" % (len(done), len(values)), duration(done[len(done) // 2]),
                         duration(p90) if p90 is not None else "more than 10 % do not arrive", duration(done[-1]),
                         "%+.0f min" % ((done[len(done) // 2] - central) / 60)))
        else:
            rows.append((label, "0 of %d" % len(values), "-", "-", "-", "-"))
    out.append("<p>The best deployment leaves at %s UTC; the central forecast promises %s to the target. Over the "
               "%d members (statistic for the robust departure: %s):</p>" % (
                   nobreak(plan["departure"]), esc(duration(central)), e["members"], esc(e["statistic"])))
    out.append(table(rows, ["flown", "members arriving", "median time", "90th percentile", "worst",
                            "median minus central"]))
    if plan.get("robust_departure"):
        out.append("<p>From the same place the robust departure is %s UTC, with a %s time to target of %s.</p>" % (
            nobreak(plan["robust_departure"]), esc(e["statistic"]), esc(duration(plan["robust_time_s"]))))
    if e.get("deadline"):
        out.append("<p>Deadline %s UTC: the map <i>deadline_probability</i> gives the share of members arriving "
                   "by it from each cell at its robust departure.</p>" % nobreak(e["deadline"]))
    if e.get("rendezvous"):
        rows = [(r["plan"], r["follower"], duration(r["band_s"]), r["members"],
                 "%.0f %%" % (100 * r["probability"]) if r["probability"] is not None else "-")
                for r in e["rendezvous"]]
        out.append(table(rows, ["rendezvous", "follower", "band eps", "members", "arrive within eps"]))
    return out


def report(work):
    ex = load(os.path.join(work, "export.json")) or {}
    run = load(os.path.join(work, "run.json")) or {}
    prov = ex.get("provenance", {})
    best = ex.get("best_deployment")
    parts = []
    parts.append("<h1>tideplan: %s</h1>" % esc(ex.get("scenario")))
    if prov.get("SYNTHETIC_FORECAST") == "YES":
        parts.append("<div class=synthetic role=alert><b>SYNTHETIC FORECAST.</b> These products are made from a "
                     "synthetic forecast (tideplan-synth-forecast on the real shoreline), not from an estuary "
                     "model's output: they show what tideplan does, not where to deploy. Not for operations.</div>")
    parts.append("<p class=meta>Window %s to %s (last departure), horizon %s UTC. Vehicle %s at %s m/s. "
                 "Run %s finished %s.</p>" % (
                     esc(prov.get("WINDOW_START")), esc(prov.get("WINDOW_LAST_DEPARTURE")), esc(prov.get("HORIZON_END")),
                     esc(ex.get("vehicle", {}).get("name")), esc(ex.get("vehicle", {}).get("speed_mps")),
                     esc(run.get("run_id")), esc(run.get("finished"))))
    if ex.get("mission"):
        # With a mission the plan is the recommendation; the single leg follows it, named for what it is.
        parts.extend(mission_section(ex["mission"]))
        parts.append("<h2>Direct to the recovery area (single leg, no surveys)</h2>")
    else:
        parts.append("<h2>Recommendation: best deployment</h2>")
    area = ex.get("candidate_area") or "all water cells"
    if best:
        gain = best.get("velocity_gain")
        # One arrival time on the page: the best deployment's own optimal path (the trajectory
        # table's), with V's prediction beside it when they differ.
        vehicle = ex.get("vehicle", {}).get("name")
        path = next((t for t in ex.get("trajectories", []) if t.get("name") == "deployment/%s" % vehicle
                     and t.get("arrival")), None)
        arrival, trip = (path["arrival"], path["duration_s"]) if path else (best["arrival"], best["time_to_target_s"])
        predicted = (" (V(t*, x) predicts %s)" % nobreak(best["arrival"])) if path and best["arrival"] != path["arrival"] else ""
        parts.append("<div class=best><p><b>Deploy at %s</b></p><p><b>Leave at %s UTC</b>, %s "
                     "after <b>%s</b>; velocity gain %s.</p><p class=meta>Least time to target over %d candidate cells "
                     "(%s) and the allowed departures %s.</p></div>" % (
                         esc(position(best["position"])), nobreak(best["departure"]), nobreak("arrive at the target at %s UTC" % arrival) + predicted,
                         esc(duration(trip)),
                         "%+.0f %%" % (100 * gain) if gain is not None else "unknown (path lost)",
                         best.get("candidate_cells", 0), esc(area),
                         esc(", ".join("%s to %s" % tuple(a) for a in ex.get("allowed_departures", [])) or "whole window")))
    else:
        parts.append("<p class=warn>No candidate cell (%s) can reach the target within the window.</p>" % esc(area))
    if ex.get("energy"):
        parts.extend(energy_section(ex["energy"]))
    if ex.get("depth"):
        parts.extend(depth_section(ex["depth"]))
    if ex.get("ensemble"):
        parts.extend(ensemble_section(ex["ensemble"]))
    t = ex.get("target", {})
    parts.append("<p>Target: %s, radius %s m.</p>" % (esc(position(t) if t else "-"), esc(t.get("radius_m"))))

    if ex.get("rendezvous"):
        parts.append("<h2>Rendezvous plans</h2>")
        rows = [(r["plan"], r["follower"], r["mode"], position(r["leader_start"]), r["leader_departure"],
                 r["leader_arrival"] or "unreachable", duration(r["band_s"]), r["band_cells"], r["free_feasible_cells"])
                for r in ex["rendezvous"]]
        parts.append(table(rows, ["plan", "follower", "departure rule", "leader start", "leader leaves (UTC)",
                                  "leader arrives (UTC)", "band eps", "cells in band", "cells with a matching t_r"]))
    if ex.get("trajectories"):
        parts.append("<h2>Trajectories</h2>")
        def speed(t):
            # The energy plan follows its speed schedule: its range, not the top speed.
            e = ex.get("energy")
            if t["name"].startswith("energy/") and e and e.get("min_speed_mps") is not None:
                return "%.1f-%.1f" % (e["min_speed_mps"], e["max_speed_mps"])
            return t["speed_mps"]
        rows = [(t["name"], t["status"], speed(t), position(t["start"]), t["departure"], t["arrival"] or "-",
                 duration(t["duration_s"]), "%.0f" % t["length_m"] if t["length_m"] is not None else "-",
                 "%+.0f" % t["mismatch_s"] if t["mismatch_s"] is not None else "-") for t in ex["trajectories"]]
        parts.append(table(rows, ["trajectory", "status", "speed (m/s)", "start", "departs (UTC)", "arrives (UTC)",
                                  "duration", "length (m)", "arrives after the leader (s)"]))
        parts.append("<p class=meta>Waypoints (lat, lon, time, speed) in waypoints/*.csv and *.kml; all vectors in "
                     "tideplan.gpkg.</p>")

    figs = figures(work)
    if figs:
        parts.append("<h2>Figures</h2>")
        for name, data in figs:
            parts.append("<figure><img alt='%s' src='data:image/png;base64,%s'><figcaption>%s</figcaption></figure>" % (
                esc(name), data, esc(caption(name))))

    parts.append("<h2>Run</h2>")
    stages = run.get("stages", [])
    if stages:
        # An up-to-date stage shows the figures of the run that produced its outputs.
        parts.append(table([(s["stage"], s["status"] + (" (made by %s)" % s["produced_by"] if s.get("produced_by") else ""),
                             "%.2f s" % s["wall_s"] if "wall_s" in s else "-",
                             "%.0f MiB" % s["peak_memory_mib"] if "peak_memory_mib" in s else "-", " ".join(s["outputs"]))
                            for s in stages], ["stage", "status", "wall time", "peak memory", "outputs"]))
        parts.append("<p class=meta>Total %.1f s on %s.</p>" % (run.get("total_wall_s", 0), esc(run.get("host"))))
    parts.append("<h2>Provenance</h2>")
    parts.append(table(sorted(prov.items()), ["key", "value"]))
    if run.get("inputs"):
        parts.append(table([(i["path"], i["bytes"], i["sha256"]) for i in run["inputs"]], ["input", "bytes", "sha256"]))
    if run.get("versions"):
        parts.append(table(sorted(run["versions"].items()), ["software", "version"]))
    style = ("body{font-family:sans-serif;max-width:1100px;margin:1em auto;color:#222}"
             "table{border-collapse:collapse;margin:.5em 0;font-size:13px}td,th{border:1px solid #ccc;padding:3px 6px;"
             "text-align:left;vertical-align:top;overflow-wrap:break-word}th{background:#eee}td.long{word-break:break-all}.nobreak{white-space:nowrap}"
             ".synthetic{background:#fff3cd;border:2px solid #b8860b;padding:.5em 1em;margin:1em 0}"
             ".best{background:#eef7ee;border-left:5px solid #2ca02c;padding:.3em 1em}.warn{color:#b00}"
             ".meta{color:#555;font-size:13px}figure{margin:1em 0}img{max-width:100%;border:1px solid #ddd}")
    return ("<!DOCTYPE html>\n<html lang=en><head><meta charset=utf-8><title>tideplan %s</title><style>%s</style>"
            "</head><body>\n%s\n<p class=meta>Generated %s UTC by tideplan %s (commit %s).</p></body></html>\n" % (
                esc(ex.get("scenario")), style, "\n".join(parts),
                datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%MZ"),
                esc(prov.get("TIDEPLAN_VERSION")), esc(prov.get("TIDEPLAN_GIT_COMMIT"))))


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    work = sys.argv[1]
    ex = load(os.path.join(work, "export.json"))
    if ex is not None and not ex.get("report", True):
        return 0
    out = os.path.join(work, "report.html")
    tmp = os.path.join(work, ".tmp-%d-report.html" % os.getpid())
    with open(tmp, "w") as f:
        f.write(report(work))
    os.replace(tmp, out)
    print("make_report: wrote %s" % out, file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
