#!/usr/bin/env python3
"""conepen against LIGGGHTS 3.8 on one bed: data/reference/equivalence/results.json.

    /usr/bin/python3 data/reference/make_equivalence.py [--build build]
        [--work out/equivalence] [--positions 16] [--jobs 2] [--reuse]

1. LIGGGHTS prepares the bed of data/reference/equivalence/bed_scene.toml (`conepen
   export-liggghts`, the deck's run.sh on one rank): about 2500 Type C grains scaled twice in
   a 60 x 60 mm periodic box.
2. The cone of push_scene.toml (45 deg, R = 12 mm, from 4 mm above z_s at 50 mm/s to 1 mm past
   burial) is pushed into
   that bed at POSITIONS places on a square grid over the periodic box, by both engines from
   the same grains. A LIGGGHTS mesh cannot cross a periodic side, so the cone stays on the box
   centre and the bed is shifted instead: the grains of the dump moved by (W/2 - x, D/2 - y)
   and wrapped into the cell (one dump per place, read by both engines). `conepen simulate`
   takes it as [bed] grains, and the deck that
   `conepen export-liggghts` writes for the same scene (it creates the dump's grains and puts
   the tip above conepen's z_s of them), read back by `conepen import-liggghts`. Both run
   [contact] tangential = "liggghts" with rolling = "none" and with rolling = "epsd3": the same
   laws in both codes (tests/scenario/liggghts_few_grain_test.cpp shows them equal to round-off
   on a few grains).
3. conepen alone pushes the same positions with its own laws, rolling = "jiang" and
   tangential = "history" (the paper's Eq. 4, the default), and with epsd3 and its own
   tangential integration: what the rolling law and the tangential integration do to F_z.

F_z is averaged per push in 1 mm bins of z_p from 1 mm to the final depth (13 mm); per bin the
mean over the pushes and its standard error. For each comparison, mean_bias is the mean over
the bins of (mean of A / mean of B) - 1, and mean_bias_se its standard error by a paired
bootstrap over the positions (the same positions drawn for both, 4000 draws, fixed seed).
The pushes diverge from round-off on (granular packings are chaotic): the band is the
pushes' own scatter, not round-off. About 15 minutes on 2 cores with --jobs 2.
"""

import argparse
import concurrent.futures as futures
import json
import pathlib
import random
import shutil
import subprocess
import sys

import h5py
import numpy as np

HERE = pathlib.Path(__file__).resolve().parent / "equivalence"
ROOT = HERE.parent.parent.parent

BIN_LO, BIN_HI, BIN_W = 1e-3, 13e-3, 1e-3  # [m]
BOOTSTRAP = 4000

# (engine, rolling, tangential): the pushes of each position.
PAIRED = [("none", "liggghts"), ("epsd3", "liggghts")]
CONEPEN_ONLY = [("jiang", "history"), ("epsd3", "history")]


def run(cmd, **kw):
    subprocess.run([str(c) for c in cmd], check=True, stdout=subprocess.DEVNULL, **kw)


def scene_text(bed_dump, rolling, tangential):
    t = (HERE / "push_scene.toml").read_text()
    t = t.replace("grain_scale = 2.0\n", f'grain_scale = 2.0\ngrains = "{bed_dump}"\n')
    t = t.replace("[numerics]", f'[contact]\nrolling = "{rolling}"\ntangential = "{tangential}"'
                  "\n\n[numerics]")
    return t


def shifted_dump(source, target, dx, dy):
    """The dump `source` with every grain moved by (dx, dy) and wrapped into its cell."""
    lines = source.read_text().splitlines()
    lo_x, hi_x = map(float, lines[5].split()[:2])
    lo_y, hi_y = map(float, lines[6].split()[:2])
    columns = lines[8].split()[2:]
    ix, iy = columns.index("x"), columns.index("y")
    out = lines[:9]
    for line in lines[9:]:
        v = line.split()
        x = lo_x + (float(v[ix]) + dx - lo_x) % (hi_x - lo_x)
        y = lo_y + (float(v[iy]) + dy - lo_y) % (hi_y - lo_y)
        v[ix], v[iy] = f"{x:.17g}", f"{y:.17g}"
        out.append(" ".join(v))
    target.write_text("\n".join(out) + "\n")


