#!/usr/bin/env python3
"""Sleeping grains against the same pushes awake: data/reference/sleep/results.json.

    /usr/bin/python3 data/reference/make_sleep.py [--build build] [--work out/sleep]
        [--seeds 2]

For each seed, one bed (Type B grains scaled 2x, 240 x 240 x 48 mm, about 48 000 grains,
poured in 3 x 3 tiles of 80 mm: bed.preparation.tiles) and the 60 and 75 deg cones (R = 21.45
mm, half the paper's) pushed into it to 2 mm past burial at 50 mm/s, once with every grain
awake and once with sleeping grains (numerics.sleep, the default sleep_speed and sleep_load),
both as `conepen study` runs on the same cached bed. Stores per push the share of grains
asleep, the wall time of the push, F_z in 1 mm bins of z_p, D_MALT, the log-log slope and
beta_meas; per cone the sleeping runs' offsets from the awake ones on the same bed, beside the
scatter between the awake runs on the two beds. About 20 minutes on 2 cores; run it alone.
"""

import argparse
import json
import pathlib
import subprocess
import sys
import time

import h5py
import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from make_box_series import force_gap  # noqa: E402  (the folder of this script)

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent
CONES = ("cone60", "cone75")
BIN_W = 1e-3


def study_text(seed, sleep):
    return f"""name = "sleep_{study_name(sleep, seed)}"
description = "sleeping grains {'on' if sleep else 'off'}: Type B x2, 240 mm box, 3 x 3 tiles"
materials = ["B"]
cones = {json.dumps(list(CONES))}

[fidelity]
name = "sleep_{'on' if sleep else 'off'}"
grain_scale = 2.0
cone_scale = 0.5
width = "240 mm"
height = "48 mm"
tiles = [3, 3]
speed = "50 mm/s"
margin = "2 mm"
force_every = 20
frames_per_run = 3
window_frames = 4
seed = {seed}
sleep = {'true' if sleep else 'false'}
"""


def run(cmd):
    print("+", " ".join(str(c) for c in cmd), flush=True)
    t0 = time.monotonic()
    out = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if out.returncode != 0:
        sys.stdout.write(out.stdout)
        sys.exit(f"{cmd[0]} exited {out.returncode}")
    return time.monotonic() - t0


def push(folder, name):
    summary = json.loads((folder / name / "summary.json").read_text())
    with h5py.File(folder / name / "run.h5", "r") as h:
        z, fz = h["series/tip_depth"][:], h["series/force_z"][:]
        step = h["series/step"][:]
        asleep = float(h["bed/asleep_share"][()]) if "asleep_share" in h["bed"] else 0.0
    top = float(z.max())
    edges = np.arange(BIN_W, top + 1e-12, BIN_W)
    bins = [float(fz[(z > a) & (z <= b)].mean()) for a, b in zip(edges[:-1], edges[1:])]
    keep = ("D_MALT", "D_MALT_se", "loglog_slope", "beta_meas_deg", "beta_ci_deg", "wall_s",
            "n_steps", "n_particles", "particle_steps_per_s", "sz_found")
    # The push's share of the run's wall time (the first run on a bed also prepared it).
    push_steps = int(step[-1] - step[0])
    push_wall = summary["wall_s"] * push_steps / summary["n_steps"]
    return {"asleep_share": asleep, "force_z_bins_N": bins, "push_wall_s": push_wall,
            "push_steps": push_steps, **{k: summary.get(k) for k in keep}}


def rel(x, y):
    return None if x is None or y is None else x / y - 1.0


def study_name(sleep, seed):
    """The study of one bed with sleeping off or on: its name, folder and key prefix."""
    return f"{'on' if sleep else 'off'}_s{seed}"


def push_key(sleep, seed, cone):
    """A stored push's key in results.json's `pushes`; seed_of() reads it back."""
    return f"{study_name(sleep, seed)}/{cone}"


def seed_of(key):
    return int(key.split("/")[0].rsplit("_s", 1)[1])


