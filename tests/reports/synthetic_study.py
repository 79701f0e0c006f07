"""A small synthetic study directory in the layout that make_report.py reads: study.json
(valid against data/schema/study.schema.json), the run summaries, PNG renders and chart-data
files (the JSON that `conepen render` writes, render/chart_data.hpp) made here. The numbers are
invented but distinctive, so a test can find each one in the report; the PNGs are small
gradients with a dark frame (or, with render_size, noisy renders of that size)."""

import copy
import json
import math
import pathlib
import random

from png_codec import write_png

SCENE_NAME = "<script>alert(1)</script> & quick"


def _material(name, mu_gg, chi, phi_paper, phi_measured, phi_se, k_phi, label, beta):
    return {
        "name": name, "friction_grain_grain": mu_gg, "friction_object_grain": 0.3,
        "rolling_chi": chi, "restitution": 0.9, "youngs_modulus_Pa": 1.0e9,
        "poisson_ratio": 0.25, "density_kg_m3": 2500.0,
        "diameters_m": [1.7e-3, 2.0e-3, 2.3e-3], "number_ratio": [1, 2, 1],
        "phi_paper_deg": phi_paper, "phi_measured_deg": phi_measured,
        "phi_measured_se_deg": phi_se, "K_phi": k_phi, "K_phi_label": label,
        "beta_pred_deg": beta,
    }


def _run(name, material, theta, radius, d_malt, d_ts, beta_meas, ci, sz_found, n_particles,
         wall_s, beta_pred, k_phi, phi):
    n_steps = 25000
    return {
        "run": name, "material": material, "cone": f"cone{theta}", "theta_deg": theta,
        "R_m": radius, "phi_deg": phi, "phi_measured_deg": phi + 0.4, "K_phi": k_phi,
        "beta_pred_deg": beta_pred, "D_MALT": d_malt, "D_TS": d_ts,
        "K_DEM": None if d_malt is None else d_malt * k_phi, "loglog_slope": 2.917,
        "loglog_slope_se": 0.0412, "psi_bulk": 0.6013, "n_particles": n_particles,
        "n_steps": n_steps, "wall_s": wall_s,
        "particle_steps_per_s": n_particles * n_steps / wall_s, "beta_meas_deg": beta_meas,
        "beta_ci_deg": ci, "sz_found": sz_found, "sz_depth_m": 0.0 if not sz_found else 0.03117,
        "sz_volume_m3": 0.0 if not sz_found else 4.213e-5, "eps": 0.1, "status": "complete",
        "box_width_m": 0.3,
    }


