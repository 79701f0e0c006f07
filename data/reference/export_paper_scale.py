#!/usr/bin/env python3
"""What data/reference/paper_scale/ keeps of one analysed run (no raw frames).

    /usr/bin/python3 data/reference/export_paper_scale.py RUN_FOLDER NAME [--command TEXT]

RUN_FOLDER holds a study run's run.h5 and summary.json (`conepen analyze` has written the
/analysis group); NAME is the folder written under data/reference/paper_scale/. Written there:

  summary.json   the run's summary keys, plus r_over_d, the log-log slope on z_p + z0 where the
                 summary has it, particle-steps, and the command that regenerates the run
  force.json     z_p [m] and F_z [N] of every force sample, and the 1 mm bin means
  maps.json      the axisymmetric (r, z') window average: v_r, v_z [m/s] on the analysis grid,
                 the coarse-grained v_r, v_z and the shear-strain rate [1/s] the field zones
                 were found on (null: empty cell), with the grid's origin, spacing and shape
  zone.json      the zone's boundary points (r, z') [m]: the grains' zone at each eps and the
                 field's half-jump and shear-ridge boundaries, with their beta and interval
"""

import argparse
import json
import math
import pathlib

import h5py
import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
BIN_W = 1e-3


def finite_or_none(values):
    return [None if not math.isfinite(float(v)) else float(v) for v in np.ravel(values)]


def deg(rad):
    return None if rad is None or not math.isfinite(float(rad)) else math.degrees(float(rad))


def force_bins(z, fz, width=BIN_W):
    """Mean F_z [N] in bins of z_p [m] of the given width, from 0 to the deepest sample."""
    edges = np.arange(0.0, float(np.max(z)) + 1e-12, width)
    return [float(fz[(z > lo) & (z <= hi)].mean()) for lo, hi in zip(edges[:-1], edges[1:])]


def boundary(group):
    rz = group["boundary"][()] if "boundary" in group else np.zeros((0, 2))
    return np.asarray(rz).reshape(-1, 2).tolist()


def export(folder, name, command=None, target_root=HERE / "paper_scale"):
    folder = pathlib.Path(folder)
    summary = json.loads((folder / "summary.json").read_text())
    target = pathlib.Path(target_root) / name
    target.mkdir(parents=True, exist_ok=True)
    with h5py.File(folder / "run.h5", "r") as h:
        z = h["series/tip_depth"][:]
        fz = h["series/force_z"][:]
        d_mean = float(h["bed/mean_diameter"][()])
        a = h["analysis"]
        axi = a["grids/axisymmetric"]
        nu, nz = (int(x) for x in axi["shape"][()])
        grid = {"origin_m": finite_or_none(axi["origin"][()]),
                "spacing_m": float(axi["spacing"][()]), "shape": [nu, nz],
                "layout": "value index j * nu + i; cell (i, j) centre at origin + (i, j) "
                          "spacing; u = r, z' = z - tip_z of the window's last frame"}
        maps = {"grid": grid, "v_r": finite_or_none(axi["v_u"][()]),
                "v_z": finite_or_none(axi["v_z"][()]), "units": "m/s; shear_rate 1/s"}
        zones = {"by_eps": {}}
        for key in sorted(a["by_eps"]):
            g = a["by_eps"][key]
            zones["by_eps"][key] = {
                "eps": float(g["eps"][()]), "beta_meas_deg": deg(g["beta_meas"][()]),
                "beta_ci_deg": [deg(x) for x in g["beta_ci"][()]],
                "boundary_rz_m": boundary(g)}
        if "rigid_zone" in a:
            rz = a["rigid_zone"]
            maps["coarse_grained_shear_rate"] = finite_or_none(rz["shear_rate"][()])
            zones["slip"] = float(rz["slip"][()])
            for key in ("half_jump", "shear_ridge"):
                g = rz[key]
                zones[key] = {"beta_meas_deg": deg(g["beta_meas"][()]),
                              "beta_ci_deg": [deg(x) for x in g["beta_ci"][()]],
                              "zone": bool(g["zone"][()]),
                              "status": g.attrs["status"].decode()
                              if isinstance(g.attrs["status"], bytes) else str(g.attrs["status"]),
                              "boundary_rz_m": boundary(g)}
    force = {"tip_depth_m": finite_or_none(z), "force_z_N": finite_or_none(fz),
             "bin_width_m": BIN_W, "force_z_bins_N": force_bins(z, fz)}
    radius = summary.get("R_m")
    out = dict(summary)
    out["r_over_d"] = radius / d_mean if radius else None
    out["particle_steps"] = (summary["n_particles"] * summary["n_steps"]
                             if summary.get("n_steps") else None)
    if command:
        out["command"] = command
    for file_name, data in (("summary.json", out), ("force.json", force), ("maps.json", maps),
                            ("zone.json", zones)):
        (target / file_name).write_text(json.dumps(data, indent=None if file_name != "summary.json"
                                                   else 1) + "\n")
    return target


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("folder")
    ap.add_argument("name")
    ap.add_argument("--command", default=None)
    a = ap.parse_args()
    print(f"wrote {export(a.folder, a.name, a.command)}")


if __name__ == "__main__":
    main()
