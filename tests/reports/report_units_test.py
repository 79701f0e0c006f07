#!/usr/bin/env python3
"""Unit tests of the report's parts: number formatting, the derived findings and the study
input checks, each against values worked out by hand in the comments.

Run: python3 report_units_test.py [TestClass ...]; CONEPEN_SOURCE_DIR names the source tree.
"""

import os
import pathlib
import sys
import unittest

sys.dont_write_bytecode = True
HERE = pathlib.Path(__file__).resolve().parent
SOURCE_DIR = pathlib.Path(os.environ.get("CONEPEN_SOURCE_DIR", HERE.parents[1]))
sys.path.insert(0, str(SOURCE_DIR / "reports"))

import findings  # noqa: E402
import number_format as nf  # noqa: E402
import study_input  # noqa: E402
import synthetic_study  # noqa: E402
import test_runner  # noqa: E402


class NumberFormat(unittest.TestCase):
    def test_measured_keeps_four_significant_digits(self):
        self.assertEqual(nf.measured(1.8512), "1.851")
        self.assertEqual(nf.measured(1.2), "1.200")
        self.assertEqual(nf.measured(0.0613), "0.06130")
        self.assertEqual(nf.measured(12345.6), "12350")

    def test_rounding_carries_into_the_next_decade(self):
        # 9.99996 to 4 significant digits is 10.00, not 9.9999 or 10.000.
        self.assertEqual(nf.measured(9.99996), "10.00")
        self.assertEqual(nf.measured(99999.6), "1.000\u2009\u00d7\u200910<sup>5</sup>")

    def test_large_and_small_values_use_powers_of_ten(self):
        self.assertEqual(nf.given(1.0e9), "1\u2009\u00d7\u200910<sup>9</sup>")
        self.assertEqual(nf.given(4.0e-6), "4\u2009\u00d7\u200910<sup>\u22126</sup>")
        self.assertEqual(nf.measured(2.31e6, 3), "2.31\u2009\u00d7\u200910<sup>6</sup>")

    def test_null_is_a_dash_and_minus_is_a_minus_sign(self):
        for f in (nf.measured, nf.given, nf.angle, nf.count, nf.duration):
            self.assertEqual(f(None), "\u2014")
        self.assertEqual(nf.angle(-0.84), "\u22120.8")

    def test_counts_durations_and_lists(self):
        self.assertEqual(nf.count(1234567), "1\u202f234\u202f567")
        self.assertEqual(nf.duration(12.345), "12.3\u202fs")
        self.assertEqual(nf.duration(1500), "25.0\u202fmin")  # 1500 s / 60
        self.assertEqual(nf.duration(7308), "2.03\u202fh")  # 7308 s / 3600
        self.assertEqual(nf.number_list([1.7e-3, 2.0e-3, 2.3e-3], 1e3), "1.7, 2, 2.3")
        self.assertEqual(nf.ratio_list([1, 2, 1]), "1\u202f:\u202f2\u202f:\u202f1")

    def test_output_is_escaped_markup(self):
        self.assertEqual(type(nf.measured(1.0)).__name__, "Markup")


def run(theta, value):
    return {"run": f"r{theta}", "theta_deg": theta, "D_MALT": value}


