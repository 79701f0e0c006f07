#!/usr/bin/env python3
"""How wide and how deep a bed must be: data/reference/box_series/results.json.

    /usr/bin/python3 data/reference/make_box_series.py [--build build] [--work out/box_series]
        [--cone cone75] [--grain-scale 2] [--widths 2.5,3,4] [--heights 50,70,90]
        [--seeds 2] [--tiles-mm 75] [--series KEY] [--reuse-from KEY] [--summarise-only]
        [--dry-run]

The paper's cone at its own size (R = 42.9 mm for cone45-75, 28.6 mm for cone15-30) in Type B
grains scaled by --grain-scale (2: d = 4 mm, R/d = 10.7 for R = 42.9 mm), pushed at 50 mm/s
from the surface to burial, in periodic beds of width W = k 2R for each k of --widths (at the
largest height) and of each height of --heights in mm (at the largest width), each poured in
tiles of about --tiles-mm and relaxed whole, with --seeds beds each. Stores per run F_z in 1 mm
bins of z_p, D_MALT, D_TS, the log-log slope, beta_meas at eps = 0.1 and by the field's half
jump and shear ridge (src/analysis/rigid_zone.hpp), and the wall time; per setting the mean
and the spread between its beds, and each setting's offset from the widest and deepest one
beside that spread, with whether each offset lies within the scatter between beds (offset());
and the narrowest width and shallowest height from which on that holds (smallest_within). Each
run is stored as soon as it ends, and a killed study resumes from its checkpoint when the
command is given again; --summarise-only summarises the runs stored so far. Each series is
stored under its own key (--series, by default <cone>_grains<g>), so a height series at one width
(--widths 3 --heights 90,110,130 --series cone60_grains2_depth) sits beside the cross it follows;
--reuse-from KEY takes from series KEY the runs whose study is the same (same cone, grain scale,
tiles, width, height and seed) instead of pushing them again. Run it alone on the machine.
"""

import argparse
import json
import math
import pathlib
import shlex
import subprocess
import sys

import h5py
import numpy as np

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import export_paper_scale  # noqa: E402  (the folder of this script)

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent
RADIUS_MM = {"cone15": 28.6, "cone30": 28.6, "cone45": 42.9, "cone60": 42.9, "cone75": 42.9}
# The options' defaults: main()'s, and a stored command's where it leaves one out.
DEFAULTS = {"cone": "cone75", "grain_scale": 2.0, "tiles_mm": 75.0}


def study_text(a, width_mm, height_mm, seed):
    tiles = max(1, round(width_mm / a.tiles_mm))
    return f"""name = "box_w{width_mm:g}_h{height_mm:g}_s{seed}"
description = "box series: Type B x{a.grain_scale:g}, {a.cone}, {width_mm:g} x {height_mm:g} mm"
materials = ["B"]
cones = ["{a.cone}"]

[fidelity]
name = "box_w{width_mm:g}_h{height_mm:g}"
grain_scale = {a.grain_scale:g}
cone_scale = 1.0
width = "{width_mm:g} mm"
height = "{height_mm:g} mm"
tiles = [{tiles}, {tiles}]
speed = "50 mm/s"
dt_rayleigh = 0.55
margin = "0 mm"
force_every = 100
frames_per_run = 3
window_frames = 4
seed = {seed}
"""


def series_args(command):
    """The cone, grain scale and tile size of a series from its stored command."""
    ap = argparse.ArgumentParser()
    ap.add_argument("--cone", default=DEFAULTS["cone"])
    ap.add_argument("--grain-scale", type=float, default=DEFAULTS["grain_scale"])
    ap.add_argument("--tiles-mm", type=float, default=DEFAULTS["tiles_mm"])
    b, _ = ap.parse_known_args(shlex.split(command)[2:])
    return b


def same_runs(a, command):
    """Whether the series stored with `command` pushed the same runs as these arguments for the
    same width, height and seed: same cone, grain scale and tile size (study_text's inputs)."""
    b = series_args(command)
    return (b.cone, b.grain_scale, b.tiles_mm) == (a.cone, a.grain_scale, a.tiles_mm)