def series(run_file):
    with h5py.File(run_file, "r") as h:
        return h["series/tip_depth"][:], h["series/force_z"][:]


def binned(run_file):
    z, f = series(run_file)
    if f[0] != 0.0:
        raise SystemExit(f"{run_file}: the cone touches the bed at the start (F_z = {f[0]:g} N)")
    edges = np.arange(BIN_LO, BIN_HI + 0.5 * BIN_W, BIN_W)
    out = []
    for a, b in zip(edges[:-1], edges[1:]):
        sel = (z > a) & (z <= b)
        if not sel.any():
            raise SystemExit(f"{run_file}: no force sample with "
                             f"{a * 1e3:g} < z_p <= {b * 1e3:g} mm")
        out.append(float(f[sel].mean()))
    return out


def push_job(conepen, work, bed_dump, k, rolling, tangential, liggghts, reuse):
    d = work / f"p{k:02d}_{rolling}_{tangential}"
    d.mkdir(parents=True, exist_ok=True)
    scene = d / "scene.toml"
    scene.write_text(scene_text(bed_dump, rolling, tangential))
    own = d / "conepen.h5"
    if not (reuse and own.exists()):
        own.unlink(missing_ok=True)
        run([conepen, "--threads", "1", "--quiet", "simulate", scene, "-o", own])
    out = {"conepen": binned(own)}
    if liggghts:
        lig = d / "liggghts.h5"
        if not (reuse and lig.exists()):
            deck = d / "deck"
            run([conepen, "export-liggghts", scene, "-o", deck, "--ranks", "1", "--overwrite"])
            run([deck / "run.sh", "1"])
            lig.unlink(missing_ok=True)
            run([conepen, "import-liggghts", deck, "-o", lig])
            shutil.rmtree(deck / "frames")
        out["liggghts"] = binned(lig)
    return (k, rolling, tangential), out


def bias(a, b, rng):
    """mean over bins of mean(a)/mean(b) - 1 and its paired bootstrap SE; a, b: pushes x bins."""
    a, b = np.asarray(a), np.asarray(b)
    value = float(np.mean(a.mean(axis=0) / b.mean(axis=0)) - 1)
    n = a.shape[0]
    draws = []
    for _ in range(BOOTSTRAP):
        idx = [rng.randrange(n) for _ in range(n)]
        draws.append(np.mean(a[idx].mean(axis=0) / b[idx].mean(axis=0)) - 1)
    return value, float(np.std(draws, ddof=1))


