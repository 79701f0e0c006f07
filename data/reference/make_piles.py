#!/usr/bin/env python3
"""The angle of repose against the pile's size, and phi where it has converged:
data/reference/piles/results.json.

    /usr/bin/python3 data/reference/make_piles.py [--build build] [--work out/piles]
        [--materials A,B,C,D] [--sizes 1000,4000] [--seeds 3] [--largest-seeds 3]
        [--sleep-sizes 1000,4000] [--sleep-seeds 3] [--rate-sizes 2000] [--rates 16,32]
        [--rate-materials B,C] [--rate-seeds 3] [--soft-divisors 10]
        [--soft-sizes 1000,4000,16000,32000] [--soft-seeds 3] [--soft-materials A,B,C,D]
        [--threads 2] [--dry-run]

Each material of Table 1 is poured as data/scenes/sandpile_*.toml pours it (dem/sandpile.hpp:
grains 2.5x the paper's size, 8 grains per sqrt(d/g) through an inlet kept 2 d above the pile,
a rough base of fixed grains over the whole floor, the box 1.5 toe radii across), every grain
awake, at each pile size of --sizes, --seeds times (--largest-seeds at the largest size). The
large piles (16 000 and 32 000 grains) are by default poured only with softer grains (below):
at Table 1's stiffness each would take hours.

Three measured shortcuts, each against those pours on the same seeds (the same inlet draws):
- sleeping grains (numerics.sleep) at --sleep-sizes, --sleep-seeds times: results.json's
  sleep_against_awake gives, per material and size, the mean of the sleeping pours' phi minus
  the awake pours', with its standard error from the two sets' seed scatter. A pile under a
  continuing pour rings (its grains' speeds are mm/s while they drift a tenth of that), so few
  of its grains stay asleep and the stored wall times show what that buys;
- faster pours: --rates (grains per sqrt(d/g)) at --rate-sizes for --rate-materials,
  --rate-seeds times, awake; rate_against_8 gives each rate's mean phi minus the 8-grain pours'.
- softer grains: Young's modulus divided by each F of --soft-divisors at --soft-sizes for
  --soft-materials, --soft-seeds times (--largest-seeds at the largest), awake at 8 grains per
  sqrt(d/g). dt = 0.55 T_R grows as F^(1/2), so a pour takes sqrt(F) times fewer steps (3.2x
  for F = 10). softened_against_full gives, at every size poured both ways, the softened
  pours' mean phi minus the full-stiffness pours'; convergence_softened.<F> fits phi(N) to the
  softened pours alone, so that the large piles, which cost hours at Table 1's stiffness, can
  be poured soft once the offset is shown to lie within the scatter. A static pile of 32 000
  grains presses about 2 kPa on its base, which overlaps grains of E / 10 by about 0.15 % of d.
  The impacts set the limit: at F = 30 a grain of the first 1000-grain pour struck the base
  with an overlap of 5.06 % of its radius and the run's guard (5 %) stopped it; Hertz's peak
  overlap grows as F^(2/5), so F = 10, the default, should peak at about 3.3 % (an estimate
  from that scaling, not a measured overlap).
phi of each pile is the flank fit of analysis/repose_fit.hpp (`conepen info --json`).

phi(N) is fitted per material by weighted least squares to phi(N) = phi_inf - a N^(-1/3) (the
grains across the pile grow as N^(1/3); the apex and toe, which the fit leaves out, take a
share of the flank that falls as 1/(grains across)) over the awake pours at 8 grains per
sqrt(d/g), each size weighted by the inverse square of its standard error (over its seeds, or
the fit's own for one seed), at Table 1's stiffness and, apart, for each divisor's softened
pours; phi_inf and its standard error are "phi at convergence", set beside the paper's 17.3 /
25.0 / 35.6 / 38.6 deg. Each pile is written into results.json as
soon as it ends; a pour stopped part-way (SIGTERM, or a lost session) goes on from its last
checkpoint, written every 10 minutes, when the command is given again. --dry-run prints the
pours and their estimated cost without running them. The cost grows as N^2 (the pour's steps
and its grains both grow as N; measured N^1.7 from 1000 to 4000): 1000 grains take about 20 s
on 2 cores, 32 000 about 2 hours at Table 1's stiffness and about 40 minutes at E / 10; run it
alone.
"""