def dry_run(a, pending, result):
    """Prints each run still to push with its grains, push steps and minutes, and the total: the
    minutes at the median wall time per grain and push step of every stored run (its bed's
    preparation included; each run once, not again where another series reuses it), the push
    steps from the approach to burial (make_paper_push)."""
    import make_paper_push  # it imports this module: here, not at the top
    costs = []
    for series in result.get("series", {}).values():
        b = series_args(series["command"])
        for r in series.get("runs", {}).values():
            if "reused_from" in r or not r.get("wall_s") or not r.get("n_particles"):
                continue
            _, steps = make_paper_push.push_size(b.cone, r["width_mm"], r["height_mm"],
                                                 b.grain_scale)
            costs.append(r["wall_s"] / (r["n_particles"] * steps))
    cost = float(np.median(costs)) if costs else None
    total = 0.0
    for name, width, height in pending:
        grains, steps = make_paper_push.push_size(a.cone, width, height, a.grain_scale)
        minutes = cost * grains * steps / 60.0 if cost else None
        total += minutes or 0.0
        print(f"# {name}: about {grains:.3g} grains, {steps:.3g} push steps"
              + (f", about {minutes:.0f} min" if minutes else ""))
    print(f"# {len(pending)} run(s) to push" + (
        f", about {total:.0f} min in all at {cost:.3g} s per grain and push step "
        f"(the median of {len(costs)} stored runs)" if cost else
        ", no stored run to take a cost from"))


def run(cmd):
    print("+", " ".join(str(c) for c in cmd), flush=True)
    out = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if out.returncode != 0:
        sys.stdout.write(out.stdout)
        sys.exit(f"{cmd[0]} exited {out.returncode}")


def run_record(folder, cone):
    name = f"B_{cone}"
    s = json.loads((folder / name / "summary.json").read_text())
    with h5py.File(folder / name / "run.h5", "r") as h:
        z, fz = h["series/tip_depth"][:], h["series/force_z"][:]
    bins = export_paper_scale.force_bins(z, fz)
    keep = ("D_MALT", "D_TS", "loglog_slope", "beta_meas_deg", "beta_ci_deg",
            "beta_half_jump_deg", "beta_half_jump_ci_deg", "beta_ridge_deg", "beta_ridge_ci_deg",
            "zone_slip", "n_particles", "n_steps", "wall_s", "psi_bulk", "peak_overlap")
    return {"force_z_bins_N": bins, **{k: s.get(k) for k in keep}}


def mean_sd(values):
    v = [x for x in values if x is not None]
    if not v:
        return None, None
    return float(np.mean(v)), (float(np.std(v, ddof=1)) if len(v) > 1 else None)


def force_gap(a, b):
    """How far apart two force curves in the same bins lie: sum |a - b| / (sum (a + b) / 2).
    Symmetric in a and b, and weighted by the force, so that the deep bins, which carry the
    force, count for more than the shallow ones, where a few tenths of a newton differ by half
    from bed to bed (a mean of |a / b - 1| over the bins was dominated by those, and was not
    even symmetric)."""
    return float(np.sum(np.abs(a - b)) / np.sum(0.5 * (a + b)))


def setting_summary(runs):
    runs = sorted(runs, key=lambda r: r["seed"])
    n = min(len(r["force_z_bins_N"]) for r in runs)
    f = np.array([r["force_z_bins_N"][1:n] for r in runs])
    out = {"force_z_mean_bins_N": f.mean(axis=0).tolist()}
    if len(runs) > 1:
        out["force_between_beds_rel"] = float(np.mean(
            [force_gap(f[i], f[j]) for i in range(len(f)) for j in range(i + 1, len(f))]))
    for key in ("D_MALT", "D_TS", "loglog_slope", "beta_meas_deg", "beta_half_jump_deg",
                "beta_ridge_deg"):
        m, sd = mean_sd([r[key] for r in runs])
        out[key] = {"mean": m, "sd_between_beds": sd}
    return out