def stats(pushes):
    p = np.asarray(pushes)
    return ([float(v) for v in p.mean(axis=0)],
            [float(v) for v in p.std(axis=0, ddof=1) / np.sqrt(p.shape[0])])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=str(ROOT / "build"))
    ap.add_argument("--work", default=str(ROOT / "out" / "equivalence"))
    ap.add_argument("--positions", type=int, default=16, help="a square number, >= 9")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--reuse", action="store_true", help="keep run files already in --work")
    a = ap.parse_args()
    side = round(a.positions ** 0.5)
    if side * side != a.positions or side < 3:
        raise SystemExit("--positions must be a square number of at least 9")
    conepen = pathlib.Path(a.build).resolve() / "conepen"
    work = pathlib.Path(a.work).resolve()
    work.mkdir(parents=True, exist_ok=True)

    bed_dump = work / "bed.txt"
    if not (a.reuse and bed_dump.exists()):
        deck = work / "bed_deck"
        run([conepen, "export-liggghts", HERE / "bed_scene.toml", "-o", deck, "--ranks", "1",
             "--overwrite"])
        run([deck / "run.sh", "1"])
        shutil.copyfile(deck / "frames" / "bed.txt", bed_dump)
    width = 0.06  # push_scene.toml's box [m]
    axes = [((i + 0.5) * width / side, (j + 0.5) * width / side)
            for i in range(side) for j in range(side)]
    dumps = []
    for k, (x, y) in enumerate(axes):
        dumps.append(work / f"bed_p{k:02d}.txt")
        shifted_dump(bed_dump, dumps[-1], 0.5 * width - x, 0.5 * width - y)

    jobs = []
    with futures.ThreadPoolExecutor(a.jobs) as pool:
        for k in range(len(axes)):
            for rolling, tangential in PAIRED:
                jobs.append(pool.submit(push_job, conepen, work, dumps[k], k, rolling,
                                        tangential, True, a.reuse))
            for rolling, tangential in CONEPEN_ONLY:
                jobs.append(pool.submit(push_job, conepen, work, dumps[k], k, rolling,
                                        tangential, False, a.reuse))
        done = {}
        try:
            for j in futures.as_completed(jobs):
                key, out = j.result()
                done[key] = out
                print(f"place {key[0]:2d}, {key[1]}/{key[2]} done", file=sys.stderr, flush=True)
        except BaseException:
            for j in jobs:
                j.cancel()
            raise

    def pushes(rolling, tangential, engine):
        return [done[(k, rolling, tangential)][engine] for k in range(len(axes))]

    rng = random.Random(20261223)
    edges = np.arange(BIN_LO, BIN_HI + 0.5 * BIN_W, BIN_W)
    with h5py.File(work / "p00_none_liggghts" / "conepen.h5", "r") as h:
        grains = int(h["bed/grains"][()])
        psi = float(h["bed/psi_bulk"][()])
    res = {
        "command": "/usr/bin/python3 data/reference/make_equivalence.py "
                   f"--positions {a.positions}",
        "scene": "data/reference/equivalence/push_scene.toml",
        "bed": {"scene": "data/reference/equivalence/bed_scene.toml", "made_by": "LIGGGHTS 3.8",
                "grains": grains, "psi_bulk": psi},
        "pushes": len(axes),
        "places_m": [[x, y] for x, y in axes],
        "bins_m": [[float(lo), float(hi)] for lo, hi in zip(edges[:-1], edges[1:])],
        "models": {},
    }
    for rolling, tangential in PAIRED:
        c, l = pushes(rolling, tangential, "conepen"), pushes(rolling, tangential, "liggghts")
        b, se = bias(c, l, rng)
        cm, cse = stats(c)
        lm, lse = stats(l)
        res["models"][rolling] = {
            "tangential": tangential, "pushes": len(axes),
            "conepen": {"mean_N": cm, "se_N": cse}, "liggghts": {"mean_N": lm, "se_N": lse},
            "mean_bias": b, "mean_bias_se": se}
    # What the laws themselves do, conepen alone on the same bed and positions.
    effects = {}
    for name, (ra, ta), (rb, tb), eng_b in [
            ("jiang_vs_epsd3", ("jiang", "history"), ("epsd3", "liggghts"), "conepen"),
            ("jiang_vs_liggghts_epsd3", ("jiang", "history"), ("epsd3", "liggghts"), "liggghts"),
            ("own_vs_liggghts_tangential", ("epsd3", "history"), ("epsd3", "liggghts"),
             "conepen")]:
        A, B = pushes(ra, ta, "conepen"), pushes(rb, tb, eng_b)
        b, se = bias(A, B, rng)
        am, ase = stats(A)
        effects[name] = {"a": {"engine": "conepen", "rolling": ra, "tangential": ta,
                               "mean_N": am, "se_N": ase},
                         "b": {"engine": eng_b, "rolling": rb, "tangential": tb},
                         "mean_bias": b, "mean_bias_se": se}
    res["law_effects"] = effects
    out = HERE / "results.json"
    out.write_text(json.dumps(res, indent=1) + "\n")
    for m, v in res["models"].items():
        print(f"{m}: mean_bias {100 * v['mean_bias']:+.1f} % +- {100 * v['mean_bias_se']:.1f} %")
    for m, v in effects.items():
        print(f"{m}: {100 * v['mean_bias']:+.1f} % +- {100 * v['mean_bias_se']:.1f} %")
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