def study_document():
    """The study.json content (a fresh copy each call)."""
    calibration = "calibration through the paper's four K_phi values"
    materials = [
        _material("A", 0.1, 0.05, 17.3, 18.1, 0.42, 7.3, calibration, 36.35),
        _material("B", 0.2, 0.2, 25.0, None, None, 20.0, "Eq. (1) with A(eta, phi) = 1", 32.5),
    ]
    runs = [
        _run("A-15", "A", 15, 0.0286, 1.0234, 1.0234, None, None, False, 123456, 812.5,
             36.35, 7.3, 17.3),
        _run("A-45", "A", 45, 0.0429, 1.8512, 1.3377, 38.21, [35.02, 41.47], True, 234567,
             1500.0, 36.35, 7.3, 17.3),
        _run("A-75", "A", 75, 0.0429, 6.4075, 0.7121, 35.77, [33.1, 38.9], True, 345678,
             2400.0, 36.35, 7.3, 17.3),
        _run("B-15", "B", 15, 0.0286, 0.9733, 0.9733, None, None, False, 111111, 700.0, 32.5,
             20.0, 25.0),
        _run("B-75", "B", 75, 0.0429, 5.5, None, None, None, None, 222222, 1900.0, 32.5, 20.0,
             25.0),
    ]
    del runs[-1]["box_width_m"]  # a run summary from before the box was recorded
    runs[0]["face_grains"] = 17  # a key the report does not read: runs are open objects
    # The face layer's relative speeds, for two runs only: the others are studies analysed
    # before conepen measured them (the keys are optional).
    runs[1]["face_speed_q25"] = 0.4321
    runs[1]["face_speed_median"] = 0.6789
    # The zone as virtual mass (A-45: f(Theta) = tan 45 / tan 36.35 deg = 1.3586).
    runs[1]["f_theta"] = 1.3586
    runs[1]["sz_virtual_mass_factor"] = 1.2345
    runs[1]["beta_eff_deg"] = 39.01
    runs[2]["face_speed_q25"] = 0.4012
    runs[2]["face_speed_median"] = 0.6012
    # Zone sizes: on the two runs with a zone (A-15, a run without one, says 0).
    runs[0]["sz_grains"] = 0
    runs[1]["sz_grains"] = 412
    runs[2]["sz_grains"] = 1207
    return {
        "name": SCENE_NAME,
        "description": "Synthetic study for the report tests",
        "created": "2024-05-01",
        "provenance": {"conepen_version": "0.3.1", "git_commit": "0123456789abcdef0123",
                       "compiler": "GCC 12.2.0", "host": "testhost", "cpu": "Test CPU 9000",
                       "threads": 2, "date": "2024-05-01T12:00:00Z"},
        "materials": materials,
        "cones": [{"name": "cone15", "theta_deg": 15, "R_m": 0.0286},
                  {"name": "cone45", "theta_deg": 45, "R_m": 0.0429},
                  {"name": "cone75", "theta_deg": 75, "R_m": 0.0429}],
        "fidelity": {"name": "quick", "grain_scale": 2.5, "domain": "120 mm x 120 mm x 80 mm",
                     "youngs_modulus_Pa": 1.0e7, "dt_s": 2.0e-5, "notes": "softened grains"},
        "runs": runs,
        "speed_error": {
            "reference": "run A-45 at paper fidelity",
            "rows": [{"setting": "E = 10 MPa", "wall_s": 750.0, "particle_steps": 5.864e9,
                      "err_D_MALT": 0.0613, "err_slope": 0.021, "err_beta_deg": 1.7,
                      "peak_overlap": 0.0412, "runs": 4, "failed_runs": {}},
                     {"setting": "grain scale 2.5", "wall_s": 95.0, "particle_steps": 3.2e8,
                      "err_D_MALT": 0.1428, "err_slope": None, "err_beta_deg": 3.4,
                      "against": "E = 10 MPa", "description": "grains 2.5x larger", "runs": 3,
                      "failed_runs": {"C-75": "unstable at step 900: overlap 15 %"}}],
            "figure": "figures/speed_error.json",
            "quick_error": {"settings": ["E = 10 MPa", "E = 10 MPa, seed 2"], "err_D_MALT": 0.0871,
                            "err_D_MALT_range": [0.0613, 0.1129], "err_slope": 0.034,
                            "err_slope_range": [0.021, 0.047]},
            "noise_floor": {"settings": ["E = 10 MPa", "E = 10 MPa, seed 2"],
                            "pairs": [{"settings": ["E = 10 MPa", "E = 10 MPa, seed 2"]}],
                            "err_D_MALT": 0.0542, "err_D_MALT_range": [0.0542, 0.0542],
                            "err_slope": 0.013, "err_slope_range": [0.013, 0.013],
                            "worst_scene_err_D_MALT": 0.2217},
            "reference_noise_floor": {"settings": ["ref", "ref, seed 2"], "err_D_MALT": 0.0311,
                                      "err_D_MALT_range": [0.0311, 0.0311], "err_slope": 0.01,
                                      "err_slope_range": [0.01, 0.01]},
            "quick_bias": {"settings": ["E = 10 MPa", "E = 10 MPa, seed 2"],
                           "reference_settings": ["ref", "ref, seed 2"], "err_D_MALT": 0.0733,
                           "bias_se_mean": 0.041,
                           "per_scene": {"A-45": {"bias": 0.0733, "bias_se": 0.041,
                                                  "quick_mean": 1.61, "reference_mean": 1.5}}},
            "setting_bias": [
                {"setting": "grain scale 2.5", "settings": ["grain scale 2.5", "seed 2", "seed 3"],
                 "reference_settings": ["ref", "ref, seed 2"], "err_D_MALT": 0.2146,
                 "bias_se_mean": 0.0512,
                 "per_scene": {"A-45": {"bias": -0.2146, "bias_se": 0.0512, "quick_mean": 1.18,
                                        "reference_mean": 1.5}}}]},
        "figures": {
            "force_depth": {"A": "figures/force_depth_A.json",
                            "B": "figures/force_depth_B.json"},
            "deviation": "figures/deviation.json",
            "sandpiles": None,
            "sections": {"A-15": "A-15/section.png", "A-45": "A-45/section.png",
                         "A-75": "A-75/section.png", "B-15": "B-15/section.png"},
            "axisymmetric": {"A-45": "A-45/axisymmetric.png"},
            "bed_view": {"A-45": "A-45/bed_view.png"},
            "run_force_depth": {"A-15": "A-15/force_depth.json", "A-45": "A-45/force_depth.json",
                                "A-75": "A-75/force_depth.json"},
        },
        "bench": {"particle_steps_per_s_1t": 2.31e6, "particle_steps_per_s_2t": 4.12e6,
                  "liggghts_particle_steps_per_s": 1.87e6, "bytes_per_grain": 412.0,
                  "speedup_2t_paired": 1.83},
        "sz_ladder": {
            "reference": "B_ref", "command": "python3 data/reference/make_sz.py",
            "runs": {
                "B_ref": {"grains": 49384, "R_over_d": 10.0, "speed_m_s": 0.1, "wall_s": 320.0,
                          "face_speed_q25": 0.3462, "face_speed_median": 0.4713,
                          "by_eps": [
                              {"eps": 0.1, "sz_grains": 3, "beta_meas_deg": None,
                               "beta_ci_deg": None, "beta_fit_points": 0,
                               "beta_pred_deg": 32.5, "error_deg": None},
                              {"eps": 0.4, "sz_grains": 219, "beta_meas_deg": 54.31,
                               "beta_ci_deg": [31.26, 62.73], "beta_fit_points": 10,
                               "beta_pred_deg": 32.5, "error_deg": 0.0,
                               "sz_virtual_mass_factor": 2.468}]},
                "B_fast": {"grains": 49384, "R_over_d": 10.0, "speed_m_s": 0.2, "wall_s": 268.0,
                           "by_eps": [
                               {"eps": 0.4, "sz_grains": 236, "beta_meas_deg": 47.16,
                                "beta_ci_deg": [30.85, 50.41], "beta_fit_points": 14,
                                "beta_pred_deg": 32.5, "error_deg": 7.15}]}},
            "failed": {"D_jam": "unstable at step 100641: overlap of grain 16589 is 15 % of the "
                                "smaller radius (limit 15 %)"}},
        "equivalence": equivalence_entry(),
        "paper_scale": paper_scale_entry(),
        "piles": piles_entry(),
        "box_series": box_series_entry(),
    }