def offset(setting, reference):
    """The setting's means less the reference setting's, and whether each lies within the scatter
    between beds: F_z's offset of the mean bins (force_gap) against the larger of the two
    settings' mean force_gap between their own beds; a scalar's offset against twice
    the standard error of a difference of two means, sqrt(sd_s^2 / n_s + sd_ref^2 / n_ref), from
    each setting's spread between its beds. None where a setting has one bed (no scatter to
    compare with)."""
    n = min(len(setting["force_z_mean_bins_N"]), len(reference["force_z_mean_bins_N"]))
    a = np.array(setting["force_z_mean_bins_N"][:n])
    b = np.array(reference["force_z_mean_bins_N"][:n])
    force = force_gap(a, b)
    scatter = [x.get("force_between_beds_rel") for x in (setting, reference)]
    out = {"force_rel": force, "force_scatter_rel": None if None in scatter else max(scatter)}
    within = {"force": None if None in scatter else force <= max(scatter)}
    n_s, n_r = setting["beds"], reference["beds"]
    for key in ("D_MALT", "D_TS", "beta_meas_deg", "beta_half_jump_deg", "beta_ridge_deg"):
        x, y = setting[key]["mean"], reference[key]["mean"]
        rel = key.startswith("D_")
        out[key] = None if x is None or y is None else (x / y - 1.0 if rel else x - y)
        sd_s, sd_r = setting[key]["sd_between_beds"], reference[key]["sd_between_beds"]
        if out[key] is None or sd_s is None or sd_r is None:
            out[key + "_se"], within[key] = None, None
            continue
        se = math.sqrt(sd_s**2 / n_s + sd_r**2 / n_r) / (y if rel else 1.0)
        out[key + "_se"] = se
        within[key] = abs(out[key]) <= 2.0 * se
    out["within_scatter"] = within
    out["within"] = verdict(within)
    return out


JUDGED_ON = ("force", "D_MALT", "beta_half_jump_deg")


def verdict(within):
    """One setting's verdict from its within_scatter: False where an observable judged on lies
    outside its scatter, True where none does and at least one was judged, None where none could
    be (one bed: no scatter)."""
    judged = [within.get(k) for k in JUDGED_ON]
    if False in judged:
        return False
    return True if True in judged else None


