#!/usr/bin/env python3
"""Print the speed-against-error tables from data/reference/speed_error.json.

    python3 data/reference/speed_error_tables.py [--json data/reference/speed_error.json]

Reads only what make_speed_error.py stored (speed_error.json and the per-run summaries of
data/reference/speed_error/<rung>/), runs nothing, and prints three Markdown tables:

  1. every rung: its change against the rung above (the ladder file's `description`), grains,
     the wall time and particle-steps of its pushes, peak overlap, and its error against the
     reference's first bed (and, for a shortcut on the quick settings' bed, against that bed).
     A setting's repeats on the beds of seeds 2-4 share one row;
  2. the quick settings' mean D_MALT over four beds against the reference's, scene by scene;
  3. every setting's mean over its four beds against the reference's (`setting_bias`).

A bias is set in bold where it is three of its standard errors or more, as printed.

So every figure of those tables comes from the stored runs: after a rerun of the ladder, this
script prints them anew; no table is kept by hand.
"""

import argparse
import json
import math
import pathlib
import re

HERE = pathlib.Path(__file__).resolve().parent


def sig(x, digits=2):
    """x to `digits` significant figures, as plain decimals (no exponent)."""
    if x is None or not math.isfinite(x):
        return "—"
    if x == 0:
        return "0"
    places = max(0, digits - 1 - math.floor(math.log10(abs(x))))
    return f"{x:.{places}f}"


def seconds(x):
    return f"{sig(x, 2) if x < 10 else f'{x:.0f}'} s"