# Renders drawn as files; chart data written as files (figures/force_depth_B.json is listed but
# deliberately absent).
DRAWN = ["A-15/section.png", "A-45/section.png", "A-75/section.png", "B-15/section.png",
         "A-45/axisymmetric.png", "A-45/bed_view.png",
         "figures/paper_scale/B_cone75_300x80mm_awake_s1.png"]
MISSING = ["figures/force_depth_B.json"]
CHARTS = ["figures/force_depth_A.json", "figures/deviation.json", "figures/speed_error.json",
          "figures/equivalence.json", "figures/paper_scale.json", "figures/paper_scale_beta.json",
          "figures/paper_scale_deviation.json", "figures/piles.json",
          "A-15/force_depth.json", "A-45/force_depth.json", "A-75/force_depth.json"]


def _cubic(theta_deg, k, n=30):
    """F_z = k z_p^3 over z_p in 2..40 mm, as conepen's chart data writes it [m, N]."""
    z = [0.002 * 20.0 ** (i / (n - 1)) for i in range(n)]
    return z, [k * v ** 3 for v in z]


def _force_depth_chart(title, material, runs, phi, k_phi):
    curves = []
    for run, theta in runs:
        z, f = _cubic(theta, 4.0e5 * math.tan(math.radians(theta)) ** 2)
        mz, mf = _cubic(theta, 1.5e5 * math.tan(math.radians(theta)) ** 2)
        curves.append({"theta_deg": float(theta), "run": run, "z_p": z, "F_z": f,
                       "malt": {"z_p": mz, "F_z": mf},
                       "modified": {"z_p": mz, "F_z": [2.0 * v for v in mf]}})
    return {"chart": "force_depth", "title": title, "material": material, "phi_paper_deg": phi,
            "K_phi": k_phi, "K_phi_label": "calibration",
            "units": {"z_p": "m", "F_z": "N", "theta_deg": "deg"}, "curves": curves}