import argparse
import json
import math
import pathlib
import shlex
import subprocess
import sys
import time
import tomllib

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent
sys.path.insert(0, str(HERE))
from make_pile_equivalence import mean_se  # noqa: E402  (the folder of this script)

PAPER_PHI_DEG = {"A": 17.3, "B": 25.0, "C": 35.6, "D": 38.6}


RATE = 8  # the protocol's pour rate [grains per sqrt(d/g)]
PRESSURE_UNITS = {"Pa": 1.0, "kPa": 1e3, "MPa": 1e6, "GPa": 1e9}


def pile_key(material, grains, seed, sleep, rate=RATE, soft=1):
    return (f"{material}_{grains}_{'sleep' if sleep else 'awake'}_s{seed}"
            + ("" if rate == RATE else f"_rate{rate:g}")
            + ("" if soft == 1 else f"_soft{soft:g}"))


def material_file(material):
    return ROOT / "data" / "materials" / (material + ".toml")


def youngs_modulus_pa(material):
    """Young's modulus of data/materials/<material>.toml [Pa], from its "1.0 GPa" string."""
    with open(material_file(material), "rb") as f:
        text = tomllib.load(f)["youngs_modulus"]
    value, unit = str(text).split()
    return float(value) * PRESSURE_UNITS[unit]


