#!/usr/bin/env python3
"""The angle of repose against the pile's size, and phi where it has converged:
data/reference/piles/results.json.

    /usr/bin/python3 data/reference/make_piles.py [--build build] [--work out/piles]
        [--materials A,B,C,D] [--sizes 1000,4000,16000,32000] [--seeds 1] [--largest-seeds 3]
        [--awake-sizes 1000,4000] [--awake-seeds 3] [--threads 2] [--dry-run]

Each material of Table 1 is poured as data/scenes/sandpile_*.toml pours it (dem/sandpile.hpp:
grains 2.5x the paper's size, 8 grains per sqrt(d/g) through an inlet kept 2 d above the pile,
a rough base of fixed grains over the whole floor, the box 1.5 toe radii across) at each pile
size of --sizes, --seeds times (--largest-seeds at the largest size, --awake-seeds at the
--awake-sizes), with sleeping grains (numerics.sleep: the grains at rest in the pile drop out
of the integration). Their effect on phi is measured on the same pours (same seeds: the same
inlet draws) with every grain awake at --awake-sizes, --awake-seeds times: results.json's
sleep_against_awake gives, per material and size, the mean of the sleeping pours' phi minus
the awake pours', with its standard error from the two sets' seed scatter. phi of each pile
is the flank fit of analysis/repose_fit.hpp (`conepen info --json`).

phi(N) is fitted per material by weighted least squares to phi(N) = phi_inf - a N^(-1/3) (the
grains across the pile grow as N^(1/3); the apex and toe, which the fit leaves out, take a
share of the flank that falls as 1/(grains across)), each size weighted by the inverse square
of its standard error (over its seeds, or the fit's own for one seed); phi_inf and its
standard error are "phi at convergence", set beside the paper's 17.3 / 25.0 / 35.6 / 38.6 deg.
Each pile is written into results.json as soon as it ends, and a killed pour resumes from its
checkpoint when the command is given again. --dry-run prints the pours and their estimated
cost without running them. Cost grows with N^2 awake (4000 grains: about 10 minutes on one
core; 32 000 would take half a day) and far less with sleeping grains; run it alone.
"""

import argparse
import json
import math
import pathlib
import shlex
import subprocess
import sys
import time

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent
sys.path.insert(0, str(HERE))
from make_pile_equivalence import mean_se  # noqa: E402  (the folder of this script)

PAPER_PHI_DEG = {"A": 17.3, "B": 25.0, "C": 35.6, "D": 38.6}


def scene_text(material, grains, seed, sleep):
    return (f'name = "pile_{material}_{grains}_{"sleep" if sleep else "awake"}_s{seed}"\n'
            f'kind = "sandpile"\n'
            f'[material]\nfrom = "{ROOT / "data" / "materials" / (material + ".toml")}"\n'
            f"[bed]\ngrain_scale = 2.5\n[sandpile]\ngrains = {grains}\npour_rate = 8\n"
            f"[numerics]\ndt_rayleigh = 0.55\nseed = {seed}\n"
            f"sleep = {'true' if sleep else 'false'}\n")


def run(cmd):
    print("+", " ".join(shlex.quote(str(c)) for c in cmd), flush=True)
    subprocess.run([str(c) for c in cmd], check=True)


def pile_of(conepen, run_file):
    out = subprocess.run([conepen, "info", "--json", str(run_file)], capture_output=True,
                         text=True, check=True).stdout
    s = json.loads(out)["sandpile"]
    return {"phi_deg": s["phi_measured_deg"], "se_deg": s["phi_measured_se_deg"],
            "fit_status": s["fit_status"], "settled": s["settled"], "grains": s["n_poured"],
            "asleep_share": s.get("asleep_share"), "n_steps": s.get("n_steps"),
            "particle_steps_per_s": s.get("particle_steps_per_s")}


def fit_convergence(points):
    """phi(N) = phi_inf - a N^(-1/3) by weighted least squares over [(N, phi, se)]: phi_inf,
    a, their standard errors (from the weights, scaled by the reduced chi^2 when it exceeds 1)
    and the reduced chi^2; None with fewer than three sizes."""
    pts = [(n, p, s) for n, p, s in points if p is not None and s]
    if len(pts) < 3:
        return None
    xs = [n ** (-1.0 / 3.0) for n, _, _ in pts]
    ws = [1.0 / s ** 2 for _, _, s in pts]
    ys = [p for _, p, _ in pts]
    sw = sum(ws)
    swx = sum(w * x for w, x in zip(ws, xs))
    swy = sum(w * y for w, y in zip(ws, ys))
    swxx = sum(w * x * x for w, x in zip(ws, xs))
    swxy = sum(w * x * y for w, x, y in zip(ws, xs, ys))
    det = sw * swxx - swx * swx
    slope = (sw * swxy - swx * swy) / det
    intercept = (swxx * swy - swx * swxy) / det
    chi2 = sum(w * (y - intercept - slope * x) ** 2 for w, x, y in zip(ws, xs, ys))
    red = chi2 / (len(pts) - 2)
    scale = max(1.0, red)
    return {"phi_inf_deg": intercept, "phi_inf_se_deg": math.sqrt(scale * swxx / det),
            "a_deg": -slope, "a_se_deg": math.sqrt(scale * sw / det), "reduced_chi2": red,
            "sizes": [n for n, _, _ in pts], "model": "phi(N) = phi_inf - a N^(-1/3)"}