def paper_scale_entry():
    """data/reference/paper_scale/index.json as study.json copies it: one cone awake and with
    sleeping grains; the sleeping push's eps fit found too few flank points, and its shear ridge
    ran off outward (a fitted beta below 0: no zone)."""
    z, f = _cubic(75.0, 4.0e5 * math.tan(math.radians(75.0)) ** 2)

    def run(name, asleep, wall, d_malt, eps_beta, ridge):
        return {"name": name, "folder": f"data/reference/paper_scale/{name}",
                "material": "B", "cone": "cone75", "theta_deg": 75.0, "R_m": 0.0429,
                "shaft_height_m": 0.0, "r_over_d": 21.45, "box_width_m": 0.3,
                "n_particles": 997648, "asleep_share": asleep, "grain_density_kg_m3": 2500.0,
                "psi_bulk": 0.602, "phi_paper_deg": 25.0, "K_phi": 20.02,
                "K_phi_label": "calibration", "f_theta": 5.858, "D_MALT": d_malt,
                "D_MALT_se": 0.03, "D_TS": d_malt / 5.858, "loglog_slope": 2.48,
                "loglog_slope_se": 0.01, "beta_pred_deg": 32.5, "zone_slip": 0.45,
                "wall_s": wall + 800.0, "push_wall_s": wall, "push_steps": 66335,
                "command": "make_paper_push.py",
                "beta": {"eps_0.1": eps_beta,
                         "half_jump": {"deg": 33.67, "ci_deg": [30.5, 36.8], "status": "ok",
                                       "zone": True},
                         "shear_ridge": {"deg": ridge[0], "ci_deg": ridge[1], "status": "ok",
                                         "zone": ridge[0] > 0}},
                "force": {"tip_depth_m": z, "force_z_N": f}}

    return {"command": "export_paper_scale.py --index", "units": {"R_m": "m"},
            "figure": "figures/paper_scale.json",
            "beta_figure": "figures/paper_scale_beta.json",
            "deviation_figure": "figures/paper_scale_deviation.json",
            # The sleeping push's map is not drawn: the report shows only the maps listed.
            "maps": {"B_cone75_300x80mm_awake_s1":
                     "figures/paper_scale/B_cone75_300x80mm_awake_s1.png"},
            "runs": [run("B_cone75_300x80mm_awake_s1", 0.0, 6218.3, 3.338,
                         {"deg": 63.75, "ci_deg": [46.53, 68.36], "status": "ok", "zone": True},
                         (56.39, [49.5, 61.1])),
                     run("B_cone75_300x80mm_sleep_s1", 0.638, 3857.9, 3.353,
                         {"deg": None, "ci_deg": None, "status": "too few flank points",
                          "zone": False}, (-12.79, [-30.47, -0.86]))]}


