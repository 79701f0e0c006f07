#!/usr/bin/env python3
"""Pushes at the paper's own scale, awake and with sleeping grains:
data/reference/paper_push/results.json.

    /usr/bin/python3 data/reference/make_paper_push.py [--build build] [--work out/paper_push]
        [--cone cone75] [--seed 1] [--width 300] [--height 80] [--tiles 4] [--axis X,Y]
        [--modes awake,sleep] [--cone-scale 1] [--checkpoint-every 600] [--leg-minutes M]
        [--refresh] [--summarise-only] [--dry-run]

Type B exactly as Table 1 (1.7/2.0/2.3 mm at 1:2:1, E = 1 GPa, dt = 0.55 T_R = 4 us), a cone of
data/cones/ at its own size (--cone: cone45-75 at R = 42.9 mm, R/d = 21.5; cone15-30 at 28.6 mm)
pushed at 50 mm/s from the surface to burial (z_p = R / tan Theta: 11.5 mm for 75 deg), in a
periodic bed --width x --width x --height mm (300 x 300 x 80 mm: about 10^6 grains) poured in
--tiles x --tiles tiles (bed.preparation.tiles) and relaxed whole. The first mode prepares the
bed (`conepen study`'s bed cache, shared by every cone on that bed); the others push into the
same cached bed. Stores, per push, the wall time of the bed's preparation and of the push (timed
from the run's own progress lines), the push's particle-steps per second, the share of grains
asleep, F_z in 1 mm bins of z_p, D_MALT, D_TS, the log-log slope and beta_meas by each
definition; and the sleeping push's offsets from the awake one. Each push is written into the
results as soon as it ends, under <cone>_seed<k>_<W>x<H>mm_tiles<t>[_axisXxY], and kept whole
under paper_scale/ by export_paper_scale.py. --axis X,Y (mm) pushes elsewhere in the same bed:
a second pair of pushes, for the scatter between pushes. Once two positions of a bed have both
pushes, results.json's sleep_test[<cone>_seed.._tiles<t>] sets the sleeping pushes' offsets
from the awake ones against the scatter between the two awake pushes, per observable (F_z bins,
D_MALT, D_TS, slope, beta by the half jump), and says whether every offset is within it
(harmless). --cone-scale below 1 pushes a smaller cone into the same grains (R/d below 21.5:
the beta(R/d) series; its box is the caller's choice). A killed run resumes from its checkpoint
when the command is given again (its push's wall time then adds the push's time in each
session, read from the study's log), and --refresh rebuilds the records of the finished
pushes from their folders and logs (after a `conepen analyze` of their run files, say);
--summarise-only derives every comparison again from the pushes stored in results.json, running
nothing; --dry-run prints the bed's grains, the steps to burial and the push's estimated wall
time and legs, running nothing. The 75 deg awake push into 10^6 grains takes about 100 minutes
on 2 cores, a push of cone Theta about (steps to burial) x (grains) x 9.4e-8 s with dt = 4 us;
run it alone. A push longer than one sitting runs in legs: --leg-minutes M stops the study
with SIGTERM after M minutes (conepen then saves a checkpoint and exits 130), and the script
exits 3 with the push unfinished; the same command runs the next leg from that checkpoint, and
the push's wall time adds its legs.
"""

import argparse
import json
import math
import os
import pathlib
import platform
import signal
import statistics
import subprocess
import sys
import threading
import time

import h5py
import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import export_paper_scale  # noqa: E402  (the folder of this script)

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent
from make_box_series import RADIUS_MM, force_gap  # noqa: E402  (each cone at its own size, mm)


def run_name(a):
    return f"B_{a.cone}"