def scene_text(material, grains, seed, sleep, rate=RATE, soft=1):
    stiffness = ("" if soft == 1 else
                 f'youngs_modulus = "{youngs_modulus_pa(material) / soft:.6g} Pa"\n')
    return (f'name = "pile_{pile_key(material, grains, seed, sleep, rate, soft)}"\n'
            f'kind = "sandpile"\n'
            f'[material]\nfrom = "{material_file(material)}"\n{stiffness}'
            f"[bed]\ngrain_scale = 2.5\n[sandpile]\ngrains = {grains}\npour_rate = {rate:g}\n"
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


def estimate_minutes(grains, rate=RATE, soft=1):
    """The 1000-grain pour's 20 s on 2 cores, times N^1.7 (measured from 1000 to 4000 grains,
    with or without sleeping grains); the pour, three quarters of the steps at 8 grains per
    sqrt(d/g), shortened by a faster rate; all of it by sqrt(F) for grains F times softer."""
    return (20.0 * (grains / 1000.0) ** 1.7 * (0.25 + 0.75 * RATE / rate) / math.sqrt(soft)
            / 60.0)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=str(ROOT / "build"))
    ap.add_argument("--work", default=str(ROOT / "out" / "piles"))
    ap.add_argument("--materials", default="A,B,C,D")
    ap.add_argument("--sizes", default="1000,4000")
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--largest-seeds", type=int, default=3)
    ap.add_argument("--sleep-sizes", default="1000,4000")
    ap.add_argument("--sleep-seeds", type=int, default=3)
    ap.add_argument("--rate-sizes", default="2000")
    ap.add_argument("--rates", default="16,32")
    ap.add_argument("--rate-materials", default="B,C")
    ap.add_argument("--rate-seeds", type=int, default=3)
    ap.add_argument("--soft-divisors", default="10")
    ap.add_argument("--soft-sizes", default="1000,4000,16000,32000")
    ap.add_argument("--soft-seeds", type=int, default=3)
    ap.add_argument("--soft-materials", default="A,B,C,D")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--out", default=str(HERE / "piles" / "results.json"))
    ap.add_argument("--dry-run", action="store_true")
    a = ap.parse_args()
    conepen = str(pathlib.Path(a.build) / "conepen")
    materials = a.materials.split(",")
    ints = lambda text: sorted(int(x) for x in text.split(",")) if text else []  # noqa: E731
    sizes, sleep_sizes, rate_sizes = ints(a.sizes), ints(a.sleep_sizes), ints(a.rate_sizes)
    rates = sorted(float(x) for x in a.rates.split(",")) if a.rates else []
    softs = sorted(float(x) for x in a.soft_divisors.split(",")) if a.soft_divisors else []
    soft_sizes = ints(a.soft_sizes)
    if any(f < 1 for f in softs):
        sys.exit(f"--soft-divisors {a.soft_divisors}: each divisor of E must be at least 1")
    target = pathlib.Path(a.out)
    result = json.loads(target.read_text()) if target.exists() else {}
    # Every command that added pours, in order: the file holds the pours of all of them.
    commands = result.get("commands", [result["command"]] if "command" in result else [])
    options = {"materials": a.materials, "sizes": a.sizes, "seeds": a.seeds,
               "largest-seeds": a.largest_seeds, "sleep-sizes": a.sleep_sizes,
               "sleep-seeds": a.sleep_seeds, "rate-sizes": a.rate_sizes, "rates": a.rates,
               "rate-materials": a.rate_materials, "rate-seeds": a.rate_seeds,
               "soft-divisors": a.soft_divisors, "soft-sizes": a.soft_sizes,
               "soft-seeds": a.soft_seeds, "soft-materials": a.soft_materials,
               "threads": a.threads}
    result["command"] = "/usr/bin/python3 data/reference/make_piles.py " + " ".join(
        f"--{k} {shlex.quote(str(v))}" for k, v in options.items())
    result["protocol"] = {"grain_scale": 2.5, "pour_rate_per_sqrt_d_g": RATE,
                          "dt_rayleigh": 0.55, "threads": a.threads,
                          "paper_phi_deg": PAPER_PHI_DEG}
    piles = result.setdefault("piles", {})
    plan = set()  # (material, grains, seed, sleep, rate, soft)
    for m in materials:
        for n in sizes:
            for seed in range(1, (a.largest_seeds if n == sizes[-1] else a.seeds) + 1):
                plan.add((m, n, seed, False, RATE, 1))
        for n in sleep_sizes:  # each sleeping pour beside the awake pour of its seed
            for seed in range(1, a.sleep_seeds + 1):
                plan |= {(m, n, seed, True, RATE, 1), (m, n, seed, False, RATE, 1)}
        if m in a.rate_materials.split(","):
            for n in rate_sizes:
                for seed in range(1, a.rate_seeds + 1):
                    plan |= {(m, n, seed, False, r, 1) for r in rates + [RATE]}
        if m in a.soft_materials.split(","):
            for n in soft_sizes:
                last = n == soft_sizes[-1]
                for seed in range(1, (a.largest_seeds if last else a.soft_seeds) + 1):
                    plan |= {(m, n, seed, False, RATE, f) for f in softs}
    # Cheapest first: every material's small piles are stored before a large one starts.
    plan = sorted(plan, key=lambda p: (estimate_minutes(p[1], p[4], p[5]), p[3], p[0], p[2]))
    for m, n, seed, sleep, rate, soft in plan:
        key = pile_key(m, n, seed, sleep, rate, soft)
        if key in piles:
            continue
        print(f"# {key}: about {estimate_minutes(n, rate, soft):.1f} min", flush=True)
        if a.dry_run:
            continue
        d = pathlib.Path(a.work) / key
        d.mkdir(parents=True, exist_ok=True)
        scene = d / "pile.toml"
        scene.write_text(scene_text(m, n, seed, sleep, rate, soft))
        t0 = time.monotonic()
        # A pour stopped part-way left its checkpoint (every 10 min): it goes on from there.
        resume = ["--resume"] if (d / "pile.h5.checkpoint").is_dir() else []
        run([conepen, "--threads", str(a.threads), "--checkpoint-every", "600", "-q",
             "simulate", scene, "-o", d / "pile.h5", *resume])
        piles[key] = {"material": m, "grains": n, "seed": seed, "sleep": sleep,
                      "pour_rate_per_sqrt_d_g": rate, "stiffness_divisor": soft,
                      **pile_of(conepen, d / "pile.h5"),
                      "command_wall_s": round(time.monotonic() - t0, 1)}
        print(json.dumps(piles[key]), flush=True)
        if result["command"] not in commands:
            commands.append(result["command"])
        result["commands"] = commands
        summarise(result, materials)
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_text(json.dumps(result, indent=1) + "\n")
    if not a.dry_run:
        summarise(result, materials)
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_text(json.dumps(result, indent=1) + "\n")
        print(f"wrote {target}")
    return 0


