"""Reading and checking STUDY_DIR/study.json against the contract in make_report.py.

Every value the report shows is checked here once, so that the template can trust the data:
a missing key, a wrong type or a dangling reference raises StudyInputError naming the file,
the key path (for example ``runs[3].D_MALT``) and what was expected. Keys the contract does
not name are ignored.
"""

import datetime
import json
import math
import pathlib


class StudyInputError(Exception):
    """Bad study input: the file, the key path and what is wrong with the value."""

    def __init__(self, file, key, problem):
        self.file = str(file)
        self.key = key
        self.problem = problem
        where = f"{self.file}: key '{key}'" if key else self.file
        super().__init__(f"{where}: {problem}")


def _kind(value):
    """The JSON name of a Python value's type, for messages."""
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "a boolean"
    if isinstance(value, (int, float)):
        return "a number"
    if isinstance(value, str):
        return "a string"
    if isinstance(value, list):
        return "an array"
    return "an object"


# Each checker takes (value, key path) and returns the value, or raises _Bad.
class _Bad(Exception):
    def __init__(self, key, problem):
        super().__init__(problem)
        self.key = key
        self.problem = problem


def text(value, key):
    if not isinstance(value, str):
        raise _Bad(key, f"expected a string, got {_kind(value)}")
    return value


def text_or_null(value, key):
    return None if value is None else text(value, key)


def number(value, key):
    """A finite number or null (null is shown as a dash)."""
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise _Bad(key, f"expected a number or null, got {_kind(value)}")
    if not math.isfinite(value):
        raise _Bad(key, f"expected a finite number, got {value}")
    return value


def flag(value, key):
    if value is not None and not isinstance(value, bool):
        raise _Bad(key, f"expected true, false or null, got {_kind(value)}")
    return value


def iso_date(value, key):
    text(value, key)
    try:
        datetime.datetime.fromisoformat(value.replace("Z", "+00:00"))
    except ValueError:
        raise _Bad(key, f"expected an ISO 8601 date such as 2024-05-01, got '{value}'") from None
    return value


def list_of(item, length=None):
    def check(value, key):
        if not isinstance(value, list):
            raise _Bad(key, f"expected an array, got {_kind(value)}")
        if length is not None and len(value) != length:
            raise _Bad(key, f"expected an array of {length} entries, got {len(value)}")
        return [item(v, f"{key}[{i}]") for i, v in enumerate(value)]

    return check


def mapping_of(item):
    """An object whose keys are names chosen by the study (materials, runs)."""

    def check(value, key):
        if not isinstance(value, dict):
            raise _Bad(key, f"expected an object, got {_kind(value)}")
        return {k: item(v, f"{key}.{k}") for k, v in value.items()}

    return check


class optional:
    """A record field that may be absent: then it takes `default`."""

    def __init__(self, item, default=None):
        self.item, self.default = item, default


def record(**fields):
    """An object with these keys, required unless wrapped in optional (extra keys are dropped)."""

    def check(value, key):
        if not isinstance(value, dict):
            raise _Bad(key, f"expected an object, got {_kind(value)}")
        out = {}
        for name, item in fields.items():
            path = f"{key}.{name}" if key else name
            if isinstance(item, optional):
                out[name] = item.item(value[name], path) if name in value else item.default
                continue
            if name not in value:
                raise _Bad(path, "missing")
            out[name] = item(value[name], path)
        return out

    return check


def or_null(item):
    return lambda value, key: None if value is None else item(value, key)


PROVENANCE = record(conepen_version=text_or_null, git_commit=text_or_null, compiler=text_or_null,
                    host=text_or_null, cpu=text_or_null, threads=number, date=text_or_null)

MATERIAL = record(name=text, friction_grain_grain=number, friction_object_grain=number,
                  rolling_chi=number, restitution=number, youngs_modulus_Pa=number,
                  poisson_ratio=number, density_kg_m3=number, diameters_m=list_of(number),
                  number_ratio=list_of(number), phi_paper_deg=number, phi_measured_deg=number,
                  phi_measured_se_deg=number, K_phi=number, K_phi_label=text,
                  beta_pred_deg=number, dt_s=optional(number))

CONE = record(name=text, theta_deg=number, R_m=number)

FIDELITY = record(name=text, grain_scale=number, domain=text, youngs_modulus_Pa=number,
                  dt_s=number, notes=text)

RUN_NUMBERS = ("theta_deg", "R_m", "phi_deg", "phi_measured_deg", "K_phi", "beta_pred_deg",
               "D_MALT", "D_TS", "K_DEM", "loglog_slope", "loglog_slope_se", "psi_bulk",
               "n_particles", "n_steps", "wall_s", "particle_steps_per_s", "beta_meas_deg",
               "sz_depth_m", "sz_volume_m3", "eps")

RUN = record(run=text, material=text, cone=text, beta_ci_deg=or_null(list_of(number, 2)),
             sz_found=flag, status=text, peak_overlap=optional(number),
             face_speed_q25=optional(number), face_speed_median=optional(number),
             sz_grains=optional(number), box_width_m=optional(number),
             f_theta=optional(number), sz_virtual_mass_factor=optional(number),
             beta_eff_deg=optional(number),
             **{k: number for k in RUN_NUMBERS})

SPEED_ERROR_ROW = record(setting=text, wall_s=number, particle_steps=number, err_D_MALT=number,
                         err_slope=number, err_beta_deg=number,
                         description=optional(text, ""), against=optional(text_or_null),
                         peak_overlap=optional(number), runs=optional(number),
                         failed_runs=optional(mapping_of(text), {}))

