#!/usr/bin/env python3
"""Write the HTML and PDF report of a conepen study.

Usage: python3 make_report.py STUDY_DIR

Writes STUDY_DIR/report.html (its images stay beside it and are referenced relatively; the
style sheet is embedded) and STUDY_DIR/report.pdf with the same content, rendered from the
HTML with CSS paged media (WeasyPrint). Both are written to temporary names in STUDY_DIR and
renamed into place, so a reader never sees a half-written report. The charts are drawn from
the chart data of `conepen render` as SVG into STUDY_DIR/report_files/ (charts.py), which both
files show; the PDF embeds the renders as JPEG print copies at about 200 dpi of their printed
size (print_images.py, in a scratch folder removed afterwards), the HTML the originals.

Interpreter: the report needs jinja2, WeasyPrint and jsonschema (Debian: python3-jinja2,
weasyprint, python3-jsonschema). When the python3 running this script lacks them (a pyenv or
virtualenv interpreter first on PATH), the script re-runs itself once under Debian's
/usr/bin/python3.

Exit status: 0 written; 1 the report could not be written; 2 bad input (nothing written;
stderr names the file and the key's JSON pointer); 3 a Python package missing.

Input: STUDY_DIR/study.json, whose contract, key by key, is the JSON Schema
data/schema/study.schema.json (checked by study_input.py; conepen's tests check the writer
against the same file). Figure paths are relative to STUDY_DIR; a listed file that is missing
or not a PNG/JPEG becomes a visible placeholder.
"""

import os
import pathlib
import sys
import tempfile

sys.dont_write_bytecode = True  # the source tree may be read-only

from study_input import StudyInputError, load_study  # noqa: E402

HERE = pathlib.Path(__file__).resolve().parent
EXIT_BAD_INPUT = 2
EXIT_MISSING_PACKAGE = 3
DEBIAN_PYTHON = "/usr/bin/python3"  # the interpreter of the Debian packages it needs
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
    ("paper-scale", "At the paper\u2019s scale"),
    ("speed-against-error", "Speed against error"),
    ("engine-equivalence", "conepen against LIGGGHTS"),
    ("run-costs", "Run costs"),
    ("provenance", "Provenance"),
    ("appendix-runs", "Appendix: the runs"),
]


def render_html(study_dir, study, figures=None):
    """The report's HTML; `figures` as resolve_figures() returns them (drawn here when None)."""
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
    if figures is None:
        figures = resolve_figures(study_dir, study, study_file)
    return template.render(
        study=study,
        figures=figures,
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
    import shutil

    import weasyprint

    from figure_files import resolve_figures
    from print_images import print_figures

    study_file = pathlib.Path(study_dir) / "study.json"
    figures = resolve_figures(study_dir, study, study_file)  # may raise StudyInputError
    html = render_html(study_dir, study, figures)
    umask = os.umask(0)
    os.umask(umask)
    temporaries = []
    scratch = tempfile.mkdtemp(prefix=".report-print-", dir=study_dir)
    try:
        printed = render_html(study_dir, study, print_figures(study_dir, figures, scratch))
        for suffix in (".html", ".pdf"):
            handle, name = tempfile.mkstemp(prefix=".report-", suffix=suffix + ".partial",
                                            dir=study_dir)
            os.close(handle)
            temporaries.append(name)
        pathlib.Path(temporaries[0]).write_text(html, encoding="utf-8")
        base = pathlib.Path(study_dir).resolve().as_uri() + "/"
        weasyprint.HTML(string=printed, base_url=base).write_pdf(temporaries[1])
        for name, final in zip(temporaries, ("report.html", "report.pdf")):
            os.chmod(name, 0o666 & ~umask)  # mkstemp makes 0600 files
            _sync(name)  # on the disk before the rename makes it the report
            os.replace(name, pathlib.Path(study_dir) / final)
        _sync(study_dir)  # and the renames themselves
    finally:
        for name in temporaries:
            if os.path.exists(name):
                os.unlink(name)
        shutil.rmtree(scratch, ignore_errors=True)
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
        import jinja2  # noqa: F401
        import jsonschema  # noqa: F401
        import matplotlib  # noqa: F401
        import PIL  # noqa: F401
        import weasyprint  # noqa: F401
    except ImportError as error:
        rerun_with_debian_python(argv)  # returns only when that is not possible
        print(f"make_report.py: Python package '{error.name}' is missing for "
              f"{sys.executable} (Debian packages: python3-jinja2, weasyprint, "
              f"python3-jsonschema, python3-matplotlib, python3-pil)", file=sys.stderr)
        return EXIT_MISSING_PACKAGE
    try:
        study = load_study(argv[1])  # checked before anything is written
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
