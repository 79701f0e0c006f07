#!/usr/bin/env python3
"""Tiled beds against beds poured whole: data/reference/tiling/results.json.

    /usr/bin/python3 data/reference/make_tiling.py [--build build] [--work out/tiling]
        [--seeds 2] [--threads 2]

Prepares the same bed (Type B grains scaled 2x, 120 x 120 x 40 mm, about 10 000 grains) poured
whole and poured in 2 x 2 tiles of 60 mm (15 mean diameters) then copied (bed.preparation.tiles,
src/dem/bed_tiling.hpp), with --seeds seeds each, and pushes the 60 deg cone (R = 15 mm) into
each to 2 mm past burial. Stores per bed the grain count, psi_bulk, z_s, the packing fraction
psi(z) in slabs one mean diameter thick (the frame at z_p = 0.1 mm, the whole box), F_z in 1 mm
bins of z_p and the wall times; and the tiled beds' mean offsets from the poured beds' mean
beside the scatter between the poured beds (their standard deviation). About 10 minutes on
2 cores; run it alone on the machine.
"""

import argparse
import json
import pathlib
import subprocess
import sys
import time

import h5py
import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parent.parent
BIN_LO, BIN_HI, BIN_W = 1e-3, 10e-3, 1e-3


def scene_text(seed, tiles):
    tiles_line = f"tiles = [{tiles}, {tiles}]\n" if tiles > 1 else ""
    return f"""name = "tiling_s{seed}_t{tiles}"
description = "tiled against poured: Type B x2, 120 x 120 x 40 mm, {tiles} x {tiles} tiles"
[material]
from = "{ROOT}/data/materials/B.toml"
[bed]
width = "120 mm"
height = "40 mm"
grain_scale = 2.0
[bed.preparation]
{tiles_line}[intruder]
from = "{ROOT}/data/cones/cone60.toml"
radius = "15 mm"
margin = "2 mm"
[numerics]
seed = {seed}
force_every = 20
[outputs]
frame_depths = ["0.1 mm"]
"""


def run(cmd):
    print("+", " ".join(str(c) for c in cmd), flush=True)
    t0 = time.monotonic()
    out = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if out.returncode != 0:
        sys.stdout.write(out.stdout)
        sys.exit(f"{cmd[0]} exited {out.returncode}")
    return time.monotonic() - t0


def psi_profile(h, d_mean, lx, ly):
    """Packing fraction in slabs of one mean diameter from the first frame, exact sphere caps."""
    f = h["frames"][sorted(h["frames"].keys())[0]]
    z = f["position"][:, 2]
    r = f["radius"][:]
    top = float((z + r).max())
    edges = np.arange(0.0, top + d_mean, d_mean)
    out = []
    for a, b in zip(edges[:-1], edges[1:]):
        lo = np.clip(a - z, -r, r)
        hi = np.clip(b - z, -r, r)
        # Volume of a sphere between heights lo and hi from its centre.
        vol = np.pi * (r * r * (hi - lo) - (hi ** 3 - lo ** 3) / 3.0)
        psi = float(vol.sum() / (lx * ly * d_mean))
        out.append({"z_lo_m": float(a), "z_hi_m": float(b), "psi": psi})
    return out


def binned_force(h):
    z, fz = h["series/tip_depth"][:], h["series/force_z"][:]
    edges = np.arange(BIN_LO, BIN_HI + 0.5 * BIN_W, BIN_W)
    return [float(fz[(z > a) & (z <= b)].mean()) for a, b in zip(edges[:-1], edges[1:])]


def one_bed(conepen, work, seed, tiles, threads):
    name = f"s{seed}_t{tiles}"
    scene = work / f"{name}.toml"
    scene.write_text(scene_text(seed, tiles))
    out = work / f"{name}.h5"
    wall = run([conepen, "--threads", str(threads), "--quiet", "simulate", scene, "-o", out])
    with h5py.File(out, "r") as h:
        bed = {k: float(h["bed"][k][()]) for k in ("grains", "psi_bulk", "surface_z",
                                                  "mean_diameter", "preparation_time",
                                                  "relaxation_time")}
        lx = 0.12  # the box of scene_text
        bed.update(seed=seed, tiles=tiles, wall_s=wall,
                   psi_profile=psi_profile(h, bed["mean_diameter"], lx, lx),
                   force_z_bins_N=binned_force(h))
    return bed


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default=str(ROOT / "build"))
    ap.add_argument("--work", default=str(ROOT / "out" / "tiling"))
    ap.add_argument("--seeds", type=int, default=2)
    ap.add_argument("--threads", type=int, default=2)
    a = ap.parse_args()
    conepen = pathlib.Path(a.build) / "conepen"
    work = pathlib.Path(a.work)
    work.mkdir(parents=True, exist_ok=True)
    beds = [one_bed(conepen, work, s, t, a.threads)
            for t in (1, 2) for s in range(1, a.seeds + 1)]
    poured = [b for b in beds if b["tiles"] == 1]
    tiled = [b for b in beds if b["tiles"] > 1]

    def compare(key, scale=1.0):
        p = np.array([b[key] for b in poured]) * scale
        t = np.array([b[key] for b in tiled]) * scale
        return {"poured_mean": float(p.mean()), "poured_sd": float(p.std(ddof=1)),
                "tiled_mean": float(t.mean()), "tiled_sd": float(t.std(ddof=1)),
                "offset": float(t.mean() - p.mean())}

    fp = np.array([b["force_z_bins_N"] for b in poured])
    ft = np.array([b["force_z_bins_N"] for b in tiled])
    force = {"bins_mm": [[BIN_LO * 1e3 + k, BIN_LO * 1e3 + k + 1] for k in range(fp.shape[1])],
             "poured_mean_N": fp.mean(0).tolist(), "poured_sd_N": fp.std(0, ddof=1).tolist(),
             "tiled_mean_N": ft.mean(0).tolist(),
             # Mean over the bins of the tiled/poured ratio of the means, and of poured/poured.
             "tiled_over_poured": float(np.mean(ft.mean(0) / fp.mean(0))),
             "poured_over_poured": float(np.mean(fp[1] / fp[0])) if len(fp) > 1 else None}
    result = {
        "command": "/usr/bin/python3 data/reference/make_tiling.py "
                   f"--seeds {a.seeds} --threads {a.threads}",
        "scene": scene_text(1, 2).replace(str(ROOT) + "/", ""),
        "psi_bulk": compare("psi_bulk"), "surface_z_mm": compare("surface_z", 1e3),
        "grains": compare("grains"), "force_z": force,
        "wall_s": {"poured": [b["wall_s"] for b in poured], "tiled": [b["wall_s"] for b in tiled]},
        "beds": beds,
    }
    target = HERE / "tiling" / "results.json"
    target.write_text(json.dumps(result, indent=1) + "\n")
    print(json.dumps({k: result[k] for k in ("psi_bulk", "surface_z_mm", "wall_s")}, indent=1))
    print(f"wrote {target}")


if __name__ == "__main__":
    main()
