#!/usr/bin/env python3
"""Speed against error: run the ladder of data/reference/ladder/ and write its results.

    python3 data/reference/make_speed_error.py [--conepen build/conepen] [--work out/ladder]
                                               [--rungs ref,grains15,...] [--reuse]

Every rung is a study of the same scenes (Types B and C x the 30 and 60 deg cones, R = 0.25
R_paper, a 64 x 64 x 40 mm periodic bed) that changes one knob against the rung before it:
grain scale, Young's modulus with dt, push speed. The finest, `ref`, is the reference. For
each rung the script records the wall time and particle-steps of its pushes (beds are
prepared once and cached, and a rung may find its beds in the cache of another: the pushes are
what each rung pays alike; a push's wall time is its run's wall time times the push's share of
the run's steps) and its error against the reference:

    err_D_MALT   = mean over the scenes of |D_MALT / D_MALT,ref - 1|        [-]
    err_slope    = mean over the scenes of |slope - slope_ref|             [-]
    err_beta_deg = mean over the scenes of |beta_meas - beta_meas,ref|     [deg], null when no
                   scene has a fitted beta in both runs

and the rungs `quick_seed2` .. `quick_seed4`, which repeat `quick` on other beds (seeds 2-4),
give the quick settings' error on four beds and the noise floor: the error that two equally
good runs of the quick settings show against each other, over the six pairs of the four beds
(`noise_floor`: mean, smallest and largest pair, and the largest single scene). `ref_seed2` ..
`ref_seed4` do the same for the reference (`reference_noise_floor`), and `quick_bias` compares
the means over the four beds of each, scene by scene, with the standard errors of the means:

    bias = mean(D_MALT, quick beds) / mean(D_MALT, reference beds) - 1
    se   = (1 + bias) sqrt((se_quick / mean_quick)^2 + (se_ref / mean_ref)^2)

the error of the quick settings themselves, with the scatter of single beds averaged down.
`grains15`, `soft`, `grains20` and `softer` have their `_seed2` .. `_seed4` repeats too, and
`setting_bias` lists the same comparison for each of those settings and quick: the cost in
error of each knob, told apart from the bed it ran on. The frozen*
rungs are `quick` with far-field freezing (numerics.freeze_beyond = 3, 2, 1.5 R); they are
also compared with `quick` itself, on the same bed (`same_bed_*` keys).

It writes data/reference/speed_error.json (the report's `speed_error` table and Pareto plot)
and data/reference/speed_error/<rung>/<run>.json (each run's summary.json with a thinned copy
of its force series), so that the plot is reproducible without rerunning the simulations.
`python3 data/reference/speed_error_tables.py` prints the tables from those files.
"""

import argparse
import json
import math
import os
import pathlib
import shutil
import subprocess
import sys
import time
import tomllib

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent

def beds(rung):
    """A rung and its repeats on the beds of seeds 2-4."""
    return (rung,) + tuple(f"{rung}_seed{k}" for k in (2, 3, 4))


REFERENCE = "ref"
REFERENCE_BEDS = beds("ref")  # the reference, four beds
NOISE = beds("quick")  # the quick settings, four beds
# Settings run on four beds, whose means are compared with the reference's (setting_bias).
FAMILIES = {rung: beds(rung) for rung in ("grains15", "soft", "quick", "grains20", "softer")}
RUNGS = [*REFERENCE_BEDS, *FAMILIES["grains15"], *FAMILIES["soft"], *NOISE,
         *FAMILIES["grains20"], *FAMILIES["softer"], "frozen3", "frozen2", "frozen15",
         "release2_10", "release2_100"]
# Rungs that differ from another by one shortcut on the same bed: their error against that
# rung is that shortcut's own cost (reported beside the error against the reference).
SAME_BED = {"frozen3": "quick", "frozen2": "quick", "frozen15": "quick", "release2_10": "quick",
            "release2_100": "quick"}
SERIES_ROWS = 300


