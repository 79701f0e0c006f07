"""Figure files of a study: a path relative to STUDY_DIR becomes a Figure that the template
shows as an image, or as a visible placeholder note when the file is missing or unreadable.
Renders (PNG, JPEG) are shown as they are; chart data (the JSON files of `conepen render`,
render/chart_data.hpp) is drawn by charts.py into an SVG under STUDY_DIR/report_files/, at the
chart data's path with .svg for .json.

A path that is absolute or leaves STUDY_DIR is bad input (the report references its images
relatively, so it must stay valid when the study directory is moved or archived).
"""

import dataclasses
import pathlib
import struct

from study_input import StudyInputError, pointer

CHART_FOLDER = "report_files"  # the drawn charts, under STUDY_DIR

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
JPEG_SIGNATURE = b"\xff\xd8\xff"


@dataclasses.dataclass
class Figure:
    src: str | None  # path relative to STUDY_DIR, None when there is nothing to show
    width_px: int | None
    height_px: int | None
    missing: str | None  # why there is no image, shown in place of it

    @property
    def landscape(self):
        return self.width_px is None or self.width_px >= self.height_px


def _image_size(path):
    """(width, height) in pixels of a PNG or JPEG file, or None if it is neither."""
    with open(path, "rb") as f:
        head = f.read(24)
        if head.startswith(PNG_SIGNATURE) and head[12:16] == b"IHDR":
            width, height = struct.unpack(">II", head[16:24])
            return (width, height) if width and height else None
        if not head.startswith(JPEG_SIGNATURE):
            return None
        f.seek(2)
        while True:  # walk the JPEG segments to the start-of-frame marker
            marker = f.read(4)
            if len(marker) < 4 or marker[0] != 0xFF:
                return None
            length = struct.unpack(">H", marker[2:4])[0]
            if 0xC0 <= marker[1] <= 0xCF and marker[1] not in (0xC4, 0xC8, 0xCC):
                height, width = struct.unpack(">xHH", f.read(5))
                return (width, height) if width and height else None
            f.seek(length - 2, 1)


def _inside(study_dir, relative, key, study_file):
    """The file `relative` names inside STUDY_DIR; bad input when it is absolute or leaves it."""
    if relative == "" or pathlib.PurePath(relative).is_absolute():
        raise StudyInputError(study_file, key,
                              f"expected a path relative to the study directory, got '{relative}'")
    root = pathlib.Path(study_dir).resolve()
    path = (root / relative).resolve()
    if not path.is_relative_to(root):
        raise StudyInputError(study_file, key, f"path '{relative}' leaves the study directory")
    return path


def resolve_chart(study_dir, relative, key, study_file, kind):
    """The Figure of the chart data at `relative` (or None when the study has none), drawn to
    STUDY_DIR/report_files/<relative>.svg; a placeholder when it is missing or no chart."""
    import charts

    if relative is None:
        return Figure(None, None, None, "This study lists no file for this chart.")
    path = _inside(study_dir, relative, key, study_file)
    if not path.is_file():
        return Figure(None, None, None, f"Chart data {relative} is missing.")
    svg = pathlib.PurePath(CHART_FOLDER) / pathlib.PurePath(relative).with_suffix(".svg")
    out = pathlib.Path(study_dir) / svg
    try:
        data = charts.load_chart(path, kind)
        out.parent.mkdir(parents=True, exist_ok=True)
        size = charts.draw_chart(data, out)
    except OSError as error:
        return Figure(None, None, None, f"Chart data {relative} cannot be read or drawn: "
                      f"{error.strerror}.")
    except charts.ChartDataError as error:
        return Figure(None, None, None, f"Chart data {relative} cannot be drawn: {error}.")
    if size is None:
        return Figure(None, None, None, f"The chart of {relative} has no size.")
    return Figure(svg.as_posix(), size[0], size[1], None)


def resolve_figure(study_dir, relative, key, study_file):
    """The Figure for `relative` (a string from study.json, or None when the study has none)."""
    if relative is None:
        return Figure(None, None, None, "This study lists no file for this figure.")
    path = _inside(study_dir, relative, key, study_file)
    if not path.is_file():
        return Figure(None, None, None, f"Figure file {relative} is missing.")
    try:
        size = _image_size(path)
    except OSError as error:
        return Figure(None, None, None, f"Figure file {relative} cannot be read: "
                      f"{error.strerror}.")
    if size is None:
        return Figure(None, None, None, f"Figure file {relative} is not a PNG or JPEG image.")
    return Figure(pathlib.PurePath(relative).as_posix(), size[0], size[1], None)


