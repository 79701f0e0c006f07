"""The 2-D charts of the report, drawn with matplotlib as SVG from the chart-data JSON files
that `conepen render` writes (render/chart_data.hpp): F_z against z_p (the paper's Fig. 3),
D_MALT and D_TS against Theta (Fig. 4), the sandpiles (Fig. 2), speed against error, the
engine comparison (conepen against LIGGGHTS per depth bin, one panel per law) and points with
their intervals against horizontal reference lines (beta_meas against R/d).

Every legend and key stands outside the plot area (right of it), so that nothing covers the
data; points are told apart by marker and colour, not by labels placed among them. The paper's
reference values are drawn where it states them (Iikawa & Katsuragi): phi and K_phi of Types
A-D (17.3, 25.0, 35.6, 38.6 deg; 7.3, 20.0, 103.7, 177.8), the largest D_MALT of about 10 for
blunt cones and D_TS between about 0.5 and 1.

draw_chart(data, svg_path) writes one SVG. Its text is drawn as glyph outlines (svg.fonttype
"path": WeasyPrint's SVG renderer misplaces matplotlib's <text> elements and their mathtext),
and matplotlib writes each string beside its glyphs as a comment <!-- text -->, so the SVG
still names its series and labels; each series' artist has an id (gid)
"series-<kind>-<label>", each reference of the paper one "reference-<what>".
"""

import json
import math
import os
import re
import tempfile

import matplotlib