# One setting run on several beds: its mean error and the range over the beds (quick_error,
# against the reference), or over the pairs of beds (noise_floor, against each other).
SPREAD = record(settings=list_of(text), err_D_MALT=number, err_D_MALT_range=list_of(number, 2),
                err_slope=number, err_slope_range=or_null(list_of(number, 2)),
                pairs=optional(list_of(record(settings=list_of(text, 2))), []),
                worst_scene_err_D_MALT=optional(number))

# The means over several beds of one setting against those of the reference, scene by scene
# (quick_bias; setting_bias names the setting of each).
BIAS_FIELDS = dict(settings=list_of(text), reference_settings=list_of(text), err_D_MALT=number,
                   bias_se_mean=number,
                   per_scene=mapping_of(record(bias=number, bias_se=number, quick_mean=number,
                                               reference_mean=number)))
BIAS = record(**BIAS_FIELDS)
SETTING_BIAS = record(setting=text, **BIAS_FIELDS)

SPEED_ERROR = record(reference=text, rows=list_of(SPEED_ERROR_ROW), figure=text_or_null,
                     command=optional(text_or_null), noise_floor=optional(or_null(SPREAD)),
                     reference_noise_floor=optional(or_null(SPREAD)),
                     quick_error=optional(or_null(SPREAD)), quick_bias=optional(or_null(BIAS)),
                     setting_bias=optional(list_of(SETTING_BIAS), []))

SZ_AT_EPS = record(eps=number, sz_grains=number, beta_meas_deg=or_null(number),
                   beta_ci_deg=or_null(list_of(number, 2)), beta_fit_points=number,
                   beta_pred_deg=number, error_deg=or_null(number),
                   sz_virtual_mass_factor=optional(or_null(number)))

SZ_RUN = record(grains=number, R_over_d=number, speed_m_s=number, wall_s=or_null(number),
                by_eps=list_of(SZ_AT_EPS), face_speed_q25=optional(number),
                face_speed_median=optional(number))

SZ_LADDER = record(reference=text, command=text, runs=mapping_of(SZ_RUN),
                   failed=optional(mapping_of(text), {}))

FIGURES = record(force_depth=mapping_of(text_or_null), deviation=text_or_null,
                 sandpiles=text_or_null, sections=mapping_of(text_or_null),
                 axisymmetric=mapping_of(text_or_null), bed_view=mapping_of(text_or_null))

BENCH = record(particle_steps_per_s_1t=number, particle_steps_per_s_2t=number,
               liggghts_particle_steps_per_s=number, bytes_per_grain=number,
               speedup_2t_paired=optional(or_null(number), None))

STUDY = record(name=text, description=text, created=iso_date, provenance=PROVENANCE,
               materials=list_of(MATERIAL), cones=list_of(CONE), fidelity=FIDELITY,
               runs=list_of(RUN), speed_error=or_null(SPEED_ERROR), figures=FIGURES,
               bench=or_null(BENCH), sz_ladder=optional(or_null(SZ_LADDER)))


FAILED_RUN = record(run=text, material=text, cone=text, reason=text)
FAILED_RUNS = list_of(FAILED_RUN)


def _unique(items, field, key):
    seen = set()
    for i, item in enumerate(items):
        if item[field] in seen:
            raise _Bad(f"{key}[{i}].{field}",
                       f"'{item[field]}' appears twice; names must be unique")
        seen.add(item[field])
    return seen


def _cross_check(study):
    """Names that refer to other entries must exist: a run's material and cone, figure keys."""
    materials = _unique(study["materials"], "name", "materials")
    cones = _unique(study["cones"], "name", "cones")
    runs = _unique(study["runs"], "run", "runs")
    for i, run in enumerate(study["runs"]):
        for field, names, where in (("material", materials, "materials"),
                                    ("cone", cones, "cones")):
            if run[field] not in names:
                allowed = ", ".join(sorted(names)) or "none listed"
                raise _Bad(f"runs[{i}].{field}",
                           f"'{run[field]}' is not one of the {where} ({allowed})")
    figures = study["figures"]
    for group, names in (("force_depth", materials), ("sections", runs),
                         ("axisymmetric", runs), ("bed_view", runs)):
        for name in figures[group]:
            if name not in names:
                raise _Bad(f"figures.{group}.{name}",
                           f"'{name}' names no entry of "
                           f"{'materials' if group == 'force_depth' else 'runs'}")


def load_study(study_dir):
    """Read and check STUDY_DIR/study.json; returns the checked dictionary."""
    path = pathlib.Path(study_dir) / "study.json"
    if not pathlib.Path(study_dir).is_dir():
        raise StudyInputError(study_dir, None, "not a directory")
    try:
        raw = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise StudyInputError(path, None, "missing (a study directory holds study.json)") from None
    except (OSError, UnicodeDecodeError) as error:
        raise StudyInputError(path, None, f"cannot be read: {error}") from None
    try:
        data = json.loads(raw)
    except json.JSONDecodeError as error:
        raise StudyInputError(path, None, f"malformed JSON at line {error.lineno}, column "
                              f"{error.colno}: {error.msg}") from None
    try:
        study = STUDY(data, "")
        # Optional: runs that stopped with a runtime failure (absent in older indexes).
        study["failed_runs"] = FAILED_RUNS(data.get("failed_runs", []), "failed_runs")
        _cross_check(study)
    except _Bad as bad:
        raise StudyInputError(path, bad.key, bad.problem) from None
    return study