def box_series_entry():
    """data/reference/box_series/results.json as study.json copies it: the 60 deg cone in Type B
    grains x 2, two beds per setting; the 214.5 mm box within the scatter of the 343.2 x 90 mm
    reference, the 50 mm deep bed not (F_z 31 % off against 12 % between beds)."""
    def setting(w, h, grains, d_malt, beta, offset):
        return {"width_mm": w, "height_mm": h, "box_over_2R": w / 85.8, "beds": 2,
                "grains": grains, "wall_s_mean": 400.0,
                "D_MALT": {"mean": d_malt, "sd_between_beds": 0.02},
                "beta_half_jump_deg": {"mean": beta, "sd_between_beds": 3.0},
                "offset_from_largest": offset}

    def offset(force, scatter, d_malt, beta, within_force):
        within = {"force": within_force, "D_MALT": abs(d_malt) <= 0.025,
                  "beta_half_jump_deg": abs(beta) <= 4.2}
        judged = list(within.values())
        return {"force_rel": force, "force_scatter_rel": scatter,
                "D_MALT": d_malt, "D_MALT_se": 0.0125, "beta_half_jump_deg": beta,
                "beta_half_jump_deg_se": 2.1, "within_scatter": within,
                # make_box_series.verdict(): False where one lies outside, True where none does
                # and one at least was judged, else None.
                "within": False if False in judged else (True if True in judged else None)}

    def one_bed(force):
        # A setting of one bed: no scatter, so nothing is judged and there is no verdict.
        return {"force_rel": force, "force_scatter_rel": None, "D_MALT": -0.01, "D_MALT_se": None,
                "beta_half_jump_deg": 1.0, "beta_half_jump_deg_se": None,
                "within_scatter": {"force": None, "D_MALT": None, "beta_half_jump_deg": None},
                "within": None}

    reference = setting(343.2, 90, 183800, 1.650, 22.0, None)
    reference["offset_from_largest"] = offset(0.0, 0.12, 0.0, 0.0, True)
    return {"command": "make_box_series.py, once per series", "series": {"cone60_grains2": {
        "command": "make_box_series.py --cone cone60", "r_over_d": 10.725, "runs": {},
        "smallest_within_scatter": {"width_mm": 214.5, "height_mm": 70.0,
                                    "judged_on": ["force", "D_MALT", "beta_half_jump_deg"]},
        "settings": {
            "w343.2_h90": reference,
            "w214.5_h90": setting(214.5, 90, 71721, 1.615, 23.6,
                                  offset(0.09, 0.17, -0.0212, 1.6, True)),
            "w343.2_h50": setting(343.2, 50, 102100, 1.480, 18.0,
                                  offset(0.31, 0.12, -0.103, -4.0, False))}},
        # A height series at one width (--widths 3 --series cone60_grains2_depth): its width
        # is not varied, and the 110 mm bed lies within the 130 mm one's scatter.
        "cone60_grains2_depth": {
            "command": "make_box_series.py --cone cone60 --widths 3 --heights 90,110,130",
            "r_over_d": 10.725,
            # The 110 mm setting's second bed found no zone by the half jump.
            "runs": {"w257.4_h110_s1": {"width_mm": 257.4, "height_mm": 110.0, "seed": 1,
                                        "beta_half_jump_deg": 16.0},
                     "w257.4_h110_s2": {"width_mm": 257.4, "height_mm": 110.0, "seed": 2,
                                        "beta_half_jump_deg": None}},
            "smallest_within_scatter": {"width_mm": None, "height_mm": 110.0,
                                        "judged_on": ["force", "D_MALT", "beta_half_jump_deg"]},
            "settings": {
                "w257.4_h130": {**setting(257.4, 130, 149000, 1.700, 17.0, None),
                                "offset_from_largest": offset(0.0, 0.12, 0.0, 0.0, True)},
                "w257.4_h110": setting(257.4, 110, 126000, 1.690, 16.0,
                                       offset(0.08, 0.12, -0.006, -1.0, True)),
                "w257.4_h90": {**setting(257.4, 90, 103000, 1.673, 18.0, one_bed(0.1)),
                               "beds": 1}}},
        # A series stopped before its first summary: runs, no settings yet.
        "cone45_grains2_depth": {
            "command": "make_box_series.py --cone cone45 --widths 3 --heights 110,130",
            "r_over_d": 10.725,
            "runs": {"w257.4_h110_s1": {"width_mm": 257.4, "height_mm": 110.0, "seed": 1},
                     "w257.4_h110_s2": {"width_mm": 257.4, "height_mm": 110.0, "seed": 2}}}}}


def piles_entry():
    """data/reference/piles/results.json as study.json copies it: Type C awake at three sizes
    with the fit of phi(N), its 1000- and 4000-grain pours also with sleeping grains and its
    2000-grain pours also at 16 and 32 grains per sqrt(d/g); Type B sleeping at 1000 and 4000
    grains only, too few sizes to fit."""
    def mean(phi, se, pours):
        return {"phi_mean_deg": phi, "phi_se_deg": se, "pours": pours}

    def diff(phi, se):
        return {"phi_diff_deg": phi, "se_deg": se}

    c_sizes = {"1000": {"sleep": mean(29.7, 0.4, 3), "awake": mean(30.3, 0.5, 3),
                        "sleep_against_awake": diff(-0.6, 0.64)},
               "2000": {"awake": mean(31.0, 0.4, 3),
                        "rates": {"16": mean(31.3, 0.5, 3), "32": mean(32.2, 0.4, 3)},
                        "rate_against_8": {"16": diff(0.3, 0.64), "32": diff(1.2, 0.57)}},
               "4000": {"sleep": mean(32.4, 0.3, 3), "awake": mean(31.9, 0.35, 3),
                        "sleep_against_awake": diff(0.5, 0.46)},
               "16000": {"awake": mean(33.0, 0.3, 1)}}
    # Type B: sleeping pours to 4000 grains, awake ones at 1000 only, and softer grains (E / 30)
    # at 1000, 16000 and 32000, with their own fit.
    b_sizes = {"1000": {"sleep": mean(24.1, 0.5, 3), "awake": mean(24.0, 0.4, 3),
                        "softened": {"30": mean(24.3, 0.4, 3)},
                        "softened_against_full": {"30": diff(0.3, 0.57)}},
               "4000": {"sleep": mean(25.5, 0.5, 3)},
               "16000": {"softened": {"30": mean(26.0, 0.3, 3)}},
               "32000": {"softened": {"30": mean(26.4, 0.2, 3)}}}
    return {"command": "make_piles.py --materials B,C", "protocol": {"grain_scale": 2.5},
            "figure": "figures/piles.json", "piles": {},
            "materials": {
                "B": {"paper_phi_deg": 25.0, "sizes": b_sizes, "convergence": None,
                      "convergence_softened": {"30": {
                          "phi_inf_deg": 27.2, "phi_inf_se_deg": 0.3, "a_deg": 31.0,
                          "a_se_deg": 3.0, "reduced_chi2": 0.8, "sizes": [1000, 16000, 32000],
                          "model": "phi(N) = phi_inf - a N^(-1/3)"}}},
                "C": {"paper_phi_deg": 35.6, "sizes": c_sizes,
                      "convergence": {"phi_inf_deg": 34.62, "phi_inf_se_deg": 0.41,
                                      "a_deg": 48.9, "a_se_deg": 4.1, "reduced_chi2": 0.71,
                                      "sizes": [1000, 4000, 16000],
                                      "model": "phi(N) = phi_inf - a N^(-1/3)"}}}}