def run_rung(conepen, rung, work, reuse):
    out = work / rung
    study = HERE / "ladder" / f"{rung}.toml"
    if reuse and (out / "study.json").is_file():
        return out
    # A study keeps the runs it finds complete for the same scene, whatever engine made them:
    # without --reuse every rung starts empty (the beds' cache, shared, stays).
    if out.exists():
        shutil.rmtree(out)
    out.mkdir(parents=True)
    beds = work / "beds"
    beds.mkdir(parents=True, exist_ok=True)
    link = out / "beds"
    if not link.exists():
        link.symlink_to(beds.resolve(), target_is_directory=True)
    t0 = time.monotonic()
    rc = subprocess.call([conepen, "-q", "study", str(study), "-o", str(out)])
    print(f"rung {rung}: conepen study exited {rc} after {time.monotonic() - t0:.0f} s",
          flush=True)
    if not (out / "study.json").is_file():
        sys.exit(f"rung {rung}: no study.json in {out}")
    return out


def summaries(conepen, out):
    study = json.loads((out / "study.json").read_text())
    runs = {}
    for r in study["runs"]:
        info = json.loads(subprocess.check_output(
            [conepen, "info", "--json", "--series", str(SERIES_ROWS),
             str(out / r["run"] / "run.h5")]))
        r = dict(r)
        r["series"] = info.get("series")
        rows = (r["series"] or {}).get("rows", [])
        dt = info["scene"]["numerics/dt"]["value"]
        push = round((rows[-1][0] - rows[0][0]) / dt) if len(rows) > 1 else 0
        r["push_steps"] = push
        r["push_wall_s"] = r["wall_s"] * push / r["n_steps"] if r["n_steps"] else 0.0
        runs[r["run"]] = r
    failed = {f["run"]: f["reason"] for f in study.get("failed_runs", [])}
    return runs, failed


def description(rung):
    with open(HERE / "ladder" / f"{rung}.toml", "rb") as f:
        return tomllib.load(f).get("description", "")


def finite(x):
    return isinstance(x, (int, float)) and math.isfinite(x)


def mean(xs):
    xs = [x for x in xs if finite(x)]
    return sum(xs) / len(xs) if xs else None


def errors(runs, ref):
    per = {}
    for name, r in runs.items():
        q = ref.get(name)
        if q is None:
            continue
        e = {}
        if finite(r.get("D_MALT")) and finite(q.get("D_MALT")) and q["D_MALT"] != 0:
            e["err_D_MALT"] = abs(r["D_MALT"] / q["D_MALT"] - 1)
        if finite(r.get("loglog_slope")) and finite(q.get("loglog_slope")):
            e["err_slope"] = abs(r["loglog_slope"] - q["loglog_slope"])
        if finite(r.get("beta_meas_deg")) and finite(q.get("beta_meas_deg")):
            e["err_beta_deg"] = abs(r["beta_meas_deg"] - q["beta_meas_deg"])
        per[name] = e
    return {
        "err_D_MALT": mean(e.get("err_D_MALT") for e in per.values()),
        "err_slope": mean(e.get("err_slope") for e in per.values()),
        "err_beta_deg": mean(e.get("err_beta_deg") for e in per.values()),
        "per_run": per,
    }


def noise_floor(data, rungs=NOISE):
    """The error between two beds of the same settings, over every pair of `rungs`."""
    beds = [r for r in rungs if r in data]
    pairs = []
    for k, a in enumerate(beds):
        for b in beds[k + 1:]:
            e = errors(data[a]["runs"], data[b]["runs"])
            worst = max((v.get("err_D_MALT", 0) for v in e["per_run"].values()), default=None)
            pairs.append({"settings": [a, b], "err_D_MALT": e["err_D_MALT"],
                          "err_slope": e["err_slope"], "worst_scene_err_D_MALT": worst})
    d = [p["err_D_MALT"] for p in pairs if finite(p["err_D_MALT"])]
    s = [p["err_slope"] for p in pairs if finite(p["err_slope"])]
    return {"settings": beds, "pairs": pairs,
            "err_D_MALT": mean(d), "err_D_MALT_range": [min(d), max(d)] if d else None,
            "err_slope": mean(s), "err_slope_range": [min(s), max(s)] if s else None,
            "worst_scene_err_D_MALT": max((p["worst_scene_err_D_MALT"] for p in pairs
                                           if finite(p["worst_scene_err_D_MALT"])), default=None)}


def mean_and_se(xs):
    xs = [x for x in xs if finite(x)]
    if not xs:
        return None, None
    m = sum(xs) / len(xs)
    if len(xs) < 2:
        return m, None
    return m, math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1) / len(xs))