def study_text(a, mode):
    theta = a.cone.removeprefix("cone")
    radius = a.cone_scale * RADIUS_MM[a.cone]
    return f"""name = "paper_push_{a.cone}_{mode}_s{a.seed}"
description = "a paper-scale push, {mode}: Type B, {theta} deg, R = {radius:g} mm"
materials = ["B"]
cones = ["{a.cone}"]

[fidelity]
name = "paper_push_{mode}"
grain_scale = {a.grain_scale:g}
cone_scale = {a.cone_scale:g}
width = "{a.width} mm"
height = "{a.height} mm"
tiles = [{a.tiles}, {a.tiles}]
speed = "50 mm/s"
dt_rayleigh = 0.55
margin = "0 mm"
force_every = 250
frames_per_run = 5
window_frames = 4
seed = {a.seed}
sleep = {'true' if mode == 'sleep' else 'false'}
""" + (f'axis = ["{a.axis[0]:g} mm", "{a.axis[1]:g} mm"]\n' if a.axis else "")


def note_line(stamps, t, line):
    """Stamps a progress line of the study at t [s]: the bed's done line, the run file's line,
    a resume."""
    if line.startswith("bed:") and "psi_bulk" in line:
        stamps["bed_done"] = t
    elif line.startswith("conepen: wrote") and "run.h5" in line:
        stamps["run_done"] = t
    elif "resuming from the checkpoint" in line:
        stamps["resumed"] = True


EXIT_LEG_ENDED = 3  # a leg of --leg-minutes ended with the push's checkpoint saved


def timed_study(cmd, log_path, leg_s=None):
    """Runs a study, stamping its progress lines: the wall time to the bed's done line and to
    the run file's line, of the whole command, and whether the run resumed a checkpoint. With
    leg_s, the study gets SIGTERM after leg_s seconds (it saves a checkpoint and exits 130) and
    the script exits EXIT_LEG_ENDED."""
    print("+", " ".join(str(c) for c in cmd), flush=True)
    t0 = time.monotonic()
    stamps = {"bed_done": None, "run_done": None, "resumed": False}
    with open(log_path, "a") as log:
        proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                text=True, bufsize=1)
        leg = threading.Timer(leg_s, proc.send_signal, (signal.SIGTERM,)) if leg_s else None
        if leg:
            leg.start()
        for line in proc.stdout:
            t = time.monotonic() - t0
            log.write(f"{t:10.1f} {line}")
            log.flush()
            note_line(stamps, t, line)
        rc = proc.wait()
        if leg:
            leg.cancel()
    if leg and rc == 130 and stamps["run_done"] is None:
        print(f"the leg of {leg_s / 60:g} min ended with the push's checkpoint saved; the same "
              f"command runs the next leg (see {log_path})", flush=True)
        sys.exit(EXIT_LEG_ENDED)
    if rc != 0:
        sys.exit(f"{cmd[0]} exited {rc}; see {log_path} (the command resumes it)")
    stamps["command_wall_s"] = time.monotonic() - t0
    return stamps


def read_study_log(log_path):
    """The study's log read back in one pass: the stamps of timed_study (for a --refresh of the
    records) and `legs_s`, the push's seconds in each session (a push in legs): from the bed's
    done line, or the resume line of a session that took the push up from its checkpoint, to the
    run file's line or the line of the signal that ended the leg. legs_s is None where a
    session's start or end cannot be told (a session lost without its signal line)."""
    stamps = {"bed_done": None, "run_done": None, "resumed": False, "command_wall_s": None}
    legs, start, end, sessions, lost = [], None, None, 0, False

    def close():
        if start is None or end is None:
            return False
        legs.append(end - start)
        return True

    for raw in pathlib.Path(log_path).read_text().splitlines():
        t_text, _, line = raw.strip().partition(" ")
        t = float(t_text)
        note_line(stamps, t, line)
        stamps["command_wall_s"] = t
        if "conepen study: run 1/1" in line:
            lost = lost or (sessions > 0 and not close())
            sessions += 1
            start = end = None
        elif line.startswith("bed:") and "psi_bulk" in line:
            start = t
        elif "resuming from the checkpoint" in line and "(penetration" in line:
            start = t
        elif (line.startswith("conepen: wrote") and "run.h5" in line) or (
                "interrupted by signal" in line):
            end = t
    stamps["resumed"] = stamps["resumed"] or sessions > 1
    stamps["legs_s"] = legs if sessions and not lost and close() else None
    return stamps