def piles_chart(piles):
    """phi against N as conepen render writes it: the sleeping, awake and softened pours per
    material, the fits and the paper's phi in the material's colour."""
    series, curves, references = [], [], []
    for name, m in piles["materials"].items():
        sizes = sorted(m["sizes"].items(), key=lambda kv: int(kv[0]))
        for mode, words in (("sleep", "sleeping grains"), ("awake", "every grain awake")):
            rows = [(int(n), e[mode]) for n, e in sizes if mode in e]
            if rows:
                series.append({"label": f"Type {name}, {words}", "material": name,
                               "x": [n for n, _ in rows],
                               "y": [e["phi_mean_deg"] for _, e in rows],
                               "lo": [e["phi_mean_deg"] - 1.96 * e["phi_se_deg"] for _, e in rows],
                               "hi": [e["phi_mean_deg"] + 1.96 * e["phi_se_deg"] for _, e in rows]})
        soft = sorted({f for _, e in sizes for f in e.get("softened", {})}, key=float)
        for f in soft:
            rows = [(int(n), e["softened"][f]) for n, e in sizes if f in e.get("softened", {})]
            series.append({"label": f"Type {name}, E / {f}", "material": name,
                           "x": [n for n, _ in rows], "y": [e["phi_mean_deg"] for _, e in rows],
                           "lo": [e["phi_mean_deg"] - 1.96 * e["phi_se_deg"] for _, e in rows],
                           "hi": [e["phi_mean_deg"] + 1.96 * e["phi_se_deg"] for _, e in rows]})
        fits = [("fit", m["convergence"])] + [(f"E / {f}: fit", fit) for f, fit in
                                              (m.get("convergence_softened") or {}).items()]
        for label, fit in fits:
            if not fit:
                continue
            xs = [1000 * 64 ** (k / 9) for k in range(10)]
            curves.append({"label": f"Type {name}: {label}", "material": name, "x": xs,
                           "y": [fit["phi_inf_deg"] - fit["a_deg"] * x ** (-1 / 3) for x in xs]})
        references.append({"label": f"Type {name}: the paper's phi = {m['paper_phi_deg']} deg",
                           "y": m["paper_phi_deg"], "material": name})
    return {"chart": "intervals", "title": "The angle of repose against the pile's size",
            "x_title": "N, grains poured (-)", "y_title": "phi (deg)", "log_x": True,
            "units": {"x": "1", "y": "deg"}, "series": series, "references": references,
            "curves": curves}


