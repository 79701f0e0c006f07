"""Findings derived from the run summaries, for the report's Summary and Run costs sections.

Trend of D_MALT with Theta per material (paper, Fig. 4: D_MALT rises once Theta exceeds about
45 deg, up to about 10 for blunt cones): the value at the largest Theta is compared with the
value at the smallest. A ratio above TREND_RATIO reads as a rise, below 1/TREND_RATIO as a
fall, anything between as no clear trend. TREND_RATIO = 1.1 is a reporting choice: a change of
under 10 % across the whole Theta range is small next to the paper's effect, and is not worth a
claim in a generated summary.
"""

import dataclasses

TREND_RATIO = 1.1


@dataclasses.dataclass
class Trend:
    material: str
    direction: str  # "rises", "falls", "no clear trend"
    monotonic: bool
    theta_first_deg: float
    value_first: float
    theta_last_deg: float
    value_last: float
    n_runs: int


@dataclasses.dataclass
class Extent:
    lo: float
    lo_run: str
    hi: float
    hi_run: str
    n_runs: int


def runs_by_material(study):
    """{material name: its runs sorted by Theta}, in the order of study['materials']."""
    grouped = {m["name"]: [] for m in study["materials"]}
    for run in study["runs"]:
        grouped[run["material"]].append(run)
    for runs in grouped.values():
        runs.sort(key=lambda r: (r["theta_deg"] is None, r["theta_deg"] or 0.0, r["run"]))
    return grouped


def trend(material, runs, key):
    """How runs[key] changes from the smallest to the largest Theta, or None if < 2 values."""
    points = [(r["theta_deg"], r[key]) for r in runs
              if r["theta_deg"] is not None and r[key] is not None]
    if len(points) < 2 or points[0][1] <= 0:
        return None
    values = [v for _, v in points]
    ratio = values[-1] / values[0]
    if ratio > TREND_RATIO:
        direction = "rises"
        monotonic = all(b >= a for a, b in zip(values, values[1:]))
    elif ratio < 1.0 / TREND_RATIO:
        direction = "falls"
        monotonic = all(b <= a for a, b in zip(values, values[1:]))
    else:
        direction, monotonic = "no clear trend", False
    return Trend(material, direction, monotonic, points[0][0], values[0], points[-1][0],
                 values[-1], len(points))


def common_trend(trends):
    """(direction, monotonic, theta_first, theta_last) when several materials share them, so the
    summary can say it once; None when there is one material or they differ."""
    shared = {(t.direction, t.monotonic and t.n_runs > 2, t.theta_first_deg, t.theta_last_deg)
              for t in trends}
    return shared.pop() if len(trends) > 1 and len(shared) == 1 else None


def extent(runs, key):
    """Smallest and largest runs[key] with the runs that hold them, or None if no values."""
    valued = [r for r in runs if r[key] is not None]
    if not valued:
        return None
    lo = min(valued, key=lambda r: r[key])
    hi = max(valued, key=lambda r: r[key])
    return Extent(lo[key], lo["run"], hi[key], hi["run"], len(valued))


def beta_agreement(runs):
    """(runs whose CI contains beta_pred, runs with a measured beta and a CI)."""
    inside = total = 0
    for run in runs:
        ci = run["beta_ci_deg"]
        if run["beta_pred_deg"] is None or ci is None or None in ci:
            continue
        total += 1
        inside += ci[0] <= run["beta_pred_deg"] <= ci[1]
    return inside, total


def status_counts(runs):
    counts = {}
    for run in runs:
        counts[run["status"]] = counts.get(run["status"], 0) + 1
    return sorted(counts.items(), key=lambda item: (-item[1], item[0]))


def cost_totals(runs):
    """Sums over the runs; particle steps of a run = n_particles * n_steps."""
    steps = [r["n_particles"] * r["n_steps"] for r in runs
             if r["n_particles"] is not None and r["n_steps"] is not None]
    walls = [r["wall_s"] for r in runs if r["wall_s"] is not None]
    timed = [(r["n_particles"] * r["n_steps"], r["wall_s"]) for r in runs
             if None not in (r["n_particles"], r["n_steps"], r["wall_s"]) and r["wall_s"] > 0]
    return {
        "n_runs": len(runs),
        "particle_steps": sum(steps) if steps else None,
        "wall_s": sum(walls) if walls else None,
        # Throughput of the whole study: all timed particle steps over their wall time.
        "particle_steps_per_s": (sum(n for n, _ in timed) / sum(w for _, w in timed)
                                 if timed else None),
    }