matplotlib.use("svg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import FormatStrFormatter, LogLocator, NullFormatter  # noqa: E402

CHART_KINDS = ("force_depth", "deviation", "sandpiles", "speed_error", "equivalence",
               "intervals")

# The paper's values, by material type: phi [deg] from its sandpiles, K_phi of Eq. (1).
PAPER_PHI_DEG = {"A": 17.3, "B": 25.0, "C": 35.6, "D": 38.6}
PAPER_K_PHI = {"A": 7.3, "B": 20.0, "C": 103.7, "D": 177.8}
PAPER_D_MALT_MAX = 10.0  # "the largest value of D_MALT is about 10 for blunt cones"
PAPER_D_TS_RANGE = (0.5, 1.0)  # "the lower limit of the estimated D_TS is around 0.5"
PAPER_LINE_OFFSET_M = 1.5e-3  # the paper's flank drawn this far above the fitted one [m]

# Colours of Types A, B, C, D (others cycle): blue, green, purple, orange.
MATERIAL_COLOURS = [(0.12, 0.38, 0.72), (0.10, 0.55, 0.25), (0.50, 0.25, 0.65),
                    (0.90, 0.50, 0.05)]
MARKERS = ["o", "s", "^", "D", "v", "P", "X", "<", ">", "h"]
MALT_RED = (0.85, 0.0, 0.0)

WIDTH_IN = 7.0  # the text width of the A4 page [in]
HEIGHT_IN = 3.9
STYLE = {
    "svg.fonttype": "path",
    "svg.hashsalt": "conepen",
    "font.family": "DejaVu Sans",
    "font.size": 8.5,
    "axes.titlesize": 9.0,
    "legend.fontsize": 7.5,
    "axes.grid": True,
    "grid.color": "0.88",
    "grid.linewidth": 0.5,
}


class ChartDataError(ValueError):
    """A chart-data file that cannot be drawn (not a chart, an unknown kind, bad arrays)."""


def material_colour(material, position=0):
    if isinstance(material, str) and len(material) == 1 and "A" <= material <= "Z":
        return MATERIAL_COLOURS[(ord(material) - ord("A")) % len(MATERIAL_COLOURS)]
    return MATERIAL_COLOURS[position % len(MATERIAL_COLOURS)]


def material_of(label):
    """"B" of "Type B" or "B", else the label."""
    m = re.fullmatch(r"(?:Type )?([A-Z])(?:\b.*)?", label or "")
    return m.group(1) if m else label


def theta_shade(base, t):
    """From a light tint of `base` (t = 0, the sharpest cone) to a dark shade (t = 1)."""
    t = min(max(t, 0.0), 1.0)
    return tuple(c + 0.55 * (1 - c) + t * (0.55 * c - (c + 0.55 * (1 - c))) for c in base)


def slug(text):
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", str(text)).strip("_") or "x"


def _finite_pairs(xs, ys, positive=False):
    out = []
    for x, y in zip(xs or [], ys or []):
        if x is None or y is None or not (math.isfinite(x) and math.isfinite(y)):
            continue
        if positive and (x <= 0 or y <= 0):
            continue
        out.append((x, y))
    return [p[0] for p in out], [p[1] for p in out]


def _outside_legend(ax, handles=None, labels=None, title=None):
    if handles is None:
        handles, labels = ax.get_legend_handles_labels()
    if not handles:
        return None
    return ax.legend(handles, labels, loc="upper left", bbox_to_anchor=(1.02, 1.0),
                     borderaxespad=0.0, frameon=False, title=title,
                     title_fontproperties={"size": 7.5, "weight": "bold"})


def _plain_log_labels(axis, limits):
    """Depths as plain numbers (0.5, 2, 10) on a log axis; on one spanning less than two
    decades, which would show one or two labelled ticks, 2 and 5 of each decade too."""
    axis.set_major_formatter(FormatStrFormatter("%g"))
    lo, hi = limits
    if lo > 0 and hi / lo < 100.0:
        axis.set_minor_locator(LogLocator(subs=(2.0, 5.0)))
        axis.set_minor_formatter(FormatStrFormatter("%g"))
    else:
        axis.set_minor_formatter(NullFormatter())


def _force_depth(fig, ax, data):
    curves = [c for c in data.get("curves", []) if c.get("z_p")]
    thetas = [c["theta_deg"] for c in curves if c.get("theta_deg") is not None]
    lo, hi = (min(thetas), max(thetas)) if thetas else (0.0, 0.0)
    material = data.get("material") or ""
    base = material_colour(material)
    drawn = 0
    malt_drawn = modified_drawn = False
    # Curves with labels of their own (several pushes of one cone) differ by colour, in order.
    own = [c for c in curves if c.get("label")]
    for k, c in enumerate(sorted(curves, key=lambda c: c.get("theta_deg") or 0.0)):
        theta = c.get("theta_deg")
        t = (theta - lo) / (hi - lo) if theta is not None and hi > lo else 1.0
        z, f = _finite_pairs(c["z_p"], c["F_z"], positive=True)
        if not z:
            continue
        label = f"DEM, \u0398 = {theta:.0f}\u00b0" if theta is not None else "DEM"
        colour = theta_shade(base, t)
        if c.get("label"):
            label = c["label"]
            colour = plt.cm.tab10(k % 10) if len(own) > 1 else colour
        line, = ax.plot([1e3 * v for v in z], f, color=colour, lw=1.4, label=label)
        line.set_gid(f"series-dem-{slug(c['label'] if c.get('label') else theta)}")
        drawn += 1
        for key, style in (("malt", dict(color=MALT_RED, ls="--", lw=1.0)),
                           ("modified", dict(color="black", ls="-", lw=0.9))):
            model = c.get(key)
            if not model:
                continue
            mz, mf = _finite_pairs(model["z_p"], model["F_z"], positive=True)
            if not mz:
                continue
            first = not (malt_drawn if key == "malt" else modified_drawn)
            name = "MALT, Eq. (1)" if key == "malt" else "modified model, Eq. (7)"
            line, = ax.plot([1e3 * v for v in mz], mf, label=name if first else "_", **style)
            line.set_gid(f"series-{key}-{slug(c['label'] if c.get('label') else theta)}")
            if key == "malt":
                malt_drawn = True
            else:
                modified_drawn = True
    if drawn == 0:
        raise ChartDataError("no DEM curve has a positive point")
    ax.set_xscale("log")
    ax.set_yscale("log")
    _plain_log_labels(ax.xaxis, ax.get_xlim())
    ax.set_xlabel("z$_p$, tip depth below the surface (mm)")
    ax.set_ylabel("F$_z$ (N)")
    phi, k_phi = data.get("phi_paper_deg"), data.get("K_phi")
    notes = []
    if phi is not None and k_phi is not None:
        notes.append(f"models: \u03c6 = {phi:.1f}\u00b0, K$_\u03c6$ = {k_phi:.1f}"
                     f" ({data.get('K_phi_label') or 'K_phi'})")
    else:
        notes.append("no \u03c6: models not drawn")
    m = material_of(material)
    if m in PAPER_PHI_DEG:
        notes.append(f"paper, Type {m}: \u03c6 = {PAPER_PHI_DEG[m]:.1f}\u00b0, "
                     f"K$_\u03c6$ = {PAPER_K_PHI[m]:.1f}")
    handles, labels = ax.get_legend_handles_labels()
    order = sorted(range(len(labels)), key=lambda i: (labels[i].startswith("MALT"),
                                                      labels[i].startswith("modified"), i))
    legend = _outside_legend(ax, [handles[i] for i in order], [labels[i] for i in order])
    if legend is not None:  # the notes below the legend, outside the plot as well
        ax.add_artist(legend)
    ax.text(1.02, 0.0, "\n".join(notes), transform=ax.transAxes, ha="left", va="bottom",
            fontsize=7.0, color="0.25", gid="reference-notes")


def _deviation(fig, ax, data):
    series = data.get("series", [])
    n = 0
    for i, s in enumerate(series):
        colour = material_colour(material_of(s.get("material")), i)
        marker = MARKERS[i % len(MARKERS)]
        for key, filled in (("D_MALT", False), ("D_TS", True)):
            th, d = _finite_pairs(s.get("theta_deg"), s.get(key), positive=True)
            if not th:
                continue
            name = "D$_{MALT}$" if key == "D_MALT" else "D$_{TS}$"
            line, = ax.plot(th, d, ls=":" if not filled else "-", lw=0.8, marker=marker,
                            ms=6, color=colour, mfc=colour if filled else "white", mec=colour,
                            mew=1.3, label=f"{s.get('material')}: {name}")
            line.set_gid(f"series-{key}-{slug(s.get('material'))}")
            n += len(th)
    if n == 0:
        raise ChartDataError("no positive D_MALT or D_TS")
    ax.set_yscale("log")
    ax.axhline(1.0, color="0.3", lw=0.8, gid="reference-one")
    band = ax.axhspan(*PAPER_D_TS_RANGE, color="0.5", alpha=0.15, lw=0,
                      label="paper: D$_{TS}$ 0.5\u20131")
    band.set_gid("reference-d-ts")
    ref, = ax.plot([], [], color=MALT_RED, ls="--", lw=0.9,
                   label="paper: largest D$_{MALT}$ \u2248 10")
    ax.axhline(PAPER_D_MALT_MAX, color=MALT_RED, ls="--", lw=0.9, gid="reference-d-malt")
    ax.set_xlabel("\u0398, cone half-angle (deg)")
    ax.set_ylabel("D$_{MALT}$ (hollow), D$_{TS}$ (solid)")
    lo, hi = ax.get_ylim()
    ax.set_ylim(min(lo, 0.3), max(hi, 1.6 * PAPER_D_MALT_MAX))
    ax.set_xlim(0, 90)
    _outside_legend(ax)


def _sandpiles(fig, ax, data):
    profiles = data.get("profiles", [])
    n = 0
    for i, p in enumerate(profiles):
        colour = material_colour(p.get("material") or material_of(p.get("label")), i)
        r, h = _finite_pairs(p.get("r"), p.get("h"))
        if not r:
            continue
        line, = ax.plot([1e3 * v for v in r], [1e3 * v for v in h], ".", ms=2.0, color=colour,
                        alpha=0.6, label=p.get("label"))
        line.set_gid(f"series-profile-{slug(p.get('label'))}")
        n += 1
    if n == 0:
        raise ChartDataError("no sandpile profile has a point")
    paper_drawn = False
    for i, f in enumerate(data.get("fits", [])):
        material = f.get("material") or material_of(f.get("label"))
        colour = material_colour(material, i)
        r0, r1 = f.get("r_from"), f.get("r_to")
        if r0 is None or r1 is None or f.get("slope") is None or f.get("intercept") is None:
            continue
        xs = [r0, r1]
        ys = [f["slope"] * x + f["intercept"] for x in xs]
        line, = ax.plot([1e3 * x for x in xs], [1e3 * y for y in ys], color=colour, lw=1.6,
                        label=f.get("label"))
        line.set_gid(f"series-fit-{slug(material)}")
        if material in PAPER_PHI_DEG:
            # The paper's phi through the fit's midpoint, raised by PAPER_LINE_OFFSET_M so that
            # it stays visible where the two slopes agree.
            xm, ym = 0.5 * (r0 + r1), 0.5 * (ys[0] + ys[1]) + PAPER_LINE_OFFSET_M
            slope = -math.tan(math.radians(PAPER_PHI_DEG[material]))
            py = [ym + slope * (x - xm) for x in xs]
            line, = ax.plot([1e3 * x for x in xs], [1e3 * y for y in py], color=colour, lw=1.0,
                            ls="--")
            line.set_gid(f"reference-phi-{slug(material)}")
            paper_drawn = True
    if paper_drawn:
        ax.plot([], [], color="0.2", lw=1.0, ls="--",
                label=f"paper's \u03c6 (Types A\u2013D), {1e3 * PAPER_LINE_OFFSET_M:.1f} mm "
                      f"above the fit")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel(data.get("x_title") or "r (mm)")
    ax.set_ylabel("h, surface height (mm)")
    _outside_legend(ax)


def _speed_error(fig, ax, data):
    log_error = bool(data.get("log_error"))

    def ok(wall, err):
        return (wall is not None and err is not None and math.isfinite(wall) and wall > 0
                and math.isfinite(err) and (err > 0 or not log_error))

    points = [p for p in data.get("points", []) if ok(p.get("wall_s"), p.get("error"))]
    means = [m for m in data.get("means", []) if ok(m.get("wall_s"), m.get("error"))]
    if not points and not means:
        raise ChartDataError("no point has a positive finite wall time")
    plain = [p for p in points if not p.get("label")]
    if plain:
        line, = ax.plot([p["wall_s"] for p in plain], [p["error"] for p in plain], "o", ms=4,
                        mfc="white", mec="0.45", mew=0.9,
                        label=(data.get("points_legend") or "one run") + ", unnamed")
        line.set_gid("series-points-unnamed")
    k = 0
    for p in points:
        if not p.get("label"):
            continue
        line, = ax.plot([p["wall_s"]], [p["error"]], MARKERS[k % len(MARKERS)], ms=6,
                        color=plt.cm.tab10(k % 10), label=p["label"])
        line.set_gid(f"series-point-{slug(p['label'])}")
        k += 1
    for m in means:
        colour = plt.cm.tab10(k % 10)
        se = m.get("standard_error") or 0.0
        err = m["error"]
        lower = min(se, 0.999 * err) if log_error else se
        container = ax.errorbar([m["wall_s"]], [err], yerr=[[lower], [se]], fmt="s", ms=6,
                                color=colour, mec="black", mew=0.6, capsize=2.5, lw=0.9,
                                label=m["label"])
        container[0].set_gid(f"series-mean-{slug(m['label'])}")
        k += 1
    ax.set_xscale("log")
    if log_error:
        ax.set_yscale("log")
    ax.set_xlabel("wall time (s)")
    ax.set_ylabel(data.get("error_title") or "error")
    title = None
    if means:
        title = (f"\u25cb {data.get('points_legend') or 'one run'}\n"
                 f"\u25a0 {data.get('means_legend') or 'mean over repeats'}")
    legend = _outside_legend(ax, title=title)
    if legend is not None:
        legend._legend_box.align = "left"


def _equivalence(fig, ax, data):
    """One panel per comparison, side by side: each series' per-bin mean with a 1 SE bar, and
    the panel's mean bias in its title."""
    panels = data.get("panels", [])
    if not panels:
        raise ChartDataError("no panel")
    z = [1e3 * v for v in data["z_p"]]
    title = ax.get_title(loc="left")
    ax.remove()
    fig.set_size_inches(WIDTH_IN * 1.5, HEIGHT_IN)
    # Each panel its own force axis: the laws differ by an order of magnitude in F_z.
    axes = fig.subplots(1, len(panels))
    axes = [axes] if len(panels) == 1 else list(axes)
    if title:
        fig.suptitle(title, x=0.02, ha="left", fontsize=plt.rcParams["axes.titlesize"])
    for k, (a, panel) in enumerate(zip(axes, panels)):
        for j, series in enumerate(panel["series"]):
            shift = (j - 0.5 * (len(panel["series"]) - 1)) * 0.12  # side by side in a bin
            container = a.errorbar([v + shift for v in z], series["mean"], yerr=series["se"],
                                   fmt=MARKERS[j % len(MARKERS)], ms=4, capsize=2, lw=0.8,
                                   color=plt.cm.tab10(j), label=series["label"])
            container[0].set_gid(f"series-equivalence-{k}-{slug(series['label'])}")
        bias, se = panel.get("bias"), panel.get("bias_se")
        head = panel.get("title") or ""
        if bias is not None and se is not None:
            head += f"\nbias {100 * bias:+.1f} % \u00b1 {100 * se:.1f} %"
        a.set_title(head, loc="left", fontsize=7.5)
        a.set_xlabel("z_p (mm)")
        a.set_ylabel("F_z (N)")
        a.legend(loc="upper center", bbox_to_anchor=(0.5, -0.2), fontsize=6.5, frameon=False)
    fig.subplots_adjust(wspace=0.35)
    return axes[0]


def _item_colour(item, k):
    """A series', reference's or curve's colour: its material's where it names one, else the
    k-th of the cycle."""
    material = item.get("material")
    return material_colour(material) if material else plt.cm.tab10(k % 10)


def _intervals(fig, ax, data):
    """Each series' points with their intervals as bars (a point without one stands alone),
    series at one x set side by side; the references as dashed horizontal lines (grey, or in
    their material's colour) and the fitted curves as solid lines."""
    log_x = bool(data.get("log_x"))
    series = data.get("series", [])
    drawn = 0
    for k, s in enumerate(series):
        rows = [(x, y, lo, hi) for x, y, lo, hi in zip(s.get("x", []), s.get("y", []),
                                                       s.get("lo", []), s.get("hi", []))
                if x is not None and y is not None and math.isfinite(x) and math.isfinite(y)
                and (x > 0 or not log_x)]
        if not rows:
            continue
        # Side by side: 2 % of a decade (log) or of the unit (linear) per series.
        shift = (k - 0.5 * (len(series) - 1)) * 0.02
        xs = [x * 10 ** shift if log_x else x + shift for x, _, _, _ in rows]
        ys = [y for _, y, _, _ in rows]
        below = [y - lo if lo is not None and math.isfinite(lo) else 0.0 for _, y, lo, _ in rows]
        above = [hi - y if hi is not None and math.isfinite(hi) else 0.0 for _, y, _, hi in rows]
        container = ax.errorbar(xs, ys, yerr=[below, above], fmt=MARKERS[k % len(MARKERS)],
                                ms=5, capsize=2.5, lw=0.9, color=_item_colour(s, k),
                                label=s.get("label") or f"series {k + 1}")
        container[0].set_gid(f"series-intervals-{slug(s.get('label') or str(k))}")
        drawn += len(rows)
    if not drawn:
        raise ChartDataError("no point has a finite x and y")
    for r in data.get("references", []):
        y = r.get("y")
        if y is None or not math.isfinite(y):
            continue
        colour = material_colour(r["material"]) if r.get("material") else "0.3"
        line = ax.axhline(y, ls="--", lw=0.9, color=colour, label=r.get("label"))
        line.set_gid(f"reference-{slug(r.get('label') or 'line')}")
    for k, c in enumerate(data.get("curves", [])):
        points = [(x, y) for x, y in zip(c.get("x", []), c.get("y", []))
                  if x is not None and y is not None and math.isfinite(x) and math.isfinite(y)
                  and (x > 0 or not log_x)]
        if len(points) < 2:
            continue
        (line,) = ax.plot([x for x, _ in points], [y for _, y in points], ls="-", lw=0.9,
                          color=_item_colour(c, k), alpha=0.8, label=c.get("label"))
        line.set_gid(f"curve-{slug(c.get('label') or str(k))}")
    if log_x:
        ax.set_xscale("log")
        _plain_log_labels(ax.xaxis, ax.get_xlim())
    ax.set_xlabel(data.get("x_title") or "x")
    ax.set_ylabel(data.get("y_title") or "y")
    _outside_legend(ax)


DRAW = {"force_depth": _force_depth, "deviation": _deviation, "sandpiles": _sandpiles,
        "speed_error": _speed_error, "equivalence": _equivalence, "intervals": _intervals}


def load_chart(path, kind=None):
    """The chart-data document at `path`; ChartDataError when it is not one (of `kind`)."""
    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
    except ValueError as error:
        raise ChartDataError(f"not JSON: {error}") from None
    if not isinstance(data, dict) or data.get("chart") not in CHART_KINDS:
        raise ChartDataError("not a chart-data file (no known \"chart\" kind)")
    if kind is not None and data["chart"] != kind:
        raise ChartDataError(f"a {data['chart']} chart where a {kind} chart belongs")
    return data


def make_figure(data):
    """The matplotlib (figure, axes) of the chart-data document `data`; the caller closes it
    (plt.close) and must draw it inside plt.rc_context(STYLE)."""
    kind = data.get("chart")
    if kind not in DRAW:
        raise ChartDataError(f"unknown chart kind {kind!r}")
    fig, ax = plt.subplots(figsize=(WIDTH_IN, HEIGHT_IN))
    try:
        if data.get("title"):
            ax.set_title(data["title"], loc="left")
        # A chart of several panels replaces the axes and returns its first one.
        ax = DRAW[kind](fig, ax, data) or ax
    except (KeyError, TypeError, AttributeError) as error:
        plt.close(fig)
        raise ChartDataError(f"malformed {kind} data: {error!r}") from None
    except BaseException:
        plt.close(fig)
        raise
    return fig, ax


def draw_chart(data, svg_path, image_format="svg"):
    """Draw the chart-data document `data` into svg_path (written through a temporary name).
    Returns the SVG's (width, height) in CSS pixels (96 per inch). image_format "png" draws a
    bitmap instead (for looking at a chart), and returns None."""
    with plt.rc_context(STYLE):
        fig, _ = make_figure(data)
        try:
            directory = os.path.dirname(os.path.abspath(svg_path))
            handle, partial = tempfile.mkstemp(prefix=".chart-", suffix=".partial",
                                               dir=directory)
            os.close(handle)
            try:
                fig.savefig(partial, format=image_format, bbox_inches="tight",
                            pad_inches=0.05, metadata={"Date": None} if image_format == "svg"
                            else None, dpi=150)
                os.chmod(partial, 0o644)
                os.replace(partial, svg_path)
            finally:
                if os.path.exists(partial):
                    os.unlink(partial)
        finally:
            plt.close(fig)
    return svg_size(svg_path) if image_format == "svg" else None


def svg_size(path):
    """(width, height) in CSS pixels of an SVG written by matplotlib (sizes in pt)."""
    with open(path, encoding="utf-8") as f:
        head = f.read(2000)
    m = re.search(r'<svg[^>]*\swidth="([0-9.]+)(pt|px)?"[^>]*\sheight="([0-9.]+)(pt|px)?"', head)
    if not m:
        return None
    scale = 96.0 / 72.0 if (m.group(2) or "px") == "pt" else 1.0
    return round(float(m.group(1)) * scale), round(float(m.group(3)) * scale)