class Findings(unittest.TestCase):
    def test_trend_thresholds(self):
        # TREND_RATIO = 1.1: 1.0 -> 1.05 is no clear trend, 1.0 -> 1.2 a rise, 1.0 -> 0.8 a fall.
        flat = findings.trend("A", [run(15, 1.0), run(75, 1.05)], "D_MALT")
        rise = findings.trend("A", [run(15, 1.0), run(45, 0.9), run(75, 1.2)], "D_MALT")
        fall = findings.trend("A", [run(15, 1.0), run(75, 0.8)], "D_MALT")
        self.assertEqual(flat.direction, "no clear trend")
        self.assertEqual((rise.direction, rise.monotonic), ("rises", False))
        self.assertEqual((fall.direction, fall.monotonic), ("falls", True))

    def test_box_setting_verdict_of_an_older_study_json(self):
        # A copy of the box series without `within` gets it from within_scatter; a stored one
        # is kept as it is, even where within_scatter would say otherwise.
        def legacy(**w):
            return {"within_scatter": {"force": None, "D_MALT": None,
                                       "beta_half_jump_deg": None, "beta_ridge_deg": False, **w}}
        self.assertIs(findings.with_verdict(legacy(force=True, D_MALT=False))["within"], False)
        self.assertIs(findings.with_verdict(legacy(force=True))["within"], True)
        # Only the ridge judged (and false): it is not one of the three, so nothing is.
        self.assertIsNone(findings.with_verdict(legacy())["within"])
        stored = {**legacy(force=False), "within": True}
        self.assertIs(findings.with_verdict(stored)["within"], True)
        self.assertIsNone(findings.with_verdict(None))

    def test_box_series_names_what_its_verdicts_were_judged_on(self):
        # The reference bed found no zone by the half jump in one of its two beds, so no setting
        # has a scatter for beta: the verdicts rest on F_z and D_MALT, and the report says so.
        def setting(w, within):
            return {"width_mm": w, "height_mm": 90.0, "beds": 2,
                    "offset_from_largest": {"within_scatter": within}}
        series = {"series": {"s": {"command": "c", "r_over_d": 10.7, "runs": {
            "a": {"width_mm": 343.2, "height_mm": 90.0, "beta_half_jump_deg": 14.8},
            "b": {"width_mm": 343.2, "height_mm": 90.0, "beta_half_jump_deg": None}},
            "settings": {"w343.2_h90": setting(343.2, {}),
                         "w257.4_h90": setting(257.4, {"force": True, "D_MALT": True,
                                                       "beta_half_jump_deg": None})}}}}
        (row,) = findings.box_series({"box_series": series})
        self.assertEqual((row["judged"], row["unjudged"]),
                         (["force", "D_MALT"], ["beta_half_jump_deg"]))
        widest = row["settings"][-1]
        self.assertEqual((widest["width_mm"], widest["beta_beds"], widest["offset"]),
                         (343.2, 1, None))
        self.assertIsNone(row["settings"][0]["beta_beds"])  # its beds are not stored

    def test_paper_scale_sizes_split_own_and_scaled_cones(self):
        runs = [{"r_over_d": 21.45, "cone_scale": 1.0}, {"r_over_d": 21.45},
                {"r_over_d": 14.300715, "cone_scale": 0.6667}, {"r_over_d": 9.99999,
                                                                "cone_scale": 0.4662}]
        self.assertEqual(findings.paper_scale_sizes({"paper_scale": {"runs": runs}}),
                         {"own": [21.45], "scaled": [10.0, 14.3]})
        self.assertEqual(findings.paper_scale_sizes({}), {"own": [], "scaled": []})

    def test_common_trend_only_when_every_material_agrees(self):
        a = findings.trend("A", [run(15, 1.0), run(45, 1.5), run(75, 2.0)], "D_MALT")
        b = findings.trend("B", [run(15, 1.0), run(45, 1.3), run(75, 3.0)], "D_MALT")
        c = findings.trend("C", [run(15, 1.0), run(45, 0.9), run(75, 2.0)], "D_MALT")
        self.assertEqual(findings.common_trend([a, b]), ("rises", True, 15, 75))
        self.assertIsNone(findings.common_trend([a, c]))  # C is not monotonic
        self.assertIsNone(findings.common_trend([a]))

    def test_trend_needs_two_values(self):
        self.assertIsNone(findings.trend("A", [run(15, 1.0), run(45, None)], "D_MALT"))

    def test_totals_of_the_synthetic_study(self):
        # Particle steps: 25000 * (123456 + 234567 + 345678 + 111111 + 222222) = 2.592585e10;
        # wall time 812.5 + 1500 + 2400 + 700 + 1900 = 7312.5 s.
        study = synthetic_study.study_document()
        totals = findings.cost_totals(study["runs"])
        self.assertEqual(totals["particle_steps"], 25000 * 1037034)
        self.assertAlmostEqual(totals["wall_s"], 7312.5, places=9)
        self.assertAlmostEqual(totals["particle_steps_per_s"], 25000 * 1037034 / 7312.5,
                               places=3)

    def test_beta_agreement_counts_runs_with_an_interval(self):
        # 36.35 in [35.02, 41.47]; A-75: 36.35 in [33.1, 38.9]; the others have no CI.
        study = synthetic_study.study_document()
        self.assertEqual(findings.beta_agreement(study["runs"]), (2, 2))


