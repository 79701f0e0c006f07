#!/usr/bin/env python3
"""What data/reference/paper_scale/ keeps of one analysed run (no raw frames).

    /usr/bin/python3 data/reference/export_paper_scale.py RUN_FOLDER NAME [--command TEXT]
    /usr/bin/python3 data/reference/export_paper_scale.py --index

RUN_FOLDER holds a study run's run.h5 and summary.json (`conepen analyze` has written the
/analysis group); NAME is the folder written under data/reference/paper_scale/. Written there:

  summary.json   the run's summary keys, plus r_over_d, the grains' density, the shaft height,
                 particle-steps, the command that regenerates the run, and what the caller adds
                 (make_paper_push.py: the push's own wall time and steps)
  force.json     z_p [m] and F_z [N] of every force sample, and the 1 mm bin means
  maps.json      the axisymmetric (r, z') window average: v_r, v_z [m/s] on the analysis grid,
                 the coarse-grained v_r, v_z and the shear-strain rate [1/s] the field zones
                 were found on (null: empty cell), with the grid's origin, spacing and shape
  zone.json      the zone's boundary points (r, z') [m]: the grains' zone at each eps and the
                 field's half-jump and shear-ridge boundaries, with their beta and interval

and data/reference/paper_scale/index.json is written again from every run folder there: what
the study index (study.json's `paper_scale`) and the report show of them, one entry per run
(its model inputs, D_MALT, D_TS, the slope, beta by each definition against beta_pred, the
cost, and the force series). --index only rewrites it.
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


def export(folder, name, command=None, target_root=HERE / "paper_scale", extra=None):
    """extra: keys added to summary.json (the push's own wall time and steps, say)."""
    folder = pathlib.Path(folder)
    summary = json.loads((folder / "summary.json").read_text())
    target = pathlib.Path(target_root) / name
    target.mkdir(parents=True, exist_ok=True)
    with h5py.File(folder / "run.h5", "r") as h:
        z = h["series/tip_depth"][:]
        fz = h["series/force_z"][:]
        d_mean = float(h["bed/mean_diameter"][()])
        density = float(h["scene/material/density"][()])
        shaft = float(h["scene/intruder/shaft_height"][()]) \
            if "scene/intruder/shaft_height" in h else 0.0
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
    out["grain_density_kg_m3"] = density
    out["shaft_height_m"] = shaft
    out["r_over_d"] = radius / d_mean if radius else None
    out["particle_steps"] = (summary["n_particles"] * summary["n_steps"]
                             if summary.get("n_steps") else None)
    if command:
        out["command"] = command
    out.update(extra or {})
    for file_name, data in (("summary.json", out), ("force.json", force), ("maps.json", maps),
                            ("zone.json", zones)):
        (target / file_name).write_text(json.dumps(data, indent=None if file_name != "summary.json"
                                                   else 1) + "\n")
    write_index(target_root)
    return target


INDEX_KEYS = ("material", "cone", "theta_deg", "R_m", "shaft_height_m", "r_over_d",
              "box_width_m", "n_particles", "asleep_share", "grain_density_kg_m3", "psi_bulk",
              "phi_paper_deg", "K_phi", "K_phi_label", "f_theta", "D_MALT", "D_MALT_se", "D_TS",
              "loglog_slope", "loglog_slope_se", "beta_pred_deg", "zone_slip", "wall_s",
              "push_wall_s", "push_steps", "cone_scale", "command")


def beta_entry(deg_value, ci, status, zone):
    """One definition's beta_meas; zone: whether its fitted flank bounds a zone (null: unknown)."""
    return {"deg": deg_value, "ci_deg": ci, "status": status,
            "zone": None if zone is None else bool(zone)}


def write_index(root=HERE / "paper_scale"):
    """index.json from every run folder under root: what study.json's paper_scale holds."""
    root = pathlib.Path(root)
    runs = []
    for folder in sorted(p for p in root.iterdir() if (p / "summary.json").exists()):
        summary = json.loads((folder / "summary.json").read_text())
        force = json.loads((folder / "force.json").read_text())
        entry = {"name": folder.name, "folder": f"data/reference/paper_scale/{folder.name}"}
        entry.update({k: summary.get(k) for k in INDEX_KEYS})
        if entry["cone_scale"] is None:  # exported before the key existed: the cone's own size
            entry["cone_scale"] = 1.0
        entry["analysed_tip_depth_m"] = (summary.get("analysis_window") or {}).get("tip_depth_m")
        entry["beta"] = {
            f"eps_{summary.get('eps', 0.1):g}": beta_entry(
                summary.get("beta_meas_deg"), summary.get("beta_ci_deg"),
                summary.get("beta_fit_status"), summary.get("sz_found")),
            "half_jump": beta_entry(summary.get("beta_half_jump_deg"),
                                    summary.get("beta_half_jump_ci_deg"),
                                    summary.get("beta_half_jump_status"),
                                    summary.get("zone_half_jump")),
            "shear_ridge": beta_entry(summary.get("beta_ridge_deg"),
                                      summary.get("beta_ridge_ci_deg"),
                                      summary.get("beta_ridge_status"),
                                      summary.get("zone_ridge"))}
        entry["force"] = {"tip_depth_m": force["tip_depth_m"], "force_z_N": force["force_z_N"]}
        runs.append(entry)
    index = {"command": "/usr/bin/python3 data/reference/export_paper_scale.py --index",
             "units": {"theta_deg": "deg", "R_m": "m", "shaft_height_m": "m", "box_width_m": "m",
                       "grain_density_kg_m3": "kg/m^3", "wall_s": "s", "tip_depth_m": "m",
                       "push_wall_s": "s", "force_z_N": "N", "analysed_tip_depth_m": "m"},
             "runs": runs}
    (root / "index.json").write_text(json.dumps(index, indent=None) + "\n")
    return root / "index.json"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("folder", nargs="?")
    ap.add_argument("name", nargs="?")
    ap.add_argument("--command", default=None)
    ap.add_argument("--index", action="store_true", help="only write index.json again")
    a = ap.parse_args()
    if a.index:
        print(f"wrote {write_index()}")
    elif a.folder and a.name:
        print(f"wrote {export(a.folder, a.name, a.command)}")
    else:
        ap.error("RUN_FOLDER NAME, or --index")


if __name__ == "__main__":
    main()
