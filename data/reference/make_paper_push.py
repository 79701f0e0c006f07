#!/usr/bin/env python3
"""One push at the paper's own scale, awake and with sleeping grains:
data/reference/paper_push/results.json.

    /usr/bin/python3 data/reference/make_paper_push.py [--build build] [--work out/paper_push]
        [--seed 1] [--width 300] [--height 80] [--tiles 4] [--axis X,Y] [--modes awake,sleep]
        [--checkpoint-every 600] [--refresh]

Type B exactly as Table 1 (1.7/2.0/2.3 mm at 1:2:1, E = 1 GPa, dt = 0.55 T_R = 4 us), the
75 deg cone at its own size (R = 42.9 mm, R/d = 21.5) pushed at 50 mm/s from the surface to
burial (z_p = R / tan 75 deg = 11.5 mm), in a periodic bed --width x --width x --height mm
(300 x 300 x 80 mm: about 10^6 grains) poured in --tiles x --tiles tiles
(bed.preparation.tiles) and relaxed whole. The first mode prepares the bed (`conepen study`'s
bed cache); the others push into the same cached bed. Stores, per push, the wall time of the
bed's preparation and of the push (timed from the run's own progress lines), the push's
particle-steps per second, the share of grains asleep, F_z in 1 mm bins of z_p, D_MALT, D_TS,
the log-log slope and beta_meas; and the sleeping push's offsets from the awake one. Each push
is written into the results as soon as it ends. --axis X,Y (mm) pushes elsewhere in the same
bed (its bed cache is the seed's): a second pair of pushes, for the scatter between pushes. A
killed run resumes from its checkpoint when the command is given again (its push's wall time
is then the run file's, which adds the sessions), and --refresh rebuilds the records of the
finished pushes from their folders and logs (after a `conepen analyze` of their run files,
say). The awake push takes about 100 minutes on 2 cores; run it alone.
"""

import argparse
import json
import os
import pathlib
import platform
import subprocess
import sys
import time

import h5py
import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import export_paper_scale  # noqa: E402  (the folder of this script)

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent
RUN = "B_cone75"


def study_text(a, mode):
    return f"""name = "paper_push_{mode}_s{a.seed}"
description = "one paper-scale push, {mode}: Type B, 75 deg, R = 42.9 mm"
materials = ["B"]
cones = ["cone75"]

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


def timed_study(cmd, log_path):
    """Runs a study, stamping its progress lines: the wall time to the bed's done line and to
    the run file's line, of the whole command, and whether the run resumed a checkpoint."""
    print("+", " ".join(str(c) for c in cmd), flush=True)
    t0 = time.monotonic()
    stamps = {"bed_done": None, "run_done": None, "resumed": False}
    with open(log_path, "a") as log:
        proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                text=True, bufsize=1)
        for line in proc.stdout:
            t = time.monotonic() - t0
            log.write(f"{t:10.1f} {line}")
            log.flush()
            note_line(stamps, t, line)
        rc = proc.wait()
    if rc != 0:
        sys.exit(f"{cmd[0]} exited {rc}; see {log_path} (the command resumes it)")
    stamps["command_wall_s"] = time.monotonic() - t0
    return stamps


def stamps_from_log(log_path):
    """The stamps of timed_study read back from its log (a --refresh of the records)."""
    stamps = {"bed_done": None, "run_done": None, "resumed": False, "command_wall_s": None}
    sessions = 0
    for raw in pathlib.Path(log_path).read_text().splitlines():
        t_text, _, line = raw.strip().partition(" ")
        t = float(t_text)
        sessions += "conepen study: run 1/1" in line
        note_line(stamps, t, line)
        stamps["command_wall_s"] = t
    stamps["resumed"] = stamps["resumed"] or sessions > 1
    return stamps