def push_record(folder, run, stamps):
    summary = json.loads((folder / run / "summary.json").read_text())
    with h5py.File(folder / run / "run.h5", "r") as h:
        z, fz = h["series/tip_depth"][:], h["series/force_z"][:]
        step = h["series/step"][:]
        bed = h["bed"]
        asleep = float(bed["asleep_share"][()]) if "asleep_share" in bed else 0.0
        psi, z_s = float(bed["psi_bulk"][()]), float(bed["surface_z"][()])
        threads = int(h["provenance"].attrs.get("threads", 0)) if "provenance" in h else None
    bins = export_paper_scale.force_bins(z, fz)
    push_steps = int(step[-1] - step[0])
    # One session: from the bed's done line to the run file's. A run resumed from a checkpoint
    # spans sessions: the push's time in each (read_study_log), or failing that the run file's wall
    # time, which also holds the bed's preparation.
    bed_done, run_done = stamps["bed_done"], stamps["run_done"]
    legs = stamps.get("legs_s")
    if stamps["resumed"] and legs:
        push_wall = sum(legs)
        how = f"the push's time in each of its {len(legs)} legs (the study's log), added"
    elif stamps["resumed"] or bed_done is None or run_done is None:
        push_wall, how = summary["wall_s"], "the run file's wall time over all its sessions"
    else:
        push_wall, how = run_done - bed_done, "from the bed's done line to the run file's"
    n = summary["n_particles"]
    keep = ("D_MALT", "D_MALT_se", "D_TS", "loglog_slope", "loglog_slope_se", "beta_meas_deg",
            "beta_ci_deg", "beta_half_jump_deg", "beta_half_jump_ci_deg", "beta_ridge_deg",
            "beta_ridge_ci_deg", "zone_half_jump", "zone_ridge", "zone_slip", "beta_pred_deg",
            "sz_found", "peak_overlap", "analysis_wall_s", "n_steps", "n_particles", "wall_s")
    return {
        "grains": int(n), "psi_bulk": psi, "surface_z_m": z_s, "threads": threads,
        "bed_wall_s": None if stamps["resumed"] else bed_done, "push_wall_s": push_wall,
        "push_wall_measured": how, "push_legs_s": legs if stamps["resumed"] else None,
        "push_steps": push_steps,
        "push_particle_steps_per_s": n * push_steps / push_wall,
        "push_s_per_particle_step": push_wall / (n * push_steps),
        "asleep_share": asleep, "final_depth_m": float(z.max()),
        "command_wall_s": stamps["command_wall_s"],
        "force_z_bins_N": bins, **{k: summary.get(k) for k in keep}}


def compare(awake, asleep):
    n = min(len(awake["force_z_bins_N"]), len(asleep["force_z_bins_N"]))
    fa = np.array(awake["force_z_bins_N"][1:n])  # the first bin holds the first contacts
    fs = np.array(asleep["force_z_bins_N"][1:n])

    def diff(key, rel):
        x, y = asleep.get(key), awake.get(key)
        if x is None or y is None:
            return None
        return x / y - 1.0 if rel else x - y

    return {
        "speedup": awake["push_wall_s"] / asleep["push_wall_s"]
        if awake["push_wall_s"] and asleep["push_wall_s"] else None,
        "force_gap": force_gap(fs, fa),
        "force_bins_rel": (fs / fa - 1.0).tolist(),
        "D_MALT_rel": diff("D_MALT", True),
        "D_TS_rel": diff("D_TS", True),
        "slope_diff": diff("loglog_slope", False),
        "beta_diff_deg": diff("beta_meas_deg", False),
        "beta_half_jump_diff_deg": diff("beta_half_jump_deg", False),
        "beta_ridge_diff_deg": diff("beta_ridge_deg", False),
    }