def equivalence_entry():
    """data/reference/equivalence/results.json as study.json copies it: two laws, three bins."""
    bins = [[0.001 * k, 0.001 * (k + 1)] for k in (1, 2, 3)]

    def engine(scale):
        return {"mean_N": [scale * v for v in (1.0, 2.5, 4.0)], "se_N": [0.1, 0.2, 0.3]}

    models = {law: {"tangential": "liggghts", "pushes": 16, "conepen": engine(1.02),
                    "liggghts": engine(1.0), "mean_bias": 0.02, "mean_bias_se": 0.03}
              for law in ("none", "epsd3")}
    return {"command": "make_equivalence.py", "pushes": 16, "bins_m": bins, "models": models,
            "law_effects": {"jiang_vs_epsd3": {
                "a": {"engine": "conepen", "rolling": "jiang", "tangential": "history"},
                "b": {"engine": "conepen", "rolling": "epsd3", "tangential": "liggghts"},
                "mean_bias": 0.15, "mean_bias_se": 0.04}},
            "figure": "figures/equivalence.json"}


def chart_documents(document):
    """The chart-data files of the study `document`, by path relative to the study folder."""
    runs = document["runs"]
    a_runs = [(r["run"], r["theta_deg"]) for r in runs if r["material"] == "A"]
    out = {"figures/force_depth_A.json": _force_depth_chart("Type A", "A", a_runs, 17.3, 7.3)}
    for run, theta in a_runs:
        out[f"{run}/force_depth.json"] = _force_depth_chart(f"{run}, Type A", "A",
                                                            [(run, theta)], 17.3, 7.3)
    series = []
    for m in document["materials"]:
        mine = [r for r in runs if r["material"] == m["name"]]
        series.append({"material": f"Type {m['name']}",
                       "theta_deg": [float(r["theta_deg"]) for r in mine],
                       "D_MALT": [r["D_MALT"] for r in mine],
                       "D_TS": [r["D_TS"] for r in mine]})
    out["figures/deviation.json"] = {
        "chart": "deviation", "title": "Deviation from MALT (D_MALT) and the modified model",
        "units": {"theta_deg": "deg", "D_MALT": "1", "D_TS": "1"}, "series": series}
    eq = document.get("equivalence")
    if eq is not None:
        z = [0.5 * (a + b) for a, b in eq["bins_m"]]
        panels = [{"title": f"Both engines, {law}", "bias": m["mean_bias"],
                   "bias_se": m["mean_bias_se"],
                   "series": [{"label": "conepen", "engine": "conepen",
                               "mean": m["conepen"]["mean_N"], "se": m["conepen"]["se_N"]},
                              {"label": "LIGGGHTS 3.8", "engine": "liggghts",
                               "mean": m["liggghts"]["mean_N"], "se": m["liggghts"]["se_N"]}]}
                  for law, m in eq["models"].items()]
        out["figures/equivalence.json"] = {
            "chart": "equivalence", "title": "F_z by depth bin (bar: 1 SE)",
            "units": {"z_p": "m", "mean": "N", "se": "N"}, "z_p": z, "panels": panels}
    ps = document.get("paper_scale")
    if ps is not None:
        chart = _force_depth_chart("At the paper's scale", "B",
                                   [(r["name"], r["theta_deg"]) for r in ps["runs"]], 25.0, 20.02)
        for curve, r in zip(chart["curves"], ps["runs"]):
            curve["label"] = f"\u0398 = 75\u00b0, {r['name'].split('mm_')[1]}"
        out["figures/paper_scale.json"] = chart
        out["figures/paper_scale_beta.json"] = paper_scale_beta_chart(ps)
        out["figures/paper_scale_deviation.json"] = {
            "chart": "deviation", "title": "D_MALT and D_TS at the paper's scale",
            "units": {"theta_deg": "deg", "D_MALT": "1", "D_TS": "1"},
            "series": [{"material": "Type B at the paper's scale", "theta_deg": [75.0],
                        "D_MALT": [ps["runs"][0]["D_MALT"]], "D_TS": [ps["runs"][0]["D_TS"]]}]}
    if document.get("piles") is not None:
        out["figures/piles.json"] = piles_chart(document["piles"])
    speed = document["speed_error"]
    if speed is None:
        return out
    out["figures/speed_error.json"] = {
        "chart": "speed_error", "title": "Speed against error of D_MALT",
        "error_title": "error of D_MALT against the reference (-)", "log_error": False,
        "units": {"wall_s": "s"},
        "points": [{"label": row["setting"], "wall_s": row["wall_s"],
                    "error": row["err_D_MALT"]} for row in speed["rows"]],
        "means": [{"label": f"{b['setting']} (3 beds)", "wall_s": 120.0,
                   "error": b["err_D_MALT"], "standard_error": b["bias_se_mean"]}
                  for b in speed["setting_bias"]],
        "points_legend": "one bed, against the reference's first",
        "means_legend": "a setting's beds averaged (bar: 1 SE)"}
    return out


