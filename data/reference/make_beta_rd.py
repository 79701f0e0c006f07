#!/usr/bin/env python3
"""beta_meas against R/d in Table 1's grains: the 60 and 75 deg cones made smaller.

    /usr/bin/python3 data/reference/make_beta_rd.py [--build build] [--cones cone60,cone75]
        [--r-over-d 7,10,14.3] [--seeds 1,2] [--modes awake] [--again] [--dry-run]

Type B exactly as Table 1 (d = 2.0 mm mean), each cone of --cones scaled to R = (R/d) d for
each R/d of --r-over-d (the paper's 42.9 mm is R/d = 21.45: those pushes are
make_paper_push.py's own), pushed at 50 mm/s from the surface to burial by make_paper_push.py
--cone-scale, which stores each push in paper_push/results.json and keeps it whole under
paper_scale/ (the index the report's beta(R/d) chart is drawn from). The bed scales with the
cone: 300 mm x s wide (box / 2R = 3.5, as at the paper's scale) in max(1, round(4 s)) tiles per
side, and 80 mm x s deep but never less than 40 mm, so that the floor stays at least 18 mm
(9 grains) below the apex of the zone beta_pred predicts at burial (1.57 R below the rim), where
s = R / 42.9 mm. Both cones share a bed per R/d and seed (the bed cache). A push already in
results.json (its key and every mode of --modes) is kept and not run again, unless --again:
a second seed adds to the first. Each push's cost is estimated from its bed's volume and burial
depth at the median cost per particle-step of the awake pushes results.json already holds for
these cones made smaller (9.4e-8 s, the paper-scale push on 2 cores, where it holds none);
--dry-run prints the commands with each push's estimated grains, steps and minutes without
running them.
"""

import argparse
import json
import pathlib
import statistics
import subprocess
import sys

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent
sys.path.insert(0, str(HERE))
import make_paper_push  # noqa: E402  (the folder of this script)
PAPER_R_MM = 42.9       # cone45-75 at their own size
MEAN_D_MM = 2.0         # Type B: 1.7 / 2.0 / 2.3 mm at 1 : 2 : 1
S_PER_PARTICLE_STEP = 9.4e-8  # the paper-scale awake push on 2 cores (paper_push/results.json)
RESULTS = HERE / "paper_push" / "results.json"


def bed_of(r_over_d):
    """(scale s, width mm, height mm, tiles) of the bed for R/d."""
    s = r_over_d * MEAN_D_MM / PAPER_R_MM
    return s, round(300.0 * s, 1), round(max(40.0, 80.0 * s), 1), max(1, round(4 * s))


def push_key(cone, seed, r_over_d):
    """The key make_paper_push.py stores the push under in results.json."""
    s, width, height, tiles = bed_of(r_over_d)
    return make_paper_push.entry_base(cone, seed, width, height, tiles,
                                      cone_scale=float(f"{s:.4f}"))


def stored_cost(results):
    """Median s per particle-step of the stored awake pushes of cones made smaller, or None."""
    costs = [e["pushes"]["awake"]["push_s_per_particle_step"] for k, e in results.items()
             if "_cone" in k and "push_s_per_particle_step" in e.get("pushes", {}).get("awake", {})]
    return statistics.median(costs) if costs else None


def estimate(cone, r_over_d, s_per_particle_step=S_PER_PARTICLE_STEP):
    """(grains, steps, minutes) of one awake push (make_paper_push.push_size)."""
    s, width, height, _ = bed_of(r_over_d)
    grains, steps = make_paper_push.push_size(cone, width, height, cone_scale=s)
    return grains, steps, grains * steps * s_per_particle_step / 60.0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=str(ROOT / "build"))
    ap.add_argument("--cones", default="cone60,cone75")
    ap.add_argument("--r-over-d", default="7,10,14.3")
    ap.add_argument("--seeds", default="1", help="comma-separated bed seeds")
    ap.add_argument("--modes", default="awake")
    ap.add_argument("--again", action="store_true", help="run stored pushes again")
    ap.add_argument("--dry-run", action="store_true")
    a = ap.parse_args()
    results = json.loads(RESULTS.read_text()) if RESULTS.exists() else {}
    cost = stored_cost(results) or S_PER_PARTICLE_STEP
    print(f"# cost: {cost:.3g} s per particle-step", flush=True)
    for r_over_d in (float(x) for x in a.r_over_d.split(",")):
        s, width, height, tiles = bed_of(r_over_d)
        for seed in (int(x) for x in a.seeds.split(",")):
            for cone in a.cones.split(","):
                stored = results.get(push_key(cone, seed, r_over_d), {}).get("pushes", {})
                if not a.again and all(m in stored for m in a.modes.split(",")):
                    print(f"# {cone}, R/d = {r_over_d:g}, seed {seed}: stored, kept", flush=True)
                    continue
                grains, steps, minutes = estimate(cone, r_over_d, cost)
                cmd = [sys.executable, str(HERE / "make_paper_push.py"), "--build", a.build,
                       "--cone", cone, "--cone-scale", f"{s:.4f}", "--seed", str(seed),
                       "--width", f"{width:g}", "--height", f"{height:g}", "--tiles", str(tiles),
                       "--modes", a.modes]
                print(f"# {cone}, R/d = {r_over_d:g}: about {grains:.3g} grains, {steps:.3g} "
                      f"steps, {minutes:.0f} min awake", flush=True)
                print("+", " ".join(cmd), flush=True)
                if not a.dry_run:
                    subprocess.run(cmd, check=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