def mode_mean(group):
    """Mean phi over the pours of one setting, its standard error (the seeds' scatter, or the
    flank fit's own for one pour) and the number of pours; None for none."""
    if not group:
        return None
    mean, se = mean_se([p["phi_deg"] for p in group])
    if se is None and len(group) == 1:
        se = group[0].get("se_deg")
    return {"phi_mean_deg": mean, "phi_se_deg": se, "pours": len(group)}


def offset(a, b):
    """a's mean phi minus b's, with the standard error of the difference; None unless both."""
    if not a or not b or a["phi_mean_deg"] is None or b["phi_mean_deg"] is None:
        return None
    se = (math.sqrt(a["phi_se_deg"] ** 2 + b["phi_se_deg"] ** 2)
          if a["phi_se_deg"] and b["phi_se_deg"] else None)
    return {"phi_diff_deg": a["phi_mean_deg"] - b["phi_mean_deg"], "se_deg": se}


def summarise(result, materials):
    """Per material and size the mean phi over seeds (sleeping and awake apart, at the
    protocol's rate and Table 1's stiffness; awake at each other rate; awake and softened by
    each divisor), the shortcuts' offsets from the awake pours, and the fits of phi(N) to the
    awake pours and to each divisor's softened pours."""
    piles = result.get("piles", {})
    by_material = {}
    for m in materials:
        rows = [p for p in piles.values() if p["material"] == m]
        sizes = {}
        for n in sorted({p["grains"] for p in rows}):
            at_n = [p for p in rows if p["grains"] == n]
            full = [p for p in at_n if p.get("stiffness_divisor", 1) == 1]
            at_rate = lambda r, group: [p for p in group  # noqa: E731
                                        if p.get("pour_rate_per_sqrt_d_g", RATE) == r]
            entry = {}
            for mode, flag in (("sleep", True), ("awake", False)):
                e = mode_mean(at_rate(RATE, [p for p in full if p["sleep"] == flag]))
                if e:
                    entry[mode] = e
            diff = offset(entry.get("sleep"), entry.get("awake"))
            if diff:
                entry["sleep_against_awake"] = diff
            awake = [p for p in full if not p["sleep"]]
            other = sorted({p.get("pour_rate_per_sqrt_d_g", RATE) for p in awake} - {RATE})
            if other:
                entry["rates"] = {f"{r:g}": mode_mean(at_rate(r, awake)) for r in other}
                entry["rate_against_8"] = {f"{r:g}": offset(entry["rates"][f"{r:g}"],
                                                            entry.get("awake"))
                                           for r in other}
            softs = sorted({p.get("stiffness_divisor", 1) for p in at_n} - {1})
            if softs:
                soft_pours = lambda f: at_rate(RATE, [  # noqa: E731
                    p for p in at_n if p.get("stiffness_divisor", 1) == f and not p["sleep"]])
                means = {f"{f:g}": mode_mean(soft_pours(f)) for f in softs}
                means = {k: v for k, v in means.items() if v}
                if means:
                    entry["softened"] = means
                against = {k: offset(v, entry.get("awake")) for k, v in means.items()}
                if any(against.values()):
                    entry["softened_against_full"] = {k: v for k, v in against.items() if v}
            sizes[str(n)] = entry
        fit = fit_convergence([(int(n), e["awake"]["phi_mean_deg"], e["awake"]["phi_se_deg"])
                               for n, e in sizes.items() if "awake" in e])
        soft_fits = {}
        for f in sorted({k for e in sizes.values() for k in e.get("softened", {})}, key=float):
            soft_fits[f] = fit_convergence([
                (int(n), e["softened"][f]["phi_mean_deg"], e["softened"][f]["phi_se_deg"])
                for n, e in sizes.items() if e.get("softened", {}).get(f)])
        by_material[m] = {"paper_phi_deg": PAPER_PHI_DEG.get(m), "sizes": sizes,
                          "convergence": fit}
        if soft_fits:
            by_material[m]["convergence_softened"] = soft_fits
    result["materials"] = by_material


if __name__ == "__main__":
    sys.exit(main())