def estimate_minutes(grains, sleep):
    """Awake: the 1000-grain pour's 40 s on one core, times N^2; asleep, a guess (N^(5/3)) that
    the stored wall times replace."""
    awake = 40.0 * (grains / 1000.0) ** 2 / 60.0
    return awake if not sleep else awake * (grains / 1000.0) ** (-1.0 / 3.0)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=str(ROOT / "build"))
    ap.add_argument("--work", default=str(ROOT / "out" / "piles"))
    ap.add_argument("--materials", default="A,B,C,D")
    ap.add_argument("--sizes", default="1000,4000,16000,32000")
    ap.add_argument("--seeds", type=int, default=1)
    ap.add_argument("--largest-seeds", type=int, default=3)
    ap.add_argument("--awake-sizes", default="1000,4000")
    ap.add_argument("--awake-seeds", type=int, default=3)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--out", default=str(HERE / "piles" / "results.json"))
    ap.add_argument("--dry-run", action="store_true")
    a = ap.parse_args()
    conepen = str(pathlib.Path(a.build) / "conepen")
    materials = a.materials.split(",")
    sizes = sorted(int(x) for x in a.sizes.split(","))
    awake_sizes = sorted(int(x) for x in a.awake_sizes.split(",")) if a.awake_sizes else []
    target = pathlib.Path(a.out)
    result = json.loads(target.read_text()) if target.exists() else {}
    result["command"] = ("/usr/bin/python3 data/reference/make_piles.py "
                         f"--materials {a.materials} --sizes {a.sizes} --seeds {a.seeds} "
                         f"--largest-seeds {a.largest_seeds} --awake-sizes {a.awake_sizes} "
                         f"--awake-seeds {a.awake_seeds} --threads {a.threads}")
    result["protocol"] = {"grain_scale": 2.5, "pour_rate_per_sqrt_d_g": 8, "dt_rayleigh": 0.55,
                          "threads": a.threads, "paper_phi_deg": PAPER_PHI_DEG}
    piles = result.setdefault("piles", {})
    plan = []
    for m in materials:
        for n in sizes:
            # Where the awake pours measure the sleeping ones' effect, as many seeds of both.
            seeds = a.largest_seeds if n == sizes[-1] else a.seeds
            if n in awake_sizes:
                seeds = max(seeds, a.awake_seeds)
            for seed in range(1, seeds + 1):
                plan.append((m, n, seed, True))
        for n in awake_sizes:
            for seed in range(1, a.awake_seeds + 1):
                plan.append((m, n, seed, False))
    # Cheapest first: every material's small piles are stored before a large one starts.
    plan.sort(key=lambda p: (p[1], not p[3], p[0], p[2]))
    for m, n, seed, sleep in plan:
        key = f"{m}_{n}_{'sleep' if sleep else 'awake'}_s{seed}"
        if key in piles:
            continue
        print(f"# {key}: about {estimate_minutes(n, sleep):.0f} min (one core, awake-scaled)",
              flush=True)
        if a.dry_run:
            continue
        d = pathlib.Path(a.work) / key
        d.mkdir(parents=True, exist_ok=True)
        scene = d / "pile.toml"
        scene.write_text(scene_text(m, n, seed, sleep))
        t0 = time.monotonic()
        run([conepen, "--threads", str(a.threads), "-q", "simulate", scene, "-o", d / "pile.h5"])
        piles[key] = {"material": m, "grains": n, "seed": seed, "sleep": sleep,
                      **pile_of(conepen, d / "pile.h5"),
                      "command_wall_s": round(time.monotonic() - t0, 1)}
        print(json.dumps(piles[key]), flush=True)
        summarise(result, materials)
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_text(json.dumps(result, indent=1) + "\n")
    if not a.dry_run:
        summarise(result, materials)
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_text(json.dumps(result, indent=1) + "\n")
        print(f"wrote {target}")
    return 0


def summarise(result, materials):
    """Per material and size the mean phi over seeds (sleeping and awake apart), the sleeping
    pours' offset from the awake ones, and the fit of phi(N) to the sleeping pours."""
    piles = result.get("piles", {})
    by_material = {}
    for m in materials:
        rows = [p for p in piles.values() if p["material"] == m]
        sizes = {}
        for n in sorted({p["grains"] for p in rows}):
            entry = {}
            for mode, flag in (("sleep", True), ("awake", False)):
                group = [p for p in rows if p["grains"] == n and p["sleep"] == flag]
                if not group:
                    continue
                mean, se = mean_se([p["phi_deg"] for p in group])
                if se is None and len(group) == 1:
                    se = group[0].get("se_deg")
                entry[mode] = {"phi_mean_deg": mean, "phi_se_deg": se, "pours": len(group)}
            s, w = entry.get("sleep"), entry.get("awake")
            if s and w and s["phi_mean_deg"] is not None and w["phi_mean_deg"] is not None:
                se = (math.sqrt(s["phi_se_deg"] ** 2 + w["phi_se_deg"] ** 2)
                      if s["phi_se_deg"] and w["phi_se_deg"] else None)
                entry["sleep_against_awake"] = {
                    "phi_diff_deg": s["phi_mean_deg"] - w["phi_mean_deg"], "se_deg": se}
            sizes[str(n)] = entry
        fit = fit_convergence([(int(n), e["sleep"]["phi_mean_deg"], e["sleep"]["phi_se_deg"])
                               for n, e in sizes.items() if "sleep" in e])
        by_material[m] = {"paper_phi_deg": PAPER_PHI_DEG.get(m), "sizes": sizes,
                          "convergence": fit}
    result["materials"] = by_material


if __name__ == "__main__":
    sys.exit(main())