def sz_by_expectation(runs):
    """The SZ outcome of the runs blunter than beta_pred (an SZ expected) and of the sharper ones
    (the negative control): for each, the runs with an SZ result, those with an attached SZ, and
    the extent of the face layer's median relative speed, of the zone's measured virtual-mass
    factor f_SZ and of the model's f(Theta) (None without values)."""
    out = {}
    for name, expected in (("blunt", True), ("sharp", False)):
        rs = [r for r in runs if r["sz_found"] is not None and r["beta_pred_deg"] is not None
              and r["theta_deg"] is not None
              and (r["theta_deg"] > r["beta_pred_deg"]) == expected]
        out[name] = {"known": len(rs), "found": sum(1 for r in rs if r["sz_found"]),
                     "face_median": extent(rs, "face_speed_median"),
                     "f_sz": extent(rs, "sz_virtual_mass_factor"),
                     "f_theta": extent(rs, "f_theta")}
    return out


def _mean_spread(values):
    v = [x for x in values if x is not None]
    if not v:
        return None, None
    return sum(v) / len(v), (max(v) - min(v) if len(v) > 1 else None)


def at_own_size(push):
    """Whether a paper-scale push has the paper's cone at its own size (cone_scale 1, or none)."""
    return (push.get("cone_scale") or 1.0) == 1.0


def paper_scale_comparison(study):
    """The study's runs against the pushes at the paper's scale (study['paper_scale']), per cone
    that both have in the same material: the study run's D_MALT, D_TS and slope beside the
    pushes' mean and spread (largest - smallest) and the study run's relative error (slope: its
    difference). The reference is the pushes with every grain awake where there are any, else
    all of them (with sleeping grains); only cones at their own size (cone_scale 1) count."""
    ps = study.get("paper_scale") or {}
    pushes = [r for r in ps.get("runs", []) if at_own_size(r)]
    rows = []
    for run in study["runs"]:
        mine = [r for r in pushes
                if r.get("cone") == run.get("cone") and r.get("material") == run.get("material")]
        if not mine:
            continue
        awake = [r for r in mine if not r.get("asleep_share")]
        ref = awake or mine
        row = {"run": run["run"], "theta_deg": run["theta_deg"], "material": run["material"],
               "r_over_d": run.get("r_over_d"), "pushes": len(ref),
               "reference": "every grain awake" if awake else "with sleeping grains",
               "paper_r_over_d": ref[0].get("r_over_d")}
        for key in ("D_MALT", "D_TS", "loglog_slope"):
            mean, spread = _mean_spread([r.get(key) for r in ref])
            mine_value = run.get(key)
            error = None
            if mean is not None and mine_value is not None:
                error = mine_value - mean if key == "loglog_slope" else mine_value / mean - 1.0
            row[key] = {"study": mine_value, "paper_scale": mean, "spread": spread,
                        "error": error}
        rows.append(row)
    return rows