def paper_scale_beta_chart(ps):
    """beta_meas against R/d as conepen render writes it: a series per definition of the 75 deg
    cone's zone, the fits without a zone left out and counted."""
    series = []
    for key, name in (("eps_0.1", "eps = 0.1"), ("half_jump", "half jump"),
                      ("shear_ridge", "shear ridge")):
        kept = [r for r in ps["runs"] if r["beta"][key]["zone"]]
        label = f"\u0398 = 75\u00b0, {name}"
        if len(kept) < len(ps["runs"]):
            label += f" ({len(ps['runs']) - len(kept)} without a zone left out)"
        series.append({"label": label, "x": [r["r_over_d"] for r in kept],
                       "y": [r["beta"][key]["deg"] for r in kept],
                       "lo": [r["beta"][key]["ci_deg"][0] for r in kept],
                       "hi": [r["beta"][key]["ci_deg"][1] for r in kept]})
    return {"chart": "intervals", "title": "beta_meas against R/d, Type B",
            "x_title": "R / d (-)", "y_title": "beta_meas (deg)", "log_x": True,
            "units": {"x": "1", "y": "deg"}, "series": series,
            "references": [{"label": "beta_pred = 32.5 deg (the paper's phi)", "y": 32.5}]}


def sandpile_chart():
    """A sandpiles chart-data document: two conical piles and their fitted flanks."""
    profiles, fits = [], []
    for material, phi in (("A", 18.1), ("B", 26.0)):
        slope = math.tan(math.radians(phi))
        r = [0.001 * i for i in range(0, 40)]
        h = [max(0.0, 0.02 - slope * x) + 0.0005 * math.sin(50 * x) for x in r]
        profiles.append({"label": f"Type {material}", "material": material, "r": r, "h": h})
        fits.append({"label": f"Type {material}: fit, phi = {phi:.1f} deg",
                     "material": material, "r_from": 0.004, "r_to": 0.016, "slope": -slope,
                     "intercept": 0.02, "phi_deg": phi})
    return {"chart": "sandpiles", "title": "Sandpiles", "x_title": "r (mm)",
            "units": {"r": "m", "h": "m"}, "profiles": profiles, "fits": fits}


def _gradient(x, y, width, height):
    if x < 3 or y < 3 or x >= width - 3 or y >= height - 3:
        return (20, 20, 40)
    return (255 * x // width, 90, 255 * y // height)


def _noisy(width, height, seed):
    """A render-like RGB image (PIL): coloured blobs on white with grain-scale noise, which a
    lossless PNG stores about as badly as a real render."""
    from PIL import Image, ImageDraw

    rng = random.Random(seed)
    image = Image.new("RGB", (width, height), "white")
    draw = ImageDraw.Draw(image)
    for _ in range(3000):
        x, y, r = rng.randrange(width), rng.randrange(height), rng.randrange(4, 14)
        draw.ellipse((x - r, y - r, x + r, y + r), outline=(20, 20, 20),
                     fill=(rng.randrange(256), rng.randrange(80, 180), rng.randrange(256)))
    return image


def write_study(directory, document=None, render_size=None):
    """Write study.json, the run summaries, the renders and the chart data into directory.
    render_size (width, height): renders of that size, noisy as real ones, instead of the
    small gradients."""
    root = pathlib.Path(directory)
    document = study_document() if document is None else copy.deepcopy(document)
    for k, relative in enumerate(DRAWN):
        path = root / relative
        path.parent.mkdir(parents=True, exist_ok=True)
        if render_size is not None:
            _noisy(*render_size, k).save(path)
            continue
        width, height = (180, 120) if "section" not in relative else (150, 100)
        write_png(path, width, height, lambda x, y: _gradient(x, y, width, height))
    for relative, chart in chart_documents(document).items():
        if document["figures"]["deviation"] is None and relative == "figures/deviation.json":
            continue
        path = root / relative
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(chart))
    if document["figures"].get("sandpiles") is not None:
        path = root / document["figures"]["sandpiles"]
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(sandpile_chart()))
    for run in document["runs"]:
        (root / run["run"]).mkdir(exist_ok=True)
        (root / run["run"] / "summary.json").write_text(json.dumps(run, indent=1))
    (root / "study.json").write_text(json.dumps(document, indent=1))
    return document