def push_record(folder, stamps):
    summary = json.loads((folder / RUN / "summary.json").read_text())
    with h5py.File(folder / RUN / "run.h5", "r") as h:
        z, fz = h["series/tip_depth"][:], h["series/force_z"][:]
        step = h["series/step"][:]
        bed = h["bed"]
        asleep = float(bed["asleep_share"][()]) if "asleep_share" in bed else 0.0
        psi, z_s = float(bed["psi_bulk"][()]), float(bed["surface_z"][()])
        threads = int(h["provenance"].attrs.get("threads", 0)) if "provenance" in h else None
    bins = export_paper_scale.force_bins(z, fz)
    push_steps = int(step[-1] - step[0])
    # One session: from the bed's done line to the run file's. A run resumed from a checkpoint
    # spans sessions: its run file's wall time adds them (a bed from the cache costs seconds).
    bed_done, run_done = stamps["bed_done"], stamps["run_done"]
    if stamps["resumed"] or bed_done is None or run_done is None:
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
        "push_wall_measured": how, "push_steps": push_steps,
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
        "force_mean_abs_rel": float(np.mean(np.abs(fs / fa - 1.0))),
        "force_bins_rel": (fs / fa - 1.0).tolist(),
        "D_MALT_rel": diff("D_MALT", True),
        "D_TS_rel": diff("D_TS", True),
        "slope_diff": diff("loglog_slope", False),
        "beta_diff_deg": diff("beta_meas_deg", False),
    }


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
    ap.add_argument("--grain-scale", type=float, default=1.0, help="a quick check: not 1")
    ap.add_argument("--cone-scale", type=float, default=1.0, help="a quick check: not 1")
    ap.add_argument("--checkpoint-every", type=float, default=600.0)
    ap.add_argument("--out", default=str(HERE / "paper_push" / "results.json"))
    ap.add_argument("--refresh", action="store_true",
                    help="rebuild the records of finished pushes from their folders and logs")
    a = ap.parse_args()
    a.axis = [float(v) for v in a.axis.split(",")] if a.axis else None
    at = f"_axis{a.axis[0]:g}x{a.axis[1]:g}" if a.axis else ""
    conepen = pathlib.Path(a.build) / "conepen"
    beds = pathlib.Path(a.work) / f"s{a.seed}" / "beds"
    work = pathlib.Path(a.work) / f"s{a.seed}" / at[1:] if a.axis else beds.parent
    beds.mkdir(parents=True, exist_ok=True)
    work.mkdir(parents=True, exist_ok=True)
    target = pathlib.Path(a.out)
    result = json.loads(target.read_text()) if target.exists() else {}
    key = f"seed{a.seed}_{a.width:g}x{a.height:g}mm_tiles{a.tiles}{at}"
    if a.grain_scale != 1.0 or a.cone_scale != 1.0:
        key += f"_grains{a.grain_scale:g}_cone{a.cone_scale:g}"
    entry = result.setdefault(key, {})
    entry["command"] = (f"/usr/bin/python3 data/reference/make_paper_push.py --seed {a.seed} "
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
            if not (out / RUN / "summary.json").exists():
                continue
            stamps = stamps_from_log(work / f"{mode}.log")
        else:
            stamps = timed_study([conepen, "--checkpoint-every", str(a.checkpoint_every),
                                  "study", study, "-o", out], work / f"{mode}.log")
        pushes[mode] = push_record(out, stamps)
        if a.grain_scale == 1.0 and a.cone_scale == 1.0:  # the paper's scale: kept whole
            name = f"B_cone75_{a.width:g}x{a.height:g}mm_{mode}_s{a.seed}{at}"
            export_paper_scale.export(
                out / RUN, name, entry["command"] + f" --modes {mode}",
                extra={k: pushes[mode][k] for k in ("push_wall_s", "push_steps")})
            pushes[mode]["paper_scale_folder"] = f"data/reference/paper_scale/{name}"
        if "awake" in pushes and "sleep" in pushes:
            entry["sleep_against_awake"] = compare(pushes["awake"], pushes["sleep"])
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_text(json.dumps(result, indent=1) + "\n")
        print(json.dumps({k: v for k, v in pushes[mode].items() if k != "force_z_bins_N"},
                         indent=1), flush=True)
    print(f"wrote {target}")


if __name__ == "__main__":
    main()