# The observables of the sleeping test and how an offset is measured: the force-weighted gap
# between the two curves of F_z (make_box_series.force_gap), relative for the D's, a difference
# for the slope and the angles.
OBSERVABLES = (("force_gap", "F_z in 1 mm bins, sum |a - b| / (sum (a + b) / 2)"),
               ("D_MALT_rel", "D_MALT"), ("D_TS_rel", "D_TS"), ("slope_diff", "log-log slope"),
               ("beta_half_jump_diff_deg", "beta by the half jump [deg]"))


def between_positions(result, base):
    """The sleeping test on every position of one bed (key `base` and its `base_axis..`): the
    scatter between the awake pushes at two positions against the sleeping pushes' offsets
    from the awake push at the same position. Sleeping is harmless for an observable when its
    offsets, averaged over the positions, are no larger than that scatter. None until two
    positions have both pushes."""
    pairs = {k: v["pushes"] for k, v in result.items()
             if (k == base or k.startswith(base + "_axis")) and isinstance(v, dict)
             and {"awake", "sleep"} <= set(v.get("pushes", {}))}
    if len(pairs) < 2:
        return None
    (k1, p1), (k2, p2) = sorted(pairs.items())[:2]
    awake = compare(p1["awake"], p2["awake"])  # the awake push at k2 against the one at k1
    sleep = compare(p1["sleep"], p2["sleep"])
    offsets = {k1: compare(p1["awake"], p1["sleep"]), k2: compare(p2["awake"], p2["sleep"])}
    verdict = {}
    for key, label in OBSERVABLES:
        scatter = awake.get(key)
        off = [o.get(key) for o in offsets.values()]
        if scatter is None or any(v is None for v in off):
            continue
        mean_off = float(np.mean(np.abs(off)))
        verdict[key] = {"label": label, "awake_scatter": abs(scatter),
                        "sleep_scatter": abs(sleep[key]) if sleep.get(key) is not None else None,
                        "sleep_offsets": off, "mean_abs_offset": mean_off,
                        "within_scatter": bool(mean_off <= abs(scatter))}
    return {"positions": [k1, k2], "awake_between_positions": awake,
            "sleep_between_positions": sleep, "sleep_against_awake": offsets,
            "verdict": verdict,
            "harmless": bool(verdict) and all(v["within_scatter"] for v in verdict.values())}


# Type B (Table 1): 1.7 / 2.0 / 2.3 mm at 1 : 2 : 1, so <d^3> = (1.7^3 + 2 * 2^3 + 2.3^3) / 4.
MEAN_D3_MM3 = (1.7 ** 3 + 2 * 2.0 ** 3 + 2.3 ** 3) / 4.0
PSI, SPEED_M_S, DT_S = 0.60, 0.05, 4.002e-6  # the beds' packing, the push, dt = 0.55 T_R
APPROACH_MM = 2.5  # the tip starts about this far above z_s (1.8 and 3.4 mm in the stored pushes)


def push_size(cone, width, height, grain_scale=1.0, cone_scale=1.0):
    """(grains, steps) of one push: the grains psi W^2 H / <V> of a W x W x H mm bed of Table 1's
    grains (times grain_scale), and the steps from the approach to burial (R / tan Theta)."""
    g = grain_scale
    grains = PSI * width ** 2 * height / (math.pi / 6.0 * MEAN_D3_MM3 * g ** 3)
    radius = cone_scale * RADIUS_MM[cone]
    burial = radius / math.tan(math.radians(float(cone.removeprefix("cone"))))
    steps = (burial + APPROACH_MM * g) * 1e-3 / (SPEED_M_S * DT_S * g)
    return grains, steps