def per_cone_summary(pushes):
    """Per cone, the sleeping pushes' offsets from the awake ones on the same bed, beside the
    scatter between the awake pushes on beds 1 and 2. F_z by make_box_series.force_gap over the
    1 mm bins after the first (which holds the first contacts), up to 30 mm."""
    # The largest seed stored says how many there should be.
    seeds = max(seed_of(k) for k in pushes)
    missing = [push_key(sleep, s, cone) for cone in CONES for s in range(1, seeds + 1)
               for sleep in (False, True) if push_key(sleep, s, cone) not in pushes]
    if missing:
        sys.exit(f"make_sleep: no stored push {', '.join(missing)}: run them first (a study "
                 f"stopped part-way resumes from its checkpoint when the command is given again)")
    per_cone = {}
    for cone in CONES:
        off = [pushes[push_key(False, s, cone)] for s in range(1, seeds + 1)]
        on = [pushes[push_key(True, s, cone)] for s in range(1, seeds + 1)]
        n = min(min(len(p["force_z_bins_N"]) for p in off + on), 30)
        f_off = np.array([p["force_z_bins_N"][1:n] for p in off])
        f_on = np.array([p["force_z_bins_N"][1:n] for p in on])
        per_cone[cone] = {
            "asleep_share": [p["asleep_share"] for p in on],
            "speedup": [o["push_wall_s"] / s["push_wall_s"] for o, s in zip(off, on)],
            "force_same_bed_gap": [force_gap(b, a) for a, b in zip(f_off, f_on)],
            "force_between_beds_gap": force_gap(f_off[1], f_off[0]) if len(f_off) > 1 else None,
            "D_MALT_same_bed_rel": [rel(s["D_MALT"], o["D_MALT"]) for o, s in zip(off, on)],
            "D_MALT_between_beds_rel": rel(off[1]["D_MALT"], off[0]["D_MALT"])
            if len(off) > 1 else None,
            "slope_same_bed": [None if s["loglog_slope"] is None else
                               s["loglog_slope"] - o["loglog_slope"] for o, s in zip(off, on)],
            "beta_same_bed_deg": [None if s["beta_meas_deg"] is None
                                  or o["beta_meas_deg"] is None
                                  else s["beta_meas_deg"] - o["beta_meas_deg"]
                                  for o, s in zip(off, on)],
        }
    return per_cone


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=str(ROOT / "build"))
    ap.add_argument("--work", default=str(ROOT / "out" / "sleep"))
    ap.add_argument("--seeds", type=int, default=2)
    ap.add_argument("--summarise-only", action="store_true",
                    help="derive per_cone again from the stored pushes; runs nothing")
    a = ap.parse_args()
    target = HERE / "sleep" / "results.json"
    if a.summarise_only:
        result = json.loads(target.read_text())
        result["per_cone"] = per_cone_summary(result["pushes"])
        target.write_text(json.dumps(result, indent=1) + "\n")
        print(f"wrote {target}")
        return
    conepen = pathlib.Path(a.build) / "conepen"
    work = pathlib.Path(a.work)
    beds = work / "beds"
    beds.mkdir(parents=True, exist_ok=True)
    pushes = {}
    for seed in range(1, a.seeds + 1):
        for sleep in (False, True):
            name = study_name(sleep, seed)
            study = work / f"{name}.toml"
            study.write_text(study_text(seed, sleep))
            out = work / name
            out.mkdir(exist_ok=True)
            if not (out / "beds").exists():
                (out / "beds").symlink_to(beds.resolve(), target_is_directory=True)
            run([conepen, "--quiet", "study", study, "-o", out])
            for cone in CONES:
                pushes[push_key(sleep, seed, cone)] = push(out, f"B_{cone}")

    result = {
        "command": f"/usr/bin/python3 data/reference/make_sleep.py --seeds {a.seeds}",
        "study": study_text(1, True),
        "per_cone": per_cone_summary(pushes),
        "pushes": pushes,
    }
    target.write_text(json.dumps(result, indent=1) + "\n")
    print(json.dumps(result["per_cone"], indent=1))
    print(f"wrote {target}")


if __name__ == "__main__":
    main()