def smallest_within(summaries, widths, heights):
    """The narrowest width (at the largest height) and the shallowest height (at the largest
    width) below the largest from which on every larger setting's F_z, D_MALT and beta by the
    half jump lie within the scatter between beds of the largest (verdict()): what the series
    shows to be enough; None for a dimension where no smaller setting does (the series is then
    too short in it to show convergence)."""
    def ok(name):
        return summaries.get(name, {}).get("offset_from_largest", {}).get("within") is True

    def first_from(values, name_of):
        # None where only the largest passes: the series then shows no smaller setting to be
        # enough, nor that the largest is (nothing larger was run).
        best = max(values)
        for v in sorted(values):
            if v < best and all(ok(name_of(u)) or u == best for u in values if u >= v):
                return v
        return None

    return {"width_mm": first_from(widths, lambda w: f"w{w:g}_h{max(heights):g}"),
            "height_mm": first_from(heights, lambda h: f"w{max(widths):g}_h{h:g}"),
            "judged_on": list(JUDGED_ON)}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=str(ROOT / "build"))
    ap.add_argument("--work", default=str(ROOT / "out" / "box_series"))
    ap.add_argument("--cone", default=DEFAULTS["cone"], choices=sorted(RADIUS_MM))
    ap.add_argument("--grain-scale", type=float, default=DEFAULTS["grain_scale"])
    ap.add_argument("--widths", default="2.5,3,4", help="box widths in units of 2R")
    ap.add_argument("--heights", default="50,70,90", help="bed heights, mm")
    ap.add_argument("--seeds", type=int, default=2)
    ap.add_argument("--tiles-mm", type=float, default=DEFAULTS["tiles_mm"])
    ap.add_argument("--out", default=str(HERE / "box_series" / "results.json"))
    ap.add_argument("--series", help="the key this series is stored under (default "
                    "<cone>_grains<g>)")
    ap.add_argument("--reuse-from", help="a stored series whose runs of the same study are "
                    "taken instead of pushed again")
    ap.add_argument("--dry-run", action="store_true",
                    help="run nothing: list the runs still to push and their estimated time")
    ap.add_argument("--summarise-only", action="store_true",
                    help="run nothing: summarise the runs already stored (a series stopped "
                         "part-way; the settings without runs are left out)")
    a = ap.parse_args()
    conepen = pathlib.Path(a.build) / "conepen"
    two_r = 2.0 * RADIUS_MM[a.cone]
    widths = [round(float(k) * two_r, 1) for k in a.widths.split(",")]
    heights = [float(h) for h in a.heights.split(",")]
    settings = sorted({(w, max(heights)) for w in widths} | {(max(widths), h) for h in heights})
    target = pathlib.Path(a.out)
    result = json.loads(target.read_text()) if target.exists() else {}
    # One file for every series, each under series.<cone>_grains<g> with its own command; the
    # file's command says so (a study copies the file and asks for one).
    result["command"] = ("/usr/bin/python3 data/reference/make_box_series.py, once per series: "
                         "each series' own command is under series.<key>.command")
    key = a.series or f"{a.cone}_grains{a.grain_scale:g}"
    entry = result.setdefault("series", {}).setdefault(key, {})
    entry["command"] = (f"/usr/bin/python3 data/reference/make_box_series.py --cone {a.cone} "
                        f"--grain-scale {a.grain_scale:g} --widths {a.widths} "
                        f"--heights {a.heights} --seeds {a.seeds} --tiles-mm {a.tiles_mm:g}"
                        + (f" --series {a.series}" if a.series else "")
                        + (f" --reuse-from {a.reuse_from}" if a.reuse_from else ""))
    entry["r_over_d"] = RADIUS_MM[a.cone] / (2.0 * a.grain_scale)
    runs = entry.setdefault("runs", {})
    if a.reuse_from:
        donor = result["series"].get(a.reuse_from)
        if donor is None or not same_runs(a, donor["command"]):
            sys.exit(f"--reuse-from {a.reuse_from}: no stored series of the same cone, grain "
                     f"scale and tiles in {target}")
        wanted = {f"w{w:g}_h{h:g}_s{s}" for w, h in settings for s in range(1, a.seeds + 1)}
        for name in wanted & donor["runs"].keys():
            runs.setdefault(name, {**donor["runs"][name], "reused_from": a.reuse_from})
    work = pathlib.Path(a.work) / key
    if a.dry_run:
        dry_run(a, [(f"w{w:g}_h{h:g}_s{s}", w, h) for w, h in settings
                    for s in range(1, a.seeds + 1) if f"w{w:g}_h{h:g}_s{s}" not in runs], result)
        return 0
    for width, height in settings:
        for seed in range(1, a.seeds + 1):
            name = f"w{width:g}_h{height:g}_s{seed}"
            if name in runs or a.summarise_only:
                continue
            study = work / f"{name}.toml"
            study.parent.mkdir(parents=True, exist_ok=True)
            study.write_text(study_text(a, width, height, seed))
            out = work / name
            run([conepen, "--quiet", "study", study, "-o", out])
            runs[name] = {"width_mm": width, "height_mm": height, "seed": seed,
                          "box_over_2R": width / two_r, **run_record(out, a.cone)}
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_text(json.dumps(result, indent=1) + "\n")
    summaries = {}
    for width, height in settings:
        group = [r for r in runs.values() if r["width_mm"] == width and r["height_mm"] == height]
        if group:
            summaries[f"w{width:g}_h{height:g}"] = {
                "width_mm": width, "height_mm": height, "box_over_2R": width / two_r,
                "beds": len(group), "grains": group[0]["n_particles"],
                "wall_s_mean": float(np.mean([r["wall_s"] for r in group])),
                **setting_summary(group)}
    ref = summaries.get(f"w{max(widths):g}_h{max(heights):g}")
    if ref:
        for s in summaries.values():
            s["offset_from_largest"] = offset(s, ref)
        # Without two beds of the reference there is no scatter to judge against.
        entry["smallest_within_scatter"] = (smallest_within(summaries, widths, heights)
                                            if ref["beds"] > 1 else None)
    entry["settings"] = summaries
    target.write_text(json.dumps(result, indent=1) + "\n")
    print(json.dumps({k: v.get("offset_from_largest") for k, v in summaries.items()}, indent=1))
    print(f"wrote {target}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