def bias_of_means(data, settings):
    """The means over the beds `settings` against those of REFERENCE_BEDS, scene by scene."""
    quick = [r for r in settings if r in data]
    ref = [r for r in REFERENCE_BEDS if r in data]
    if len(quick) < 2 or len(ref) < 2:
        return None
    per = {}
    for scene in sorted(data[REFERENCE]["runs"]):
        mq, sq = mean_and_se(data[r]["runs"].get(scene, {}).get("D_MALT") for r in quick)
        mr, sr = mean_and_se(data[r]["runs"].get(scene, {}).get("D_MALT") for r in ref)
        if mq is None or mr is None or sq is None or sr is None or mr == 0:
            continue
        bias = mq / mr - 1
        se = (1 + bias) * math.sqrt((sq / mq) ** 2 + (sr / mr) ** 2)
        per[scene] = {"quick_mean": mq, "quick_se": sq, "reference_mean": mr,
                      "reference_se": sr, "bias": bias, "bias_se": se}
    return {"settings": quick, "reference_settings": ref, "per_scene": per,
            "err_D_MALT": mean(abs(v["bias"]) for v in per.values()),
            "bias_se_mean": mean(v["bias_se"] for v in per.values())}


def quick_bias(data):
    return bias_of_means(data, NOISE)


def setting_bias(data):
    """bias_of_means for every setting of FAMILIES that ran on two beds or more."""
    out = []
    for rung, settings in FAMILIES.items():
        b = bias_of_means(data, settings)
        if b:
            out.append({"setting": rung, **b})
    return out


