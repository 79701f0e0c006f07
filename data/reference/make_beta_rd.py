#!/usr/bin/env python3
"""beta_meas against R/d in Table 1's grains: the 60 and 75 deg cones made smaller.

    /usr/bin/python3 data/reference/make_beta_rd.py [--build build] [--cones cone60,cone75]
        [--r-over-d 7,10,14.3] [--seeds 1] [--modes awake] [--dry-run]

Type B exactly as Table 1 (d = 2.0 mm mean), each cone of --cones scaled to R = (R/d) d for
each R/d of --r-over-d (the paper's 42.9 mm is R/d = 21.45: those pushes are
make_paper_push.py's own), pushed at 50 mm/s from the surface to burial by make_paper_push.py
--cone-scale, which stores each push in paper_push/results.json and keeps it whole under
paper_scale/ (the index the report's beta(R/d) chart is drawn from). The bed scales with the
cone: 300 mm x s wide (box / 2R = 3.5, as at the paper's scale) in max(1, round(4 s)) tiles per
side, and 80 mm x s deep but never less than 40 mm, so that the floor stays at least 18 mm
(9 grains) below the apex of the zone beta_pred predicts at burial (1.57 R below the rim), where
s = R / 42.9 mm. Both cones share a bed per R/d and seed (the bed cache). Each push's cost is
estimated from its bed's volume and burial depth at the paper-scale push's 9.4e-8 s per
particle-step (awake, 2 cores): about 90 minutes for the six pushes of one seed, two thirds of
them the R/d = 14.3 pair, plus the beds; --dry-run prints the commands with each push's
estimated grains, steps and minutes without running them.
"""

import argparse
import math
import pathlib
import subprocess
import sys

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent
PAPER_R_MM = 42.9       # cone45-75 at their own size
MEAN_D_MM = 2.0         # Type B: 1.7 / 2.0 / 2.3 mm at 1 : 2 : 1
PSI = 0.60              # bulk packing of the beds
DT_S, SPEED = 4.0e-6, 0.05
S_PER_PARTICLE_STEP = 9.4e-8  # the paper-scale awake push on 2 cores (paper_push/results.json)


def bed_of(r_over_d):
    """(scale s, width mm, height mm, tiles) of the bed for R/d."""
    s = r_over_d * MEAN_D_MM / PAPER_R_MM
    return s, round(300.0 * s, 1), round(max(40.0, 80.0 * s), 1), max(1, round(4 * s))


def estimate(cone, r_over_d):
    """(grains, steps, minutes) of one awake push, from the bed's volume and the burial depth."""
    s, width, height, _ = bed_of(r_over_d)
    grains = width * width * height * PSI / (math.pi / 6.0 * MEAN_D_MM ** 3 * 1.05)
    theta = math.radians(float(cone.removeprefix("cone")))
    burial_mm = s * PAPER_R_MM / math.tan(theta)
    steps = (burial_mm + 2.0) * 1e-3 / (SPEED * DT_S)  # 2 mm of approach
    return grains, steps, grains * steps * S_PER_PARTICLE_STEP / 60.0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=str(ROOT / "build"))
    ap.add_argument("--cones", default="cone60,cone75")
    ap.add_argument("--r-over-d", default="7,10,14.3")
    ap.add_argument("--seeds", type=int, default=1)
    ap.add_argument("--modes", default="awake")
    ap.add_argument("--dry-run", action="store_true")
    a = ap.parse_args()
    for r_over_d in (float(x) for x in a.r_over_d.split(",")):
        s, width, height, tiles = bed_of(r_over_d)
        for seed in range(1, a.seeds + 1):
            for cone in a.cones.split(","):
                grains, steps, minutes = estimate(cone, r_over_d)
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