def _check_paths(study_dir, study, study_file):
    """StudyInputError for the first figure path that is absolute or leaves STUDY_DIR."""
    figures = study["figures"]
    listed = [(pointer("figures", g), figures.get(g)) for g in ("deviation", "sandpiles")]
    for group in ("force_depth", "run_force_depth", "sections", "axisymmetric", "bed_view"):
        listed += [(pointer("figures", group, name), value)
                   for name, value in figures.get(group, {}).items()]
    for key in ("speed_error", "equivalence", "paper_scale", "piles"):
        if study.get(key) is not None:
            listed.append((pointer(key, "figure"), study[key]["figure"]))
    if study.get("paper_scale") is not None:
        listed += [(pointer("paper_scale", key), study["paper_scale"].get(key))
                   for key in ("beta_figure", "deviation_figure")]
    if study.get("paper_scale") is not None:
        listed += [(pointer("paper_scale", "maps", name), value)
                   for name, value in study["paper_scale"].get("maps", {}).items()]
    for key, value in listed:
        if value is not None:
            _inside(study_dir, value, key, study_file)


def resolve_figures(study_dir, study, study_file):
    """All figures of the study, with the layout of study['figures'] (run_force_depth: {} when
    the index has none); charts are drawn here."""
    figures = study["figures"]

    def one(group, name=None, kind=None):
        value = figures.get(group) if name is None else figures.get(group, {}).get(name)
        key = pointer("figures", group) if name is None else pointer("figures", group, name)
        if kind is not None:
            return resolve_chart(study_dir, value, key, study_file, kind)
        return resolve_figure(study_dir, value, key, study_file)

    speed = study["speed_error"]
    runs = [r["run"] for r in study["runs"]]
    _check_paths(study_dir, study, study_file)  # bad input before any chart is drawn
    return {
        "force_depth": {m["name"]: one("force_depth", m["name"], "force_depth")
                        for m in study["materials"]},
        "deviation": one("deviation", kind="deviation"),
        "sandpiles": one("sandpiles", kind="sandpiles"),
        "sections": {r: one("sections", r) for r in runs},
        "axisymmetric": {r: one("axisymmetric", r) for r in runs},
        # Bed views are optional extras: only the runs that list one are shown.
        "bed_view": {r: one("bed_view", r) for r in runs if r in figures["bed_view"]},
        "run_force_depth": {r: one("run_force_depth", r, "force_depth") for r in runs
                            if r in figures.get("run_force_depth", {})},
        "speed_error": None if speed is None else resolve_chart(
            study_dir, speed["figure"], pointer("speed_error", "figure"), study_file,
            "speed_error"),
        "equivalence": None if study.get("equivalence") is None else resolve_chart(
            study_dir, study["equivalence"]["figure"], pointer("equivalence", "figure"),
            study_file, "equivalence"),
        # The stored pushes at the paper's scale: a force chart like a material's.
        "paper_scale": None if study.get("paper_scale") is None else resolve_chart(
            study_dir, study["paper_scale"].get("figure"), pointer("paper_scale", "figure"),
            study_file, "force_depth"),
        "paper_scale_deviation": None if study.get("paper_scale") is None else resolve_chart(
            study_dir, study["paper_scale"].get("deviation_figure"),
            pointer("paper_scale", "deviation_figure"), study_file, "deviation"),
        "paper_scale_beta": None if study.get("paper_scale") is None else resolve_chart(
            study_dir, study["paper_scale"].get("beta_figure"),
            pointer("paper_scale", "beta_figure"), study_file, "intervals"),
        # phi against the pile's size, per material, with the fit of phi(N).
        "piles": None if study.get("piles") is None else resolve_chart(
            study_dir, study["piles"].get("figure"), pointer("piles", "figure"), study_file,
            "intervals"),
        # Their Fig. 5 maps, rendered by conepen render from the stored (r, z') fields.
        "paper_scale_maps": {} if study.get("paper_scale") is None else {
            name: resolve_figure(study_dir, value, pointer("paper_scale", "maps", name),
                                 study_file)
            for name, value in study["paper_scale"].get("maps", {}).items()},
    }