def quick_error(rows):
    """The quick settings' error against the reference on each of the NOISE rungs' beds."""
    mine = [r for r in rows if r["setting"] in NOISE]
    d = [r["err_D_MALT"] for r in mine if finite(r["err_D_MALT"])]
    s = [r["err_slope"] for r in mine if finite(r["err_slope"])]
    return {"settings": [r["setting"] for r in mine],
            "err_D_MALT": mean(d), "err_D_MALT_range": [min(d), max(d)] if d else None,
            "err_slope": mean(s), "err_slope_range": [min(s), max(s)] if s else None,
            "wall_s": mean([r["wall_s"] for r in mine])}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--conepen", default=str(ROOT / "build" / "conepen"))
    ap.add_argument("--work", default=str(ROOT / "out" / "ladder"))
    ap.add_argument("--rungs", default=",".join(RUNGS))
    ap.add_argument("--reuse", action="store_true",
                    help="keep rungs that already have a study.json")
    a = ap.parse_args()
    rungs = a.rungs.split(",")
    if REFERENCE not in rungs:
        sys.exit(f"the rungs must include the reference '{REFERENCE}'")
    work = pathlib.Path(a.work)
    data = {}
    for rung in rungs:
        out = run_rung(a.conepen, rung, work, a.reuse)
        study = json.loads((out / "study.json").read_text())
        runs, failed = summaries(a.conepen, out)
        data[rung] = {"study": study, "runs": runs, "failed": failed}

    ref = data[REFERENCE]["runs"]
    rows = []
    for rung in rungs:
        d = data[rung]
        fid = d["study"]["fidelity"]
        runs = d["runs"]
        e = errors(runs, ref)
        wall = sum(r["push_wall_s"] for r in runs.values())
        steps = sum(r["push_steps"] * r["n_particles"] for r in runs.values())
        same = {}
        if rung in SAME_BED and SAME_BED[rung] in data:
            e2 = errors(runs, data[SAME_BED[rung]]["runs"])
            same = {"same_bed_against": SAME_BED[rung],
                    "same_bed_err_D_MALT": e2["err_D_MALT"],
                    "same_bed_err_slope": e2["err_slope"],
                    "same_bed_per_run": e2["per_run"]}
        frozen = [r.get("frozen_grains", 0) / r["n_particles"] for r in runs.values()]
        rows.append({
            "setting": rung,
            "description": description(rung),
            "against": REFERENCE,
            "grain_scale": fid.get("grain_scale"),
            "youngs_modulus_Pa": fid.get("youngs_modulus_Pa"),
            "dt_s": fid.get("dt_s"),
            "runs": len(runs),
            "failed_runs": d["failed"],
            "wall_s": wall,
            "particle_steps": steps,
            "peak_overlap": max((r["peak_overlap"] for r in runs.values()
                                 if finite(r.get("peak_overlap"))), default=None),
            "err_D_MALT": e["err_D_MALT"],
            "err_slope": e["err_slope"],
            "err_beta_deg": e["err_beta_deg"],
            "per_run": e["per_run"],
            "frozen_fraction": mean(frozen),
            **same,
        })

    keep = HERE / "speed_error"
    if keep.exists():
        shutil.rmtree(keep)
    for rung in rungs:
        (keep / rung).mkdir(parents=True)
        for name, r in data[rung]["runs"].items():
            (keep / rung / f"{name}.json").write_text(json.dumps(r, separators=(",", ":")) + "\n")
    result = {
        "reference": f"the rung '{REFERENCE}' ({description(REFERENCE)})",
        "scenes": sorted(ref),
        "noise_floor": noise_floor(data),
        "reference_noise_floor": noise_floor(data, REFERENCE_BEDS),
        "quick_error": quick_error(rows),
        "quick_bias": quick_bias(data),
        "setting_bias": setting_bias(data),
        "command": "python3 data/reference/make_speed_error.py",
        "conepen": data[REFERENCE]["study"].get("provenance", {}),
        "rows": rows,
    }
    (HERE / "speed_error.json").write_text(json.dumps(result, indent=1) + "\n")
    for r in rows:
        f = lambda x, p: "-" if x is None else f"{x:.{p}f}"
        print(f"{r['setting']:12s} wall {r['wall_s']:7.1f} s  {r['particle_steps']:.3g} p-s  "
              f"err D_MALT {f(r['err_D_MALT'], 3)}  err slope {f(r['err_slope'], 2)}  "
              f"peak overlap {f(r['peak_overlap'], 3)}  vs {r['against']}"
              + (f"; vs {r['same_bed_against']} (same bed): D_MALT "
                 f"{f(r['same_bed_err_D_MALT'], 3)}, slope {f(r['same_bed_err_slope'], 2)}"
                 if "same_bed_against" in r else "")
              + (f"; frozen {100 * r['frozen_fraction']:.0f} %" if r["frozen_fraction"] else ""))
    n, q = result["noise_floor"], result["quick_error"]
    if n["err_D_MALT"] is not None:
        print(f"noise floor over {len(n['pairs'])} pairs of {', '.join(n['settings'])}: D_MALT "
              f"{n['err_D_MALT']:.3f} "
              f"({n['err_D_MALT_range'][0]:.3f}-{n['err_D_MALT_range'][1]:.3f}), "
              f"slope {n['err_slope']:.2f}; worst scene {n['worst_scene_err_D_MALT']:.3f}")
    r = result["reference_noise_floor"]
    if r["err_D_MALT"] is not None:
        print(f"reference's noise floor over {len(r['pairs'])} pairs: D_MALT {r['err_D_MALT']:.3f} "
              f"({r['err_D_MALT_range'][0]:.3f}-{r['err_D_MALT_range'][1]:.3f})")
    b = result["quick_bias"]
    if b:
        for scene, v in b["per_scene"].items():
            print(f"  {scene}: quick {v['quick_mean']:.3f} +- {v['quick_se']:.3f}, reference "
                  f"{v['reference_mean']:.3f} +- {v['reference_se']:.3f}: bias "
                  f"{v['bias']:+.3f} +- {v['bias_se']:.3f}")
        print(f"quick's mean against the reference's mean: |bias| {b['err_D_MALT']:.3f} on average "
              f"(standard error {b['bias_se_mean']:.3f})")
    for sb in result["setting_bias"]:
        print(f"{sb['setting']} ({len(sb['settings'])} beds) against the reference's mean: |bias| "
              f"{sb['err_D_MALT']:.3f} on average (standard error {sb['bias_se_mean']:.3f}): "
              + ", ".join(f"{scene} {v['bias']:+.3f} +- {v['bias_se']:.3f}"
                          for scene, v in sb["per_scene"].items()))
    if q["err_D_MALT"] is not None:
        print(f"quick settings against the reference on {len(q['settings'])} beds: D_MALT "
              f"{q['err_D_MALT']:.3f} "
              f"({q['err_D_MALT_range'][0]:.3f}-{q['err_D_MALT_range'][1]:.3f}), "
              f"slope {q['err_slope']:.2f}")


if __name__ == "__main__":
    main()