class StudyInput(unittest.TestCase):
    """study_input.check_study: the schema data/schema/study.schema.json, its defaults and the
    cross-references, on the synthetic study and on copies broken one way each."""

    @classmethod
    def setUpClass(cls):
        cls.validator = study_input.load_schema()

    def refusal(self, edit):
        """The StudyInputError of the synthetic study changed by edit."""
        document = synthetic_study.study_document()
        edit(document)
        with self.assertRaises(study_input.StudyInputError) as caught:
            study_input.check_study(document, self.validator)
        return caught.exception

    def test_the_schema_is_conepens(self):
        self.assertEqual(study_input.SCHEMA_FILE,
                         (SOURCE_DIR / "data" / "schema" / "study.schema.json").resolve())

    def test_the_synthetic_study_meets_the_schema(self):
        errors = [e.message for e in self.validator.iter_errors(synthetic_study.study_document())]
        self.assertEqual(errors, [])

    def test_absent_optional_keys_take_the_schemas_defaults(self):
        document = synthetic_study.study_document()
        del document["sz_ladder"]
        study = study_input.check_study(document, self.validator)
        self.assertEqual(study["failed_runs"], [])
        self.assertIsNone(study["sz_ladder"])
        self.assertIsNone(study["runs"][0]["face_speed_q25"])  # analysed before it was measured
        self.assertEqual(study["runs"][1]["face_speed_q25"], 0.4321)  # kept
        self.assertIsNone(study["speed_error"]["rows"][0]["against"])
        self.assertEqual(study["speed_error"]["rows"][0]["description"], "")
        self.assertEqual(study["speed_error"]["noise_floor"]["pairs"][0]["settings"][0],
                         "E = 10 MPa")
        self.assertEqual(study["speed_error"]["quick_error"]["pairs"], [])
        self.assertIsNone(study["materials"][0]["dt_s"])

    def test_a_missing_key_is_named_by_its_pointer(self):
        error = self.refusal(lambda d: d["runs"][3].pop("loglog_slope"))
        self.assertEqual(error.key, "/runs/3/loglog_slope")
        self.assertIn("missing", error.problem)

    def test_numbers_reject_booleans_and_strings(self):
        for bad in (True, "1.0", [1]):
            def edit(d, bad=bad):
                d["runs"][0]["D_TS"] = bad
            error = self.refusal(edit)
            self.assertEqual(error.key, "/runs/0/D_TS")
            self.assertIn("expected number or null", error.problem)

    def test_values_out_of_range_are_refused(self):
        error = self.refusal(lambda d: d["materials"][1].update(poisson_ratio=0.7))
        self.assertEqual(error.key, "/materials/1/poisson_ratio")
        self.assertIn("0.5", error.problem)

    def test_dates_must_be_iso(self):
        self.assertEqual(self.refusal(lambda d: d.update(created="1 May 2024")).key, "/created")

    def test_unknown_keys_are_refused_where_conepen_writes_the_whole_object(self):
        error = self.refusal(lambda d: d["materials"][0].update(unknown_extra_key="x"))
        self.assertEqual(error.key, "/materials/0/unknown_extra_key")
        self.assertIn("not allowed", error.problem)
        # Runs are summaries that `conepen analyze` extends: their other keys are kept.
        study = study_input.check_study(synthetic_study.study_document(), self.validator)
        self.assertEqual(study["runs"][0]["face_grains"], 17)

    def test_a_run_names_a_listed_cone(self):
        error = self.refusal(lambda d: d["runs"][0].update(cone="cone90"))
        self.assertEqual(error.key, "/runs/0/cone")
        self.assertIn("'cone90' is not one of the cones", error.problem)

    def test_names_with_a_slash_are_escaped_in_pointers(self):
        self.assertEqual(study_input.pointer("figures", "sections", "a/b~c"),
                         "/figures/sections/a~1b~0c")


if __name__ == "__main__":
    sys.exit(test_runner.main(sys.modules[__name__], sys.argv[1:]))