def pile_convergence(study):
    """Per material of study['piles'] (data/reference/piles/results.json): the paper's phi, the
    mean phi of the largest pile (its awake pours, or its sleeping ones where none is awake:
    their number and standard error), phi at convergence (phi_inf of phi(N) = phi_inf -
    a N^(-1/3) over the awake pours, with its standard error) and beta_pred from it,
    45 - phi_inf / 2 deg, beside the paper's; the same fit to the pours of softer grains (E / F,
    each divisor F: `softened`); and the shortcuts' largest offsets from the awake pours of the
    same seeds: sleeping grains, faster pours (with their rate) and softer grains (with F).
    beta_pred at convergence takes the fit that reaches the largest piles (Table 1's stiffness,
    or a softened fit whose offsets from Table 1's pours all lie within twice their standard
    error) and says which (beta_pred_source)."""
    piles = study.get("piles") or {}
    rows = []
    for name, m in sorted((piles.get("materials") or {}).items()):
        by_size = {int(n): e for n, e in (m.get("sizes") or {}).items() if n.isdigit()}
        largest = None  # (grains, mean, "awake" or "sleep")
        for n in sorted(by_size):
            for mode in ("awake", "sleep"):
                mean = by_size[n].get(mode) or {}
                if mean.get("phi_mean_deg") is not None:
                    largest = (n, mean, mode)
                    break
        fit = m.get("convergence") or {}
        paper = m.get("paper_phi_deg")
        phi_inf = fit.get("phi_inf_deg")
        offsets = [{"grains": n, **e["sleep_against_awake"]}
                   for n, e in by_size.items() if e.get("sleep_against_awake")]
        rate_offsets = [{"grains": n, "rate": float(r), **o}
                        for n, e in by_size.items()
                        for r, o in (e.get("rate_against_8") or {}).items() if o]
        soft_offsets = [{"grains": n, "divisor": float(f), **o}
                        for n, e in by_size.items()
                        for f, o in (e.get("softened_against_full") or {}).items() if o]
        softened = [{"divisor": float(f), "phi_inf_deg": sf.get("phi_inf_deg"),
                     "phi_inf_se_deg": sf.get("phi_inf_se_deg"),
                     "reduced_chi2": sf.get("reduced_chi2"), "fitted_sizes": len(sf["sizes"]),
                     "largest_grains": max(sf["sizes"])}
                    for f, sf in sorted((m.get("convergence_softened") or {}).items(),
                                        key=lambda kv: float(kv[0])) if sf]
        # The fit that reaches the largest piles gives phi at convergence: Table 1's stiffness,
        # or a softened one whose offsets at the sizes poured both ways all lie within twice
        # their standard error (the least softened first); Table 1's on a tie.
        candidates = ([(max(fit["sizes"]), phi_inf, "Table 1's stiffness")]
                      if phi_inf is not None else [])
        for sf in softened:
            sf["phi_inf_minus_paper_deg"] = (sf["phi_inf_deg"] - paper if paper is not None
                                             and sf["phi_inf_deg"] is not None else None)
            mine = [o for o in soft_offsets if o["divisor"] == sf["divisor"]]
            sf["offset"] = largest_offset(mine)
            sf["within_scatter"] = bool(mine) and all(
                o["se_deg"] is not None and abs(o["phi_diff_deg"]) <= 2.0 * o["se_deg"]
                for o in mine)
            if sf["phi_inf_deg"] is not None and sf["within_scatter"]:
                candidates.append((sf["largest_grains"], sf["phi_inf_deg"],
                                   f"E / {sf['divisor']:g}"))
        best = max(candidates, key=lambda c: c[0], default=None)  # the first of the largest
        converged, source = (best[1], best[2]) if best else (None, None)
        rows.append({
            "material": name, "paper_phi_deg": paper,
            "largest_grains": largest[0] if largest else None,
            "largest": largest[1] if largest else None,
            "largest_mode": largest[2] if largest else None,
            "phi_inf_deg": phi_inf, "phi_inf_se_deg": fit.get("phi_inf_se_deg"),
            "reduced_chi2": fit.get("reduced_chi2"),
            "fitted_sizes": len(fit["sizes"]) if fit.get("sizes") else None,
            "phi_inf_minus_paper_deg": (phi_inf - paper if phi_inf is not None
                                        and paper is not None else None),
            "beta_pred_converged_deg": 45.0 - converged / 2.0 if converged is not None else None,
            "beta_pred_source": source, "softened": softened,
            "beta_pred_paper_deg": 45.0 - paper / 2.0 if paper is not None else None,
            # The shortcuts' largest offsets, as the rows the report lists: sleeping, each faster
            # rate, each softening.
            "shortcuts": shortcut_rows(offsets, rate_offsets, soft_offsets)})
    return rows


# The observables a box setting's verdict is judged on (make_box_series.verdict), in order.
BOX_OBSERVABLES = ("force", "D_MALT", "beta_half_jump_deg")


def with_verdict(offset):
    """A box setting's offset with its verdict `within` (make_box_series.verdict). A study.json
    written before the box series stored it gets it by the same rule from within_scatter: False
    where F_z, D_MALT or beta by the half jump lies outside its scatter, True where none does and
    one at least was judged, None otherwise."""
    if offset is None or "within" in offset:
        return offset
    w = offset.get("within_scatter") or {}
    judged = [w.get(k) for k in BOX_OBSERVABLES]
    return {**offset, "within": False if False in judged else (True if True in judged else None)}


