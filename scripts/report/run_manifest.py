"""run.json: what a scenario run read, how, with what, how long each stage took and what it
wrote (docs/operations.md). Written by scripts/run-scenario into the staging folder before
the set is published; --summary prints the end-of-run summary from it."""
import argparse
import datetime
import hashlib
import json
import os
import platform
import subprocess
import sys


def sha256(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def file_entry(path, shown=None, recorded=None):
    st = os.stat(path)
    return {"path": shown or path, "bytes": st.st_size, "sha256": recorded or sha256(path),
            "modified": datetime.datetime.fromtimestamp(st.st_mtime, datetime.timezone.utc)
            .strftime("%Y-%m-%dT%H:%M:%SZ")}


def output_files(folder):
    out = []
    for dirpath, dirnames, filenames in os.walk(folder):
        dirnames[:] = sorted(d for d in dirnames if not d.startswith("."))
        for name in sorted(filenames):
            if name.startswith(".") or name in ("run.json", "run.log"):
                continue
            path = os.path.join(dirpath, name)
            out.append(file_entry(path, os.path.relpath(path, folder)))
    return out


def command_output(args):
    try:
        return subprocess.run(args, capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return None


def versions(bin_dir):
    v = {"python": platform.python_version(), "system": platform.platform()}
    for exe in sorted(os.listdir(bin_dir)):
        if exe.startswith("tideplan-"):
            v["tideplan"] = command_output([os.path.join(bin_dir, exe), "--version"])
            break
    v["gdal"] = command_output(["gdal-config", "--version"])
    v["netcdf"] = command_output(["nc-config", "--version"])
    return v


def settings(scenario):
    try:
        import yaml
        with open(scenario) as f:
            text = f.read(1 << 20)
        # The stages refuse anchors and aliases; never expand them here either (json.dump
        # would write an alias bomb out in full).
        if any(isinstance(e, yaml.AliasEvent) for e in yaml.parse(text)):
            raise ValueError("YAML aliases are not accepted")
        given = yaml.safe_load(text) or {}
    except Exception as e:  # the stages validated it; this is a record only
        given = {"unreadable": str(e)[:200]}
    return {"scenario_keys": given, "FORECAST": os.environ.get("FORECAST")}


def write_json_atomically(path, data):
    tmp = os.path.join(os.path.dirname(path), ".tmp-%d-%s" % (os.getpid(), os.path.basename(path)))
    with open(tmp, "w") as f:
        json.dump(data, f, indent=2, default=str)
        f.write("\n")
    os.replace(tmp, path)


def stage_records(timings, previous=None):
    """The stages of this run; an up-to-date stage carries the wall time and memory of the run
    that produced its outputs (from the last set's run.json), with that run's id."""
    before = {}
    for rec in (previous or {}).get("stages", []):
        if "wall_s" in rec:
            before[rec["stage"]] = dict(rec, produced_by=rec.get("produced_by", previous.get("run_id")))
    out = []
    with open(timings) as f:
        for line in f:
            stage, status, wall, rss_kb, outputs = line.rstrip("\n").split("\t")
            rec = {"stage": stage, "status": status, "outputs": outputs.split()}
            if status == "ran":
                rec["wall_s"] = float(wall)
                rec["peak_memory_mib"] = round(float(rss_kb) / 1024.0, 1)
            elif stage in before:
                for k in ("wall_s", "peak_memory_mib", "produced_by"):
                    if k in before[stage]:
                        rec[k] = before[stage][k]
            out.append(rec)
    return out


def recorded_checksums(staging):
    """The checksums the stages took of their inputs before reading them
    (.stage-inputs/*.sha256, sha256sum's format): what was read, even if a file was swapped
    since."""
    out = {}
    folder = os.path.join(staging, ".stage-inputs")
    for name in sorted(os.listdir(folder)) if os.path.isdir(folder) else []:
        with open(os.path.join(folder, name)) as f:
            for line in f:
                line = line.rstrip("\n")
                escaped = line.startswith("\\")
                digest, path = line[escaped:escaped + 64], line[escaped + 66:]
                if escaped:
                    path = path.replace("\\\\", "\\")
                out[path] = digest
    return out


def load_previous(staging):
    try:
        with open(os.path.join(staging, ".previous-run.json")) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def manifest(a):
    ins, outs = [], set()
    with open(a.inputs) as f:
        for line in f:
            kind, _, path = line.rstrip("\n").partition(" ")
            if kind == "out":
                outs.add(path)
            elif path not in ins:
                ins.append(path)
    staging = os.path.abspath(a.staging) + os.sep
    recorded = recorded_checksums(staging)
    inputs = []
    for path in ins:
        if path in outs or not os.path.isfile(path):
            continue
        shown = os.path.relpath(path, staging) if os.path.abspath(path).startswith(staging) else path
        inputs.append(file_entry(path, shown, recorded.get(shown)))
    now = datetime.datetime.now(datetime.timezone.utc)
    return {
        "run_id": a.run_id,
        "scenario": os.path.splitext(os.path.basename(a.scenario))[0],
        "scenario_file": os.path.abspath(a.scenario),
        "finished": now.strftime("%Y-%m-%dT%H:%M:%SZ"),
        "total_wall_s": float(a.total_s),
        "host": platform.node(),
        "versions": versions(a.bin),
        "settings": settings(a.scenario),
        "inputs": inputs,
        "stages": stage_records(a.timings, load_previous(a.staging)),
        "outputs": output_files(a.staging),
    }


def shown_outputs(outputs):
    """A stage's outputs for the summary line; an ensemble's member files as one pattern."""
    members = [o for o in outputs if o.startswith("members/")]
    if len(members) <= 2:
        return " ".join(outputs)
    count = len({o.split("/")[1] for o in members})
    names = sorted({o.split("/")[-1] for o in members})
    rest = [o for o in outputs if not o.startswith("members/")]
    return " ".join(rest + ["members/NN/{%s} (%d members)" % (",".join(names), count)])


def summary(path):
    with open(path) as f:
        m = json.load(f)
    folder = os.path.dirname(os.path.abspath(path))
    print("scenario %s: published %s (%.2f s)" % (m["scenario"], folder, m["total_wall_s"]))
    for s in m["stages"]:
        if s["status"] == "ran":
            print("  %-15s %8.2f s %7.0f MiB   %s" % (s["stage"], s["wall_s"], s["peak_memory_mib"],
                                                     shown_outputs(s["outputs"])))
        else:
            print("  %-15s up to date             %s" % (s["stage"], shown_outputs(s["outputs"])))
    total = sum(o["bytes"] for o in m["outputs"])
    print("  %d files, %.1f MiB; manifest run.json" % (len(m["outputs"]), total / 1048576.0))


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--summary", help="print the summary of this run.json and exit")
    p.add_argument("--refresh-outputs", help="list again the output files of this run.json")
    p.add_argument("--scenario")
    p.add_argument("--staging")
    p.add_argument("--timings")
    p.add_argument("--inputs")
    p.add_argument("--bin")
    p.add_argument("--total-s", default="0")
    p.add_argument("--run-id", default="")
    a = p.parse_args()
    if a.summary:
        summary(a.summary)
    elif a.refresh_outputs:
        with open(a.refresh_outputs) as f:
            m = json.load(f)
        m["outputs"] = output_files(os.path.dirname(os.path.abspath(a.refresh_outputs)))
        write_json_atomically(a.refresh_outputs, m)
    else:
        write_json_atomically(os.path.join(a.staging, "run.json"), manifest(a))


if __name__ == "__main__":
    try:
        main()
    except (OSError, ValueError, KeyError) as e:
        print("run_manifest: %s" % e, file=sys.stderr)
        sys.exit(1)