def estimate(a, result):
    """(grains, steps, minutes) of one push of `a` (push_size), the minutes at the median cost
    per particle-step of the stored awake pushes of Table 1's grains and cones at their own size
    (None without one)."""
    grains, steps = push_size(a.cone, a.width, a.height, a.grain_scale, a.cone_scale)
    costs = [p["awake"]["push_s_per_particle_step"] for k, e in result.items()
             if isinstance(e, dict) and "_grains" not in k
             and "push_s_per_particle_step" in (p := e.get("pushes", {})).get("awake", {})]
    minutes = grains * steps * statistics.median(costs) / 60.0 if costs else None
    return grains, steps, minutes


def summarise(result):
    """Derives, from the stored pushes alone, every entry's sleep_against_awake and every bed's
    sleep_test, replacing what was stored (in place, so that the file keeps its order)."""
    entries = {k: v for k, v in result.items() if isinstance(v, dict) and "pushes" in v}
    for entry in entries.values():
        pushes = entry["pushes"]
        if "awake" in pushes and "sleep" in pushes:
            entry["sleep_against_awake"] = compare(pushes["awake"], pushes["sleep"])
        else:
            entry.pop("sleep_against_awake", None)
    tests = {}
    for base in sorted({k.split("_axis")[0] for k in entries}):
        scatter = between_positions(result, base)
        if scatter is not None:
            tests[base] = scatter
    if tests:
        result["sleep_test"] = tests
    else:
        result.pop("sleep_test", None)