def box_series(study):
    """Per series of study['box_series'] (data/reference/box_series/results.json: one cone at its
    own size in coarser grains, in beds of several widths and heights): each setting, narrowest
    and shallowest first, with its grains, beds, mean D_MALT and beta by the half jump (with the
    number of its stored beds that had one, `beta_beds`; None where its beds are not stored),
    and its offsets from the widest and deepest setting with the scatter each is judged against
    (None for that setting itself); the
    smallest width and height the series shows to be enough; whether it varies the width and
    the height; and which observables any setting was judged on (`judged`) and which none was
    (`unjudged`: no scatter to judge against). A series with runs but no settings yet (stopped
    part-way before its first summary) has `settings` None and the number of its `runs`."""
    rows = []
    for key, e in sorted(((study.get("box_series") or {}).get("series") or {}).items()):
        settings = sorted((e.get("settings") or {}).values(),
                          key=lambda s: (s["width_mm"], s["height_mm"]))
        if not settings:
            if e.get("runs"):
                rows.append({"series": key, "command": e.get("command"),
                             "r_over_d": e.get("r_over_d"), "settings": None,
                             "runs": len(e["runs"])})
            continue
        runs = list((e.get("runs") or {}).values())
        largest = (max(s["width_mm"] for s in settings), max(s["height_mm"] for s in settings))
        shown = []
        for s in settings:
            size = (s["width_mm"], s["height_mm"])
            mine = [r for r in runs if (r.get("width_mm"), r.get("height_mm")) == size]
            beta_beds = sum(1 for r in mine if r.get("beta_half_jump_deg") is not None)
            shown.append({**s, "beta_beds": beta_beds if mine else None,
                          "offset": None if size == largest
                          else with_verdict(s.get("offset_from_largest"))})
        judged = {k for s in shown if s["offset"]
                  for k, v in (s["offset"].get("within_scatter") or {}).items() if v is not None}
        rows.append({
            "series": key, "command": e.get("command"), "r_over_d": e.get("r_over_d"),
            "smallest": e.get("smallest_within_scatter"),
            # A height series at one width (or a width series at one height) varies only one.
            "widths_varied": len({s["width_mm"] for s in settings}) > 1,
            "heights_varied": len({s["height_mm"] for s in settings}) > 1,
            "judged": [k for k in BOX_OBSERVABLES if k in judged],
            "unjudged": [k for k in BOX_OBSERVABLES if k not in judged],
            "settings": shown})
    return rows


def paper_scale_sizes(study):
    """The R / d of the stored paper-scale pushes: the cones at their own size (cone_scale 1)
    and the cones scaled down, each sorted and without repeats (to 4 significant digits)."""
    runs = (study.get("paper_scale") or {}).get("runs") or []

    def sizes(own):
        return sorted({float(f"{r['r_over_d']:.4g}") for r in runs
                       if r.get("r_over_d") is not None
                       and at_own_size(r) == own})

    return {"own": sizes(True), "scaled": sizes(False)}


def shortcut_rows(sleep, rates, soft):
    """One row per shortcut of a material's piles, its largest offset from the awake pours:
    sleeping grains (kind "sleep"), each faster rate ("rate", with `rate`), each softening
    ("soft", with `divisor`)."""
    rows = []
    if sleep:
        rows.append({"kind": "sleep", **largest_offset(sleep)})
    for rate in sorted({o["rate"] for o in rates}):
        rows.append({"kind": "rate", **largest_offset([o for o in rates if o["rate"] == rate])})
    for divisor in sorted({o["divisor"] for o in soft}):
        rows.append({"kind": "soft",
                     **largest_offset([o for o in soft if o["divisor"] == divisor])})
    return rows


def largest_offset(offsets):
    """The offset of largest |phi_diff_deg|, or None for none."""
    return max(offsets, key=lambda o: abs(o["phi_diff_deg"]), default=None)


def findings(study):
    by_material = runs_by_material(study)
    runs = study["runs"]
    sz_known = [r for r in runs if r["sz_found"] is not None]
    d_malt_trends = [t for m, rs in by_material.items()
                     if (t := trend(m, rs, "D_MALT")) is not None]
    return {
        "by_material": by_material,
        "d_malt_trends": d_malt_trends,
        "d_malt_common_trend": common_trend(d_malt_trends),
        "d_ts_trends": [t for m, rs in by_material.items()
                        if (t := trend(m, rs, "D_TS")) is not None],
        "d_malt_extent": extent(runs, "D_MALT"),
        "d_ts_extent": extent(runs, "D_TS"),
        "slope_extent": extent(runs, "loglog_slope"),
        "sz_found": sum(1 for r in sz_known if r["sz_found"]),
        "sz_known": len(sz_known),
        "sz_by_expectation": sz_by_expectation(runs),
        # The size of the zones found, in grains (studies analysed before conepen stored it
        # have no sz_grains: None).
        "sz_found_grains": extent([r for r in sz_known if r["sz_found"]], "sz_grains"),
        "beta_agreement": beta_agreement(runs),
        "status_counts": status_counts(runs),
        "totals": cost_totals(runs),
        "paper_scale_comparison": paper_scale_comparison(study),
        "pile_convergence": pile_convergence(study),
        "box_series": box_series(study),
        "paper_scale_sizes": paper_scale_sizes(study),
        # Materials whose K_phi is labelled a calibration rather than an evaluation of Eq. (1).
        "calibrated": [m["name"] for m in study["materials"]
                       if "calibrat" in m["K_phi_label"].lower()],
    }
