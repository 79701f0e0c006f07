#!/usr/bin/env python3
"""Write the HTML and PDF report of a conepen study.

Usage: python3 make_report.py STUDY_DIR

Writes STUDY_DIR/report.html (its images stay beside it and are referenced relatively; the
style sheet is embedded) and STUDY_DIR/report.pdf with the same content, rendered from the
HTML with CSS paged media (WeasyPrint). Both are written to temporary names in STUDY_DIR and
renamed into place, so a reader never sees a half-written report.

Interpreter: the report needs jinja2 and WeasyPrint (Debian: python3-jinja2, weasyprint). When
the python3 running this script lacks them (a pyenv or virtualenv interpreter first on PATH),
the script re-runs itself once under Debian's /usr/bin/python3.

Exit status: 0 written; 1 the report could not be written; 2 bad input (nothing written;
stderr names the file and the key); 3 jinja2 or weasyprint missing.

Input contract: STUDY_DIR/study.json, one JSON object. "num" is a finite number or null (null
is shown as a dash), "str?" a string or null, "path" a path relative to STUDY_DIR (or null;
a listed file that is missing or not a PNG/JPEG becomes a visible placeholder). Keys not
named here are ignored; every named key is required unless marked with "?".

  name: str                  the scene name, user input (escaped in the report)
  description: str
  created: str               ISO 8601 date or date-time
  provenance: {conepen_version: str?, git_commit: str?, compiler: str?, host: str?,
               cpu: str?, threads: num, date: str?}
  materials: [ {name: str (unique), friction_grain_grain: num, friction_object_grain: num,
                rolling_chi: num, restitution: num, youngs_modulus_Pa: num,
                poisson_ratio: num, density_kg_m3: num, diameters_m: [num],
                number_ratio: [num], phi_paper_deg: num, phi_measured_deg: num,
                phi_measured_se_deg: num, K_phi: num, K_phi_label: str,
                beta_pred_deg: num, dt_s: num? (the time step of its runs)} ]
  cones: [ {name: str (unique), theta_deg: num, R_m: num} ]
  fidelity: {name: str, grain_scale: num, domain: str, youngs_modulus_Pa: num, dt_s: num,
             notes: str}
  runs: [ RUN ]
  speed_error: null | {reference: str, figure: path, command: str?,
                       rows: [ {setting: str, wall_s: num, particle_steps: num,
                                err_D_MALT: num, err_slope: num, err_beta_deg: num,
                                description: str?, against: str?, peak_overlap: num?} ],
                       quick_error?: null | SPREAD (one setting on several beds against the
                                     reference), noise_floor?: null | SPREAD (the beds of
                                     that setting against each other, pair by pair),
                       reference_noise_floor?: null | SPREAD (the reference's beds, alike),
                       quick_bias?: null | {settings: [str], reference_settings: [str],
                                     err_D_MALT: num, bias_se_mean: num, per_scene: {<scene>:
                                     {bias: num, bias_se: num, quick_mean: num,
                                     reference_mean: num}}} (the means over the beds)}
    SPREAD: {settings: [str], err_D_MALT: num, err_D_MALT_range: [num, num], err_slope: num,
             err_slope_range: null | [num, num], pairs?: [ {settings: [str, str]} ],
             worst_scene_err_D_MALT: num?}
  figures: {force_depth: {<material name>: path}, deviation: path, sandpiles: path,
            sections: {<run name>: path}, axisymmetric: {<run name>: path},
            bed_view: {<run name>: path}}
  bench: null | {particle_steps_per_s_1t: num, particle_steps_per_s_2t: num,
                 liggghts_particle_steps_per_s: num, bytes_per_grain: num,
                 speedup_2t_paired?: null | num}
  sz_ladder (optional): null | {reference: str, command: str,
                 runs: {<run name>: {grains: num, R_over_d: num, speed_m_s: num, wall_s: num,
                        by_eps: [ {eps: num, sz_grains: num, beta_meas_deg: num, beta_ci_deg:
                                   [num, num], beta_fit_points: num, beta_pred_deg: num,
                                   error_deg: num, sz_virtual_mass_factor: num?} ]}},
                 failed?: {<run name>: str (why its push stopped)}}
                 (data/reference/sz/results.json)
  failed_runs (optional, default []): [ {run: str, material: str, cone: str, reason: str} ]
                             runs that stopped with a runtime failure; listed in the summary

RUN, the run's summary (also written as STUDY_DIR/<run>/summary.json; the report reads the
copy in study.json). SI units, angles in degrees:
  {run: str (unique), material: str (a materials[].name), cone: str (a cones[].name),
   theta_deg, R_m, phi_deg, phi_measured_deg, K_phi, beta_pred_deg, D_MALT, D_TS, K_DEM,
   loglog_slope, loglog_slope_se, psi_bulk, n_particles, n_steps, wall_s,
   particle_steps_per_s, beta_meas_deg, sz_depth_m, sz_volume_m3, eps: num,
   beta_ci_deg: null | [num, num], sz_found: true | false | null, status: str,
   peak_overlap: num? (largest contact overlap of the push / smaller radius),
   f_theta: num? (the model's f(Theta)), sz_virtual_mass_factor: num? (f_SZ, the measured zone
   as virtual mass), beta_eff_deg: num? (the half-angle of that volume's cone),
   box_width_m: num? (the periodic box's width)}
"""