def power10(x):
    """3.2·10⁹"""
    e = math.floor(math.log10(x))
    m = x / 10 ** e
    if round(m, 1) >= 10:
        m, e = m / 10, e + 1
    sup = str(e).translate(str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻"))
    return f"{m:.1f}·10{sup}"


def span(xs, fmt):
    """'a–b', or 'a' when both ends print alike; 'a–b·10ⁿ' when both share the power."""
    lo, hi = fmt(min(xs)), fmt(max(xs))
    if lo == hi:
        return lo
    if "·10" in lo and lo.split("·")[1] == hi.split("·")[1]:
        return f"{lo.split('·')[0]}–{hi}"
    return f"{lo}–{hi}"


def signed(x, p):
    """+0.12, −0.03 (a minus sign, not a hyphen); +0.00 for what rounds to zero"""
    return f"{round(x, p) + 0.0:+.{p}f}".replace("-", "−")


def bold_if_resolved(text, bias, se, p=2):
    return f"**{text}**" if round(abs(bias), p) >= round(3 * round(se, p), p) else text


def run_files(rung):
    folder = HERE / "speed_error" / rung
    return [json.loads(p.read_text()) for p in sorted(folder.glob("*.json"))]


def grains(rows):
    counts = sorted({int(r["n_particles"]) for row in rows for r in run_files(row["setting"])})
    return ", ".join(f"{n:,}".replace(",", " ") for n in counts)


def scene_label(run):
    """B_cone30 -> B, 30°"""
    m = re.fullmatch(r"([A-Z])_cone(\d+)", run)
    return f"{m[1]}, {m[2]}°" if m else run


def typeset(text):
    """The ladder files' ASCII as the tables print it.

    1.5x -> 1.5×, R/d -> R/d̄, 10 x -> 10 ×."""
    text = re.sub(r"(\d)x\b", r"\1×", text)
    text = re.sub(r"(\d) x\b", r"\1 ×", text)
    return re.sub(r"\bR/d\b", "R/d̄", text)


def change(row):
    seed = re.fullmatch(r".+_seed(\d+)", row["setting"])
    text = f"the same, bed of seed {seed[1]}" if seed else typeset(row["description"])
    runs = run_files(row["setting"])
    percent = lambda v: f"{v:.0f}"
    if row.get("frozen_fraction"):
        held = [100 * r.get("frozen_grains", 0) / r["n_particles"] for r in runs]
        text += f"; {span(held, percent)} % of the grains held"
        freed = [100 * r["released_grains"] / r["frozen_grains"] for r in runs
                 if r.get("released_grains") and r.get("frozen_grains")]
        if freed:
            text += f", {span(freed, percent)} % of those released"
    if row["failed_runs"]:
        text += ": " + ", ".join(sorted(row["failed_runs"])) + " stopped at the overlap limit"
    return text


def single_row(row):
    err = sig(row["err_D_MALT"])
    if "same_bed_against" in row:
        err += f" ({sig(row['same_bed_err_D_MALT'])} against `{row['same_bed_against']}`)"
    wall = seconds(row["wall_s"])
    if row["failed_runs"]:
        wall += f" ({row['runs']} of {row['runs'] + len(row['failed_runs'])} pushes)"
    return (f"| `{row['setting']}` | {change(row)} | {grains([row])} | {wall} | "
            f"{power10(row['particle_steps'])} | {sig(row['peak_overlap'])} | "
            f"{'(reference)' if row['setting'] == row['against'] else err} | "
            f"{'' if row['setting'] == row['against'] else sig(row['err_slope'])} |")


def repeat_row(repeats):
    walls = ", ".join(seconds(r["wall_s"]).removesuffix(" s") for r in repeats) + " s"
    steps = span([r["particle_steps"] for r in repeats], power10)
    return (f"| `{repeats[0]['setting']}` … `_seed{len(repeats) + 1}` | the same, beds of seeds "
            f"2–{len(repeats) + 1} | {grains(repeats)} | {walls} | {steps} | "
            f"{span([r['peak_overlap'] for r in repeats], sig)} | "
            f"{', '.join(sig(r['err_D_MALT']) for r in repeats)} | "
            f"{', '.join(sig(r['err_slope']) for r in repeats)} |")


def rung_table(data):
    rows = {r["setting"]: r for r in data["rows"]}
    out = ["| rung | change against the rung above | grains | push wall | particle-steps | "
           "peak overlap | error of D_MALT | error of slope |",
           "|---|---|---:|---:|---:|---:|---:|---:|"]
    done = set()
    for name, row in rows.items():
        if name in done:
            continue
        repeats = [rows[f"{name}_seed{k}"] for k in (2, 3, 4) if f"{name}_seed{k}" in rows]
        out.append(single_row(row))
        done.add(name)
        if not repeats:
            continue
        # The quick settings and the reference list each bed: they are the noise floors.
        if name in ("ref", "quick"):
            out += [single_row(r) for r in repeats]
        else:
            out.append(repeat_row(repeats))
        done.update(r["setting"] for r in repeats)
    return out


def pm(mean, se, p=2, sign=False):
    return f"{signed(mean, p) if sign else f'{mean:.{p}f}'} ± {se:.{p}f}"


def quick_table(data):
    b = data["quick_bias"]
    out = ["| scene | quick, 4 beds | reference, 4 beds | quick / reference − 1 |",
           "|---|---:|---:|---:|"]
    for scene, v in b["per_scene"].items():
        bias = bold_if_resolved(pm(v["bias"], v["bias_se"], sign=True), v["bias"], v["bias_se"])
        out.append(f"| {scene_label(scene)} | {pm(v['quick_mean'], v['quick_se'])} | "
                   f"{pm(v['reference_mean'], v['reference_se'])} | {bias} |")
    return out


def setting_table(data):
    rows = {r["setting"]: r for r in data["rows"]}
    scenes = data["scenes"]
    out = ["| setting | push wall (first bed) | " + " | ".join(map(scene_label, scenes))
           + " | mean \\|bias\\| |",
           "|---|---:|" + "---:|" * len(scenes) + "---:|"]
    for sb in data["setting_bias"]:
        cells = []
        for scene in scenes:
            v = sb["per_scene"].get(scene)
            if v is None:
                cells.append("—")
                continue
            cells.append(bold_if_resolved(pm(v["bias"], v["bias_se"], sign=True), v["bias"],
                                          v["bias_se"]))
        out.append(f"| `{sb['setting']}` | {seconds(rows[sb['setting']]['wall_s'])} | "
                   + " | ".join(cells) + f" | {sig(sb['err_D_MALT'])} |")
    return out


def summary(data):
    n, r, q, b = (data[k] for k in ("noise_floor", "reference_noise_floor", "quick_error",
                                    "quick_bias"))
    pct = lambda x: f"{100 * x:.0f} %"
    return [
        f"quick settings against the reference's first bed, over {len(q['settings'])} beds: "
        f"D_MALT {pct(q['err_D_MALT'])} ({pct(q['err_D_MALT_range'][0])}–"
        f"{pct(q['err_D_MALT_range'][1])}), slope {q['err_slope']:.2f} "
        f"({q['err_slope_range'][0]:.2f}–{q['err_slope_range'][1]:.2f})",
        f"noise floor of the quick settings over {len(n['pairs'])} pairs of beds: D_MALT "
        f"{pct(n['err_D_MALT'])} "
        f"({pct(n['err_D_MALT_range'][0])}–{pct(n['err_D_MALT_range'][1])}),"
        f" worst single scene {pct(n['worst_scene_err_D_MALT'])}",
        f"the reference's own over {len(r['pairs'])} pairs: {pct(r['err_D_MALT'])} "
        f"({pct(r['err_D_MALT_range'][0])}–{pct(r['err_D_MALT_range'][1])})",
        f"quick's 4-bed mean against the reference's: |bias| {100 * b['err_D_MALT']:.1f} % on "
        f"average (each to about ±{100 * b['bias_se_mean']:.1f} %)",
        f"engine: {data['conepen'].get('git_commit')}, {data['conepen'].get('date')}, "
        f"{data['conepen'].get('threads')} threads",
    ]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--json", default=str(HERE / "speed_error.json"))
    data = json.loads(pathlib.Path(ap.parse_args().json).read_text())
    for block in (rung_table(data), quick_table(data), setting_table(data), summary(data)):
        print("\n".join(block), end="\n\n")


if __name__ == "__main__":
    main()
