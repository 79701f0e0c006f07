#!/usr/bin/env python3
"""Angle of repose of Types B and C poured by both engines: data/reference/equivalence/piles.json.

    python3 data/reference/make_pile_equivalence.py [--build build] [--grains 4000] [--seeds 3]
        [--materials B C] [--work out/pile_equivalence] [--out FILE] [--reuse]

Issue 29: the same pour (conepen's protocol, dem/sandpile.hpp) of each material at each seed
with [contact] rolling = "epsd3", tangential = "liggghts" -- LIGGGHTS 3.8's own law -- by
`conepen simulate` and by the Debian `liggghts` on one rank through `conepen export-liggghts`,
`run.sh` and `conepen import-liggghts`; and by conepen with its own law (rolling = "jiang",
tangential = "history") on the same protocol. Every pile's phi is fitted by the same code
(analysis/repose_fit.hpp) and read with `conepen info --json`. Grains are 2.5x the paper's (as
data/scenes/sandpile_*.toml), poured at 8 grains per sqrt(d/g).

piles.json holds per engine, material and seed phi [deg] with its fit SE and the wall time; per
engine and material the mean, the standard error of the mean over seeds (sd / sqrt(n), null
for one seed); the difference conepen - LIGGGHTS (epsd3) with SE = sqrt(SE_c^2 + SE_L^2); and
the command that regenerates it. With the defaults (4000 grains, 3 seeds) it takes hours on
one core: LIGGGHTS pours about 2.5x slower than conepen here. Check it on a tiny pour with
`--grains 300 --seeds 1 --out out/pile_equivalence/piles.json`; such results do not belong in
data/reference.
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

LAWS = {
    "conepen_epsd3": ("epsd3", "liggghts"),
    "liggghts_epsd3": ("epsd3", "liggghts"),
    "conepen_jiang": ("jiang", "history"),
}


def scene_text(material, grains, seed, rolling, tangential):
    return (f'name = "pile_{material}_{rolling}_s{seed}"\nkind = "sandpile"\n'
            f'[material]\nfrom = "{ROOT / "data" / "materials" / (material + ".toml")}"\n'
            f"[bed]\ngrain_scale = 2.5\n[sandpile]\ngrains = {grains}\npour_rate = 8\n"
            f'[contact]\nrolling = "{rolling}"\ntangential = "{tangential}"\n'
            f"[numerics]\ndt_rayleigh = 0.55\nseed = {seed}\n")


def run(cmd, **kw):
    print("+", " ".join(shlex.quote(str(c)) for c in cmd), flush=True)
    subprocess.run([str(c) for c in cmd], check=True, **kw)


def pile_of(conepen, run_file):
    out = subprocess.run([conepen, "info", "--json", str(run_file)], capture_output=True,
                         text=True, check=True).stdout
    s = json.loads(out)["sandpile"]
    return {"phi_deg": s["phi_measured_deg"], "se_deg": s["phi_measured_se_deg"],
            "fit_status": s["fit_status"], "settled": s["settled"],
            "grains": s["n_poured"]}


def pour(engine, conepen, work, material, grains, seed, reuse):
    rolling, tangential = LAWS[engine]
    d = work / engine / f"{material}_s{seed}"
    d.mkdir(parents=True, exist_ok=True)
    scene = d / "pile.toml"
    scene.write_text(scene_text(material, grains, seed, rolling, tangential))
    pile = d / "pile.h5"
    t0 = time.monotonic()
    if not (reuse and pile.exists()):
        if engine.startswith("liggghts"):
            deck = d / "deck"
            run([conepen, "export-liggghts", scene, "-o", deck, "--overwrite"])
            run([deck / "run.sh", "1"])
            run([conepen, "import-liggghts", deck, "-o", pile])
        else:
            run([conepen, "--threads", "1", "-q", "simulate", scene, "-o", pile])
    row = {"engine": engine, "material": material, "seed": seed, "rolling": rolling,
           "tangential": tangential, **pile_of(conepen, pile),
           "wall_s": round(time.monotonic() - t0, 1)}
    print(json.dumps(row), flush=True)
    return row


def mean_se(values):
    v = [x for x in values if x is not None and math.isfinite(x)]
    if not v:
        return None, None
    m = sum(v) / len(v)
    if len(v) < 2:
        return m, None
    sd = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1))
    return m, sd / math.sqrt(len(v))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=str(ROOT / "build"))
    ap.add_argument("--grains", type=int, default=4000)
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--materials", nargs="+", default=["B", "C"])
    ap.add_argument("--work", default=str(ROOT / "out" / "pile_equivalence"))
    ap.add_argument("--out", default=str(HERE / "equivalence" / "piles.json"))
    ap.add_argument("--reuse", action="store_true", help="keep pile files already in --work")
    a = ap.parse_args()
    if a.grains < 1 or a.seeds < 1:
        sys.exit("make_pile_equivalence.py: --grains and --seeds must be >= 1")
    conepen = str(pathlib.Path(a.build) / "conepen")
    work = pathlib.Path(a.work)
    rows = [pour(e, conepen, work, m, a.grains, s, a.reuse)
            for m in a.materials for s in range(1, a.seeds + 1) for e in LAWS]

    summary = {}
    for m in a.materials:
        per = {}
        for e in LAWS:
            mean, se = mean_se([r["phi_deg"] for r in rows
                                if r["engine"] == e and r["material"] == m])
            per[e] = {"phi_mean_deg": mean, "phi_se_deg": se,
                      "seeds": sum(1 for r in rows if r["engine"] == e and r["material"] == m)}
        c, l = per["conepen_epsd3"], per["liggghts_epsd3"]
        diff = (c["phi_mean_deg"] - l["phi_mean_deg"]
                if c["phi_mean_deg"] is not None and l["phi_mean_deg"] is not None else None)
        se = (math.hypot(c["phi_se_deg"], l["phi_se_deg"])
              if c["phi_se_deg"] is not None and l["phi_se_deg"] is not None else None)
        per["difference_conepen_minus_liggghts_epsd3"] = {"phi_deg": diff, "se_deg": se}
        summary[m] = per

    argv = ["python3", "data/reference/make_pile_equivalence.py"]
    if a.grains != 4000:
        argv += ["--grains", str(a.grains)]
    if a.seeds != 3:
        argv += ["--seeds", str(a.seeds)]
    if a.materials != ["B", "C"]:
        argv += ["--materials", *a.materials]
    if pathlib.Path(a.out).resolve() != (HERE / "equivalence" / "piles.json").resolve():
        argv += ["--out", a.out]
    out = pathlib.Path(a.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    doc = {"command": " ".join(shlex.quote(x) for x in argv),
           "protocol": {"grains": a.grains, "grain_scale": 2.5, "pour_rate_per_sqrt_d_g": 8,
                        "dt_rayleigh": 0.55, "seeds": list(range(1, a.seeds + 1)),
                        "laws": {e: {"rolling": r, "tangential": t}
                                 for e, (r, t) in LAWS.items()}},
           "piles": rows, "summary": summary}
    tmp = out.with_suffix(".json.partial")
    tmp.write_text(json.dumps(doc, indent=2) + "\n")
    tmp.replace(out)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