import os
import pathlib
import sys
import tempfile

sys.dont_write_bytecode = True  # the source tree may be read-only

from study_input import StudyInputError, load_study  # noqa: E402  (standard library only)

HERE = pathlib.Path(__file__).resolve().parent
EXIT_BAD_INPUT = 2
EXIT_MISSING_PACKAGE = 3
DEBIAN_PYTHON = "/usr/bin/python3"  # the interpreter of Debian's python3-jinja2 and weasyprint
REEXEC_MARK = "CONEPEN_REPORT_REEXEC"

# The report's sections in order: (id, title as HTML). The template renders them in this
# order and the tests check for each one.
SECTIONS = [
    ("summary", "Summary"),
    ("scene-and-materials", "Scene and materials"),
    ("angle-of-repose", "Angle of repose"),
    ("k-phi", "Coefficient K<sub>\u03c6</sub>"),
    ("resistive-force", "Resistive force"),
    ("d-malt-and-d-ts", "D<sub>MALT</sub> and D<sub>TS</sub>"),
    ("stagnant-zone", "Stagnant zone"),
    ("speed-against-error", "Speed against error"),
    ("run-costs", "Run costs"),
    ("provenance", "Provenance"),
]


def render_html(study_dir, study):
    import jinja2
    from markupsafe import Markup

    import number_format
    from figure_files import resolve_figures
    from findings import findings

    env = jinja2.Environment(loader=jinja2.FileSystemLoader(HERE / "templates"),
                             autoescape=True, undefined=jinja2.StrictUndefined,
                             trim_blocks=True, lstrip_blocks=True)
    env.filters.update(number_format.FILTERS)
    template = env.get_template("report.html.j2")
    study_file = pathlib.Path(study_dir) / "study.json"
    return template.render(
        study=study,
        figures=resolve_figures(study_dir, study, study_file),
        facts=findings(study),
        sections=[(sid, Markup(title)) for sid, title in SECTIONS],
        css=Markup((HERE / "report.css").read_text(encoding="utf-8")),
    )


def _sync(path):
    """fsync a file or a folder: what is renamed into place is on the disk first."""
    fd = os.open(path, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def write_report(study_dir, study):
    """Render both files to temporary names in study_dir, then rename them into place."""
    import weasyprint

    html = render_html(study_dir, study)  # may still raise StudyInputError (figure paths)
    umask = os.umask(0)
    os.umask(umask)
    temporaries = []
    try:
        for suffix in (".html", ".pdf"):
            handle, name = tempfile.mkstemp(prefix=".report-", suffix=suffix + ".partial",
                                            dir=study_dir)
            os.close(handle)
            temporaries.append(name)
        pathlib.Path(temporaries[0]).write_text(html, encoding="utf-8")
        base = pathlib.Path(study_dir).resolve().as_uri() + "/"
        weasyprint.HTML(string=html, base_url=base).write_pdf(temporaries[1])
        for name, final in zip(temporaries, ("report.html", "report.pdf")):
            os.chmod(name, 0o666 & ~umask)  # mkstemp makes 0600 files
            _sync(name)  # on the disk before the rename makes it the report
            os.replace(name, pathlib.Path(study_dir) / final)
        _sync(study_dir)  # and the renames themselves
    finally:
        for name in temporaries:
            if os.path.exists(name):
                os.unlink(name)
    return [pathlib.Path(study_dir) / "report.html", pathlib.Path(study_dir) / "report.pdf"]


def rerun_with_debian_python(argv):
    """Replace this process by Debian's interpreter, which has the Debian packages, when this
    one (say a pyenv or virtualenv python3 first on PATH) lacks them. Once only."""
    if os.environ.get(REEXEC_MARK) or not os.access(DEBIAN_PYTHON, os.X_OK):
        return
    if os.path.realpath(sys.executable) == os.path.realpath(DEBIAN_PYTHON):
        return
    os.environ[REEXEC_MARK] = "1"
    sys.stdout.flush()
    sys.stderr.flush()
    os.execv(DEBIAN_PYTHON, [DEBIAN_PYTHON, str(pathlib.Path(__file__).resolve()), *argv[1:]])


def main(argv):
    if len(argv) != 2:
        print("usage: make_report.py STUDY_DIR", file=sys.stderr)
        return EXIT_BAD_INPUT
    try:
        study = load_study(argv[1])  # checked before anything is imported or written
        try:
            import jinja2  # noqa: F401
            import weasyprint  # noqa: F401
        except ImportError as error:
            rerun_with_debian_python(argv)  # returns only when that is not possible
            print(f"make_report.py: Python package '{error.name}' is missing for "
                  f"{sys.executable} (Debian packages: python3-jinja2, weasyprint)",
                  file=sys.stderr)
            return EXIT_MISSING_PACKAGE
        written = write_report(argv[1], study)
    except StudyInputError as error:
        print(f"make_report.py: bad study input: {error}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except OSError as error:
        print(f"make_report.py: cannot write the report in {argv[1]}: {error}", file=sys.stderr)
        return 1
    for path in written:
        print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