def entry_base(cone, seed, width, height, tiles, grain_scale=1.0, cone_scale=1.0):
    """The key of a push's entry in results.json, before its axis part."""
    base = f"{cone}_seed{seed}_{width:g}x{height:g}mm_tiles{tiles}"
    if grain_scale != 1.0 or cone_scale != 1.0:
        base += f"_grains{grain_scale:g}_cone{cone_scale:g}"
    return base


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=str(ROOT / "build"))
    ap.add_argument("--work", default=str(ROOT / "out" / "paper_push"))
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--width", type=float, default=300.0, help="box width, mm")
    ap.add_argument("--height", type=float, default=80.0, help="bed height, mm")
    ap.add_argument("--tiles", type=int, default=4)
    ap.add_argument("--axis", default=None,
                    help="the cone's axis x,y in mm (default: the box's centre)")
    ap.add_argument("--modes", default="awake,sleep")
    ap.add_argument("--cone", default="cone75", choices=sorted(RADIUS_MM))
    ap.add_argument("--grain-scale", type=float, default=1.0, help="a quick check: not 1")
    ap.add_argument("--cone-scale", type=float, default=1.0,
                    help="below 1: a smaller cone in the same grains (the beta(R/d) series)")
    ap.add_argument("--checkpoint-every", type=float, default=600.0)
    ap.add_argument("--leg-minutes", type=float, default=None,
                    help="stop each push after this long at a checkpoint (a push in legs)")
    ap.add_argument("--out", default=str(HERE / "paper_push" / "results.json"))
    ap.add_argument("--refresh", action="store_true",
                    help="rebuild the records of finished pushes from their folders and logs")
    ap.add_argument("--dry-run", action="store_true",
                    help="print the push's grains, steps and estimated time; runs nothing")
    ap.add_argument("--summarise-only", action="store_true",
                    help="derive every entry's comparisons again from the stored pushes; runs "
                    "nothing")
    a = ap.parse_args()
    if a.summarise_only:
        target = pathlib.Path(a.out)
        result = json.loads(target.read_text())
        summarise(result)
        target.write_text(json.dumps(result, indent=1) + "\n")
        print(f"wrote {target}")
        return
    a.axis = [float(v) for v in a.axis.split(",")] if a.axis else None
    at = f"_axis{a.axis[0]:g}x{a.axis[1]:g}" if a.axis else ""
    if a.dry_run:
        stored = json.loads(pathlib.Path(a.out).read_text()) if pathlib.Path(a.out).exists() else {}
        grains, steps, minutes = estimate(a, stored)
        legs = (f", {math.ceil(minutes / a.leg_minutes)} leg(s) of {a.leg_minutes:g} min"
                if minutes and a.leg_minutes else "")
        cost = f"about {minutes:.0f} min a push on this machine{legs}" if minutes else (
            "no stored push to take a cost per particle-step from")
        print(f"# {a.cone} in {a.width:g} x {a.width:g} x {a.height:g} mm: about {grains:.3g} "
              f"grains, {steps:.3g} steps to burial; {cost}", flush=True)
        return
    conepen = pathlib.Path(a.build) / "conepen"
    beds = pathlib.Path(a.work) / f"s{a.seed}" / "beds"
    # The 75 deg cone's first pushes live in s<k>/ itself; every other cone, scale and position
    # in a folder of its own beside them, all sharing the seed's bed cache.
    scale = "" if a.cone_scale == 1.0 else f"cone{a.cone_scale:g}"
    parts = [x for x in ("" if a.cone == "cone75" else a.cone, scale, at[1:]) if x]
    work = beds.parent / "_".join(parts) if parts else beds.parent
    beds.mkdir(parents=True, exist_ok=True)
    work.mkdir(parents=True, exist_ok=True)
    target = pathlib.Path(a.out)
    result = json.loads(target.read_text()) if target.exists() else {}
    base = entry_base(a.cone, a.seed, a.width, a.height, a.tiles, a.grain_scale, a.cone_scale)
    key = base + at
    entry = result.setdefault(key, {})
    entry["command"] = (f"/usr/bin/python3 data/reference/make_paper_push.py --cone {a.cone} "
                        f"--seed {a.seed} "
                        f"--width {a.width:g} --height {a.height:g} --tiles {a.tiles}"
                        + (f" --axis {a.axis[0]:g},{a.axis[1]:g}" if a.axis else "")
                        + ("" if a.grain_scale == 1.0 and a.cone_scale == 1.0 else
                           f" --grain-scale {a.grain_scale:g} --cone-scale {a.cone_scale:g}"))
    entry["machine"] = {"cpu": platform.processor() or platform.machine(),
                        "cores": os.cpu_count()}
    try:
        with open("/proc/cpuinfo") as f:
            entry["machine"]["cpu"] = next(x.split(":", 1)[1].strip() for x in f
                                           if x.startswith("model name"))
    except (OSError, StopIteration):
        pass
    entry["study"] = study_text(a, "awake")
    pushes = entry.setdefault("pushes", {})
    for mode in a.modes.split(","):
        study = work / f"{mode}.toml"
        study.write_text(study_text(a, mode))
        out = work / mode
        out.mkdir(exist_ok=True)
        if not (out / "beds").exists():
            (out / "beds").symlink_to(beds.resolve(), target_is_directory=True)
        if a.refresh:
            if not (out / run_name(a) / "summary.json").exists():
                continue
            stamps = read_study_log(work / f"{mode}.log")
        else:
            stamps = timed_study([conepen, "--checkpoint-every", str(a.checkpoint_every),
                                  "study", study, "-o", out], work / f"{mode}.log",
                                 60.0 * a.leg_minutes if a.leg_minutes else None)
            stamps["legs_s"] = read_study_log(work / f"{mode}.log")["legs_s"]
        pushes[mode] = push_record(out, run_name(a), stamps)
        if a.grain_scale == 1.0:  # Table 1's grains: kept whole
            name = (f"B_{a.cone}_{a.width:g}x{a.height:g}mm_{mode}_s{a.seed}"
                    + (f"_cone{a.cone_scale:g}" if scale else "") + at)
            export_paper_scale.export(
                out / run_name(a), name, entry["command"] + f" --modes {mode}",
                extra={"cone_scale": a.cone_scale,
                       **{k: pushes[mode][k] for k in ("push_wall_s", "push_steps")}})
            pushes[mode]["paper_scale_folder"] = f"data/reference/paper_scale/{name}"
        summarise(result)
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_text(json.dumps(result, indent=1) + "\n")
        print(json.dumps({k: v for k, v in pushes[mode].items() if k != "force_z_bins_N"},
                         indent=1), flush=True)
    print(f"wrote {target}")


if __name__ == "__main__":
    main()
