#!/usr/bin/env python3
"""End-to-end tests of reports/make_report.py on a synthetic study directory (see
synthetic_study.py): the HTML's sections, escaping and values, the PDF's text and pages, and
the refusal of bad input. Needs pdftotext, pdfinfo and pdftoppm (poppler-utils).

Run: python3 make_report_test.py [TestClass ...]; CONEPEN_SOURCE_DIR names the source tree.
"""

import json
import os
import pathlib
import re
import subprocess
import sys
import tempfile
import unittest

sys.dont_write_bytecode = True

import report_html  # noqa: E402
import synthetic_study  # noqa: E402
import test_runner  # noqa: E402
from png_codec import read_png  # noqa: E402

HERE = pathlib.Path(__file__).resolve().parent
SOURCE_DIR = pathlib.Path(os.environ.get("CONEPEN_SOURCE_DIR", HERE.parents[1]))
MAKE_REPORT = SOURCE_DIR / "reports" / "make_report.py"

# The sections the issue asks for, in order, as (id, title as plain text).
SECTIONS = [
    ("summary", "Summary"),
    ("scene-and-materials", "Scene and materials"),
    ("angle-of-repose", "Angle of repose"),
    ("k-phi", "Coefficient K\u03c6"),
    ("resistive-force", "Resistive force"),
    ("d-malt-and-d-ts", "DMALT and DTS"),
    ("stagnant-zone", "Stagnant zone"),
    ("paper-scale", "At the paper\u2019s scale"),
    ("speed-against-error", "Speed against error"),
    ("engine-equivalence", "conepen against LIGGGHTS"),
    ("run-costs", "Run costs"),
    ("provenance", "Provenance"),
    ("appendix-runs", "Appendix: the runs"),
]


def make_report(study_dir):
    return subprocess.run([sys.executable, str(MAKE_REPORT), str(study_dir)],
                          capture_output=True, text=True, timeout=300)


def listing(directory):
    """Every file under directory with its size and modification time."""
    return sorted((str(p.relative_to(directory)), p.stat().st_size, p.stat().st_mtime_ns)
                  for p in pathlib.Path(directory).rglob("*"))


class ReportFixture(unittest.TestCase):
    """Writes the synthetic study (optionally changed by `edit`) and makes its report once."""

    edit = None

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory(prefix="conepen-report-test-")
        cls.study_dir = pathlib.Path(cls.tmp.name) / "study"
        cls.study_dir.mkdir()
        document = synthetic_study.study_document()
        if cls.edit:
            cls.edit(document)
        cls.document = synthetic_study.write_study(cls.study_dir, document)
        cls.result = make_report(cls.study_dir)
        if cls.result.returncode != 0:
            raise AssertionError(f"make_report.py exited {cls.result.returncode}:\n"
                                 f"{cls.result.stderr}")
        cls.html = (cls.study_dir / "report.html").read_text(encoding="utf-8")
        cls.sections = report_html.read_sections(cls.html)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()


class HtmlReport(ReportFixture):
    def test_every_section_in_order_with_its_title(self):
        self.assertEqual([(s.id, s.title) for s in self.sections.values()], SECTIONS)

    def test_scene_name_is_escaped(self):
        self.assertNotIn("<script>", self.html)
        self.assertIn("&lt;script&gt;alert(1)&lt;/script&gt; &amp; quick", self.html)

    def test_values_of_a_run_appear_in_its_rows(self):
        # Run A-45 of synthetic_study: D_MALT 1.8512, D_TS 1.3377 (4 significant digits),
        # beta_meas 38.21 and CI [35.02, 41.47] (angles to 0.1 deg), 234567 particles,
        # 1500 s of wall time, K_DEM = 1.8512 * 7.3 = 13.514, R = 42.9 mm.
        d = self.sections["d-malt-and-d-ts"].row("Run", "A-45")
        self.assertEqual((d["DMALT [–]"], d["DTS [–]"], d["R [mm]"]),
                         ("1.851", "1.338", "42.9"))
        sz = self.sections["stagnant-zone"].row("Run", "A-45")
        self.assertEqual((sz["βmeas [deg]"], sz["CI of βmeas [deg]"], sz["SZ"]),
                         ("38.2", "35.0 – 41.5", "attached SZ"))
        cost = self.sections["run-costs"].row("Run", "A-45")
        self.assertEqual((cost["Box [mm]"], cost["Particles [–]"], cost["Wall time"]),
                         ("300", "234 567", "25.0 min"))
        self.assertEqual(self.sections["run-costs"].row("Run", "B-75")["Box [mm]"], "—")
        force = self.sections["resistive-force"].row("Run", "A-45")
        self.assertEqual(force["KDEM [–]"], "13.51")

    def test_paper_scale_pushes_have_a_row_each(self):
        # synthetic_study.paper_scale_entry: the awake push's D_MALT 3.338, its push 6218.3 s,
        # beta by eps 63.75 (46.53 - 68.36); the sleeping push's eps fit found none and its
        # shear ridge ran outward (-12.79): no zone.
        section = self.sections["paper-scale"]
        awake = section.row("Push", "B_cone75_300x80mm_awake_s1")
        self.assertEqual((awake["DMALT [–]"], awake["Push [min]"], awake["Asleep [%]"]),
                         ("3.34", "104", "0"))
        zone = section.row("Push, zone", "B_cone75_300x80mm_awake_s1")
        self.assertEqual(zone["β, ε = 0.1 [deg]"], "63.8 (46.5 – 68.4)")
        self.assertEqual(zone["β, half jump [deg]"], "33.7 (30.5 – 36.8)")
        self.assertEqual(section.row("Push", "B_cone75_300x80mm_sleep_s1")["Asleep [%]"], "63.8")
        self.assertEqual(
            section.row("Push, zone", "B_cone75_300x80mm_sleep_s1")["β, ε = 0.1 [deg]"],
            "— (too few flank points)")
        self.assertEqual(
            section.row("Push, zone", "B_cone75_300x80mm_sleep_s1")["β, shear ridge [deg]"],
            "\u221212.8 (\u221230.5 – \u22120.9), no zone")
        self.assertEqual(zone["β, shear ridge [deg]"], "56.4 (49.5 – 61.1)")
        self.assertIn("export_paper_scale.py --index", section.text)
        # The sizes in the lead are the stored pushes' own.
        self.assertIn("at their own size (stored so far: R / d̄ = 21.45)", section.text)
        self.assertEqual(awake["R / d̄ [–]"], "21.45")
        self.assertEqual(awake["Box [mm]"], "300")
        self.assertEqual(section.images, ["report_files/figures/paper_scale.svg",
                                          "report_files/figures/paper_scale_deviation.svg",
                                          "report_files/figures/paper_scale_beta.svg",
                                          "figures/paper_scale/B_cone75_300x80mm_awake_s1.png",
                                          "report_files/figures/piles.svg"])
        self.assertIn("Fig. 5 at the paper’s scale, push B_cone75_300x80mm_awake_s1",
                      section.text)

    def test_phi_at_convergence_per_material(self):
        # synthetic_study.piles_entry: Type C's phi_inf 34.62 +- 0.41 over three sizes (the
        # paper's 35.6: -0.98), beta_pred 45 - 34.62 / 2 = 27.69; its 16000-grain pour 33.0 +-
        # 0.3; sleeping - awake -0.6 +- 0.64 at 1000 and +0.5 +- 0.46 at 4000 (the larger
        # offset is given); the 32-grain pour 1.2 +- 0.57 above the 8-grain ones at 2000. Type B
        # has sleeping pours to 4000 grains (the largest shown as such), no fit at Table 1's
        # stiffness, and softer grains (E / 30) fitted to 27.2 +- 0.3 over three sizes to
        # 32000, 0.3 +- 0.57 above its awake pours at 1000: beta_pred 45 - 27.2 / 2 = 31.4 from
        # that fit, said so.
        section = self.sections["paper-scale"]
        c = section.row("Material", "C")
        self.assertEqual((c["φ∞ [deg]"], c["φ∞ − paper [deg]"], c["βpred, φ∞ [deg]"]),
                         ("34.6 ± 0.4", "−1.0", "27.7"))
        self.assertEqual((c["Largest pile [grains]"], c["φ there [deg]"]),
                         ("16 000", "33.0 ± 0.3 (1)"))
        # One row per shortcut, each its largest offset (Type C's sleeping pours: -0.6 at 1000,
        # not +0.5 at 4000); Type B's softer grains are a shortcut too.
        self.assertEqual(section.table_with("Material, shortcut")[1:],
                         [["B", "E / 30", "0.3 ± 0.6", "1 000"],
                          ["C", "sleeping grains", "−0.6 ± 0.6", "1 000"],
                          ["C", "16 grains per √(d/g)", "0.3 ± 0.6", "2 000"],
                          ["C", "32 grains per √(d/g)", "1.2 ± 0.6", "2 000"]])
        self.assertEqual(c["βpred, paper φ [deg]"], "27.2")
        b = section.row("Material", "B")
        self.assertEqual(b["φ∞ [deg]"], "— (fewer than three sizes)")
        self.assertEqual((b["Largest pile [grains]"], b["φ there [deg]"]),
                         ("4 000", "25.5 ± 0.5 (3, sleeping)"))
        self.assertEqual(b["Sizes fitted [–]"], "—")
        self.assertEqual(b["βpred, φ∞ [deg]"], "31.4(E / 30)")  # the source below a <br>
        soft = section.row("Material, softer grains", "B")
        self.assertEqual((soft["E / F [–]"], soft["φ∞ [deg]"], soft["Sizes fitted [–]"],
                          soft["Largest pile [grains]"], soft["χ²red [–]"],
                          soft["Largest offset [deg]"], soft["Within 2 SE"]),
                         ("30", "27.2 ± 0.3", "3", "32 000", "0.80", "0.3 ± 0.6 at 1 000",
                          "yes"))
        with self.assertRaises(AssertionError):  # Type C has no softened pours
            section.row("Material, softer grains", "C")
        self.assertIn("make_piles.py --materials B,C", section.text)
        # Type C has phi at convergence, so the paper-scale beta is read against it.
        self.assertIn("βmeas above is to be read against the second", section.text)

    def test_box_series_judges_each_setting_against_the_scatter_between_beds(self):
        # synthetic_study.box_series_entry: the narrow box within its scatter, the shallow bed
        # outside it (F_z 31 % against 12 %), the widest and deepest the reference.
        section = self.sections["paper-scale"]
        head = "cone60_grains2: W × H [mm]"
        narrow = section.row(head, "214.5 × 90")
        self.assertEqual((narrow["W / 2R [–]"], narrow["Grains [–]"], narrow["Beds [–]"]),
                         ("2.5", "71 721", "2"))
        self.assertEqual((narrow["Fz offset (scatter) [%]"], narrow["DMALT offset (2 SE) [%]"],
                          narrow["β offset (2 SE) [deg]"], narrow["Within"]),
                         ("9.0 (17)", "−2.1 (2.5)", "1.6 (4.2)", "yes"))
        shallow = section.row(head, "343.2 × 50")
        self.assertEqual((shallow["Fz offset (scatter) [%]"], shallow["Within"]),
                         ("31 (12)", "no"))
        self.assertEqual(section.row(head, "343.2 × 90")["Fz offset (scatter) [%]"],
                         "reference")
        self.assertIn("W ≥ 214.5 mm is enough; H ≥ 70 mm is enough", section.text)
        self.assertIn("make_box_series.py --cone cone60", section.text)
        # A series at one width says so, instead of that no narrower box was enough.
        depth = "cone60_grains2_depth: W × H [mm]"
        self.assertEqual(section.row(depth, "257.4 × 110")["Within"], "yes")
        # One bed: no scatter to judge against, so no verdict either way.
        self.assertEqual(section.row(depth, "257.4 × 90")["Within"], "—")
        self.assertEqual(section.row(depth, "257.4 × 130")["Fz offset (scatter) [%]"],
                         "reference")
        self.assertIn("the width is not varied; H ≥ 110 mm is enough, judged on Fz, DMALT, "
                      "β by the half jump.", section.text)
        # Of the 110 mm setting's two beds, one found no zone by the half jump.
        self.assertEqual(section.row(depth, "257.4 × 110")["β, half jump [deg]"], "16.0 (1 bed)")
        # A series stopped before its first summary is named with its runs, not left out.
        self.assertIn("cone45_grains2_depth: 2 runs stored, not yet summarised", section.text)

    def test_study_runs_against_the_paper_scale(self):
        # B-75 (D_MALT 5.5, slope 2.917, no D_TS) against the awake push only (D_MALT 3.338,
        # slope 2.48): +64.8 % and +0.437; the sleeping push is not the reference.
        row = self.sections["paper-scale"].row("Run against the paper’s scale", "B-75")
        self.assertEqual((row["DMALT [–]"], row["DMALT, paper scale [–]"],
                          row["Error of DMALT [%]"]), ("5.50", "3.34", "64.8"))
        self.assertEqual((row["DTS [–]"], row["Error of DTS [%]"]), ("—", "—"))
        self.assertEqual((row["Slope [–]"], row["Slope difference [–]"]), ("2.92", "0.44"))
        self.assertEqual(row["Pushes [–]"], "1")

    def test_null_values_show_a_dash(self):
        self.assertEqual(self.sections["d-malt-and-d-ts"].row("Run", "B-75")["DTS [–]"], "—")

    def test_face_layer_speeds_appear_where_measured(self):
        section = self.sections["stagnant-zone"]
        a45 = section.row("Run", "A-45")
        self.assertEqual((a45["face layer, quartile [–]"], a45["face layer, median [–]"]),
                         ("0.43", "0.68"))
        self.assertEqual(section.row("Run", "A-15")["face layer, median [–]"], "—")

    def test_virtual_mass_of_the_zone_stands_beside_the_models(self):
        section = self.sections["stagnant-zone"]
        a45 = section.row("Run", "A-45")
        self.assertEqual((a45["fSZ [–]"], a45["f(Θ) [–]"], a45["βeff [deg]"]),
                         ("1.23", "1.36", "39.0"))
        # Runs without the keys (older summaries) show a dash.
        self.assertEqual(section.row("Run", "A-15")["fSZ [–]"], "—")

    def test_no_attached_sz_is_stated_plainly(self):
        section = self.sections["stagnant-zone"]
        self.assertEqual(section.row("Run", "A-15")["SZ"], "no attached SZ")
        self.assertIn("Run A-15 — material A, Θ = 15°: no attached SZ",
                      self.sections["appendix-runs"].text)

    def test_calibrated_k_phi_says_calibration(self):
        section = self.sections["k-phi"]
        row = section.row("Material", "A")
        self.assertIn("calibration", row["How Kφ was obtained"])
        self.assertIn("Kφ of material A is a calibration", section.text)
        self.assertNotIn("B is a calibration", section.text)

    def test_summary_sets_the_zones_virtual_mass_against_the_model(self):
        # Only A-45 of the blunt runs carries the keys: f_SZ 1.2345, f(Theta) 1.3586.
        self.assertIn("make the penetrating body fSZ = 1.2 times the buried cone, where the "
                      "model’s f(Θ) is 1.4.", self.sections["summary"].text)

    def test_summary_states_the_measured_trend(self):
        # A: D_MALT 1.0234 -> 1.8512 -> 6.4075 with Theta 15 -> 45 -> 75 (3 significant digits).
        text = self.sections["summary"].text
        self.assertIn("For material A, DMALT rises monotonically with Θ, from 1.02 at Θ = 15° "
                      "to 6.41 at 75°", text)
        self.assertIn("DTS lies between 0.712 (run A-75) and 1.34 (run A-45) over 4 runs", text)
        self.assertIn("attached stagnant zone was found in 2 of 4 runs (2 of the 2 whose cone is "
                      "blunter than βpred, where the paper expects one, and 0 of the 2 sharper "
                      "ones); the zones found hold 412–1207 grains", text)
        # carry face-layer speeds, the sharp runs none.
        self.assertIn("grains on the face move with a median |v − vcone| / |vcone| of "
                      "0.60–0.68 (0: riding", text)

    def test_missing_figure_is_a_visible_placeholder(self):
        section = self.sections["resistive-force"]
        self.assertIn("Chart data figures/force_depth_B.json is missing.", section.placeholders)
        self.assertEqual(section.images, ["report_files/figures/force_depth_A.svg"])
        self.assertEqual(self.sections["angle-of-repose"].images, [])  # sandpiles: null

    def test_images_are_relative_and_exist(self):
        images = [src for s in self.sections.values() for src in s.images]
        charts = ["report_files/" + c.replace(".json", ".svg") for c in synthetic_study.CHARTS]
        self.assertEqual(sorted(images), sorted(synthetic_study.DRAWN + charts))
        for src in images:
            self.assertFalse(os.path.isabs(src), src)
            self.assertTrue((self.study_dir / src).is_file(), src)

    def test_engine_comparison_table_and_chart(self):
        section = self.sections["engine-equivalence"]
        row = section.row("Comparison",
                          "conepen / LIGGGHTS 3.8, rolling epsd3, tangential liggghts")
        self.assertEqual(row["Mean bias [%]"], "2.0")
        self.assertEqual(row["Standard error [%]"], "3.0")
        self.assertIn("make_equivalence.py", section.text)
        self.assertIn("report_files/figures/equivalence.svg", section.images)

    def test_speed_error_table_present(self):
        row = self.sections["speed-against-error"].row("Setting", "E = 10 MPa")
        self.assertEqual(row["Error of DMALT [–]"], "0.0613")
        self.assertEqual(row["Peak overlap [–]"], "0.0412")
        self.assertEqual(row["Against"], "reference")
        # Optional keys: a row without peak_overlap shows a dash; "against" names the setting.
        other = self.sections["speed-against-error"].row("Setting", "grain scale 2.5")
        self.assertEqual(other["Against"], "E = 10 MPa")
        self.assertEqual(other["Peak overlap [–]"], "—")
        # A setting with a stopped run counts its finished runs and names the stopped one.
        self.assertEqual(row["Runs [–]"], "4")
        self.assertEqual(other["Runs [–]"], "3 of 4")
        self.assertIn("grain scale 2.5, C-75: unstable at step 900: overlap 15 %",
                      self.sections["speed-against-error"].text)

    def test_noise_floor_and_spread_over_beds_stated(self):
        text = self.sections["speed-against-error"].text
        self.assertIn("Run on 2 beds (E = 10 MPa, E = 10 MPa, seed 2)", text)
        self.assertIn("0.0871 in DMALT on average (0.0613–0.113 from bed to bed)", text)
        self.assertIn("by 0.0542 in DMALT on average over 1 pair (0.0542–0.0542", text)
        self.assertIn("0.222 for the worst single scene", text)
        self.assertIn("noise floor", text)
        self.assertIn("The reference’s own 2 beds differ by 0.0311 pair by pair", text)
        self.assertIn("the two means differ by 0.0733 in DMALT on average over the scenes "
                      "(A-45 +0.07 ± 0.04; ± one standard error of the means)", text)

    def test_bias_of_each_setting_over_its_beds_tabulated(self):
        row = self.sections["speed-against-error"].row("Setting on several beds",
                                                       "grain scale 2.5")
        self.assertEqual(row["Beds [–]"], "3")
        self.assertEqual(row["Mean |bias| of DMALT [–]"], "0.215")
        self.assertEqual(row["Mean standard error [–]"], "0.0512")
        self.assertEqual(row["Bias per scene"], "A-45 -0.21 ± 0.05")
        # The Pareto plot's caption says what its squares and bars are.
        self.assertIn("Squares: a setting’s beds averaged against the reference’s",
                      self.sections["speed-against-error"].text)

    def test_sz_ladder_table_present(self):
        text = self.sections["speed-against-error"].text
        self.assertIn("compared with that of B_ref at the same ε", text)
        self.assertIn("B_fast: 49 384 grains", text)
        self.assertIn("31.3–62.7", text)  # the reference's interval at ε = 0.4
        self.assertIn("47.2", text)
        self.assertIn("7.2", text)         # |β − β_ref| of the fast run
        # The reference's face layer; B_fast, without one, says nothing of it.
        self.assertIn("face layer 0.35 (quartile), 0.47 (median)", text)
        self.assertEqual(text.count("(quartile)"), 1)
        self.assertIn("python3 data/reference/make_sz.py", text)
        # The cones' sizes from the runs, and the rung that stopped, with its reason.
        self.assertIn("On cones 10 grains in radius, pushed past burial", text)
        self.assertIn("D_jam: unstable at step 100641", text)
        self.assertIn("2.47", text)  # the reference's f_SZ at eps = 0.4

    def test_benchmark_states_both_speed_ups(self):
        costs = self.sections["run-costs"]
        header = "Measure"  # the benchmark table's first column
        self.assertEqual(costs.row(header, "conepen, 2 threads [particle steps/s]")["Value"],
                         "4.12 × 106")  # 10 and a superscript 6, as text
        whole = "Speed-up of 2 threads, whole pushes (ratio of the medians) [–]"
        self.assertEqual(costs.row(header, whole)["Value"], "1.78")
        paired = ("Speed-up of 2 threads, alternating 1- and 2-thread segments of one push "
                  "(median) [–]")
        self.assertEqual(costs.row(header, paired)["Value"], "1.83")

    def test_no_temporary_files_are_left(self):
        leftovers = [p.name for p in self.study_dir.iterdir() if p.name.startswith(".report-")]
        self.assertEqual(leftovers, [])


def _without_speed_error(document):
    document["speed_error"] = None
    document["sz_ladder"] = None


class HtmlReportWithoutSpeedError(ReportFixture):
    edit = _without_speed_error

    def test_says_the_study_has_none(self):
        section = self.sections["speed-against-error"]
        self.assertEqual(section.text, "This study has no speed-against-error comparison.")
        self.assertEqual(section.tables, [])


def _stiffness_by_material(document):
    """Material B keeps a stiffer E, and so its own time step: the study shares neither."""
    document["fidelity"]["youngs_modulus_Pa"] = None
    document["fidelity"]["dt_s"] = None
    for m, (e, dt) in zip(document["materials"], [(1.0e7, 2.0e-5), (1.0e9, 2.5e-6)]):
        m["youngs_modulus_Pa"], m["dt_s"] = e, dt


class HtmlReportOfAStudyWhoseStiffnessDiffersByMaterial(ReportFixture):
    edit = _stiffness_by_material

    def test_fidelity_gives_each_materials_e_and_time_step(self):
        section = self.sections["scene-and-materials"]
        self.assertTrue(section.row("Setting", "Young’s modulus E [Pa]")["Value"]
                        .startswith("per material: A "))
        dt = section.row("Setting", "Time step Δt [s]")["Value"]
        self.assertTrue(dt.startswith("per material: A "), dt)
        self.assertIn(", B ", dt)
        self.assertNotIn("—", dt)


RUN_NAME = 'B&<i>15"'


def _rename_run(document):
    """Run B-15 gets a name with markup and quotes (its files stay where they are)."""
    for run in document["runs"]:
        if run["run"] == "B-15":
            run["run"] = RUN_NAME
    sections = document["figures"]["sections"]
    sections[RUN_NAME] = sections.pop("B-15")


class HtmlReportWithMarkupInARunName(ReportFixture):
    edit = _rename_run

    def test_run_name_is_escaped_in_tables_headings_and_captions(self):
        self.assertNotIn("<i>", self.html)
        self.assertIn("B&amp;&lt;i&gt;15&#34;", self.html)
        self.assertEqual(self.sections["stagnant-zone"].row("Run", RUN_NAME)["SZ"],
                         "no attached SZ")
        section = self.sections["appendix-runs"]
        self.assertIn(f"Run {RUN_NAME} — material B, Θ = 15°: no attached SZ", section.text)
        self.assertIn(f"Velocity section of run {RUN_NAME}:", section.text)
        self.assertIn("B-15/section.png", section.images)


def _no_runs(document):
    document["runs"] = []
    for group in ("sections", "axisymmetric", "bed_view", "run_force_depth"):
        document["figures"][group] = {}


class HtmlReportOfAStudyWithoutRuns(ReportFixture):
    edit = _no_runs

    def test_every_section_is_still_there(self):
        self.assertEqual([(s.id, s.title) for s in self.sections.values()], SECTIONS)
        self.assertIn("(0 runs)", self.sections["summary"].text)
        self.assertIn("No run has a value of DTS.", self.sections["summary"].text)
        self.assertEqual(self.sections["run-costs"].row("Run", "Total, 0 runs")["Wall time"], "—")


def _pdf_text(pdf):
    run = subprocess.run(["pdftotext", "-layout", str(pdf), "-"], capture_output=True,
                         text=True, check=True)
    return report_html.squash(run.stdout)


def _page_count(pdf):
    info = subprocess.run(["pdfinfo", str(pdf)], capture_output=True, text=True, check=True)
    return int(re.search(r"^Pages:\s+(\d+)", info.stdout, re.M).group(1))


class PdfReport(ReportFixture):
    def test_text_has_every_section_title_and_page_numbers(self):
        text = _pdf_text(self.study_dir / "report.pdf")
        for _, title in SECTIONS:
            self.assertIn(title, text)
        pages = _page_count(self.study_dir / "report.pdf")
        self.assertIn(f"page 1 of {pages}", text)
        self.assertIn(f"page {pages} of {pages}", text)

    def test_text_has_the_values_of_the_html(self):
        text = _pdf_text(self.study_dir / "report.pdf")
        for value in ("<script>alert(1)</script> & quick", "no attached SZ", "1.851", "1.338",
                      "35.0 – 41.5", "234 567", "calibration through the paper's four K_phi",
                      "Chart data figures/force_depth_B.json is missing."):
            self.assertIn(value, text)

    def test_pages_are_not_blank(self):
        # At 40 dpi an A4 page is 331 x 468 px. Only the body is examined: the margins (18 mm
        # top, 20 mm bottom = 28 and 31 px) hold the running header and the page number,
        # which every page has. A blank body is one colour; one line of 9.5 pt text covers
        # about 5 px x 250 px at a third ink, ~0.3 % of the body's 331 x 409 px, so a body
        # with less than 0.1 % of its pixels off the background colour counts as blank.
        out = pathlib.Path(self.tmp.name) / "pages"
        out.mkdir()
        subprocess.run(["pdftoppm", "-r", "40", "-png", str(self.study_dir / "report.pdf"),
                        str(out / "page")], check=True)
        pages = sorted(out.glob("page-*.png"))
        self.assertEqual(len(pages), _page_count(self.study_dir / "report.pdf"))
        for page in pages:
            width, height, channels, rows = read_png(page)
            top, bottom = round(18 / 25.4 * 40), height - round(20 / 25.4 * 40)
            grey = [sum(row[i:i + 3]) // 3 if channels >= 3 else row[i]
                    for row in rows[top:bottom] for i in range(0, width * channels, channels)]
            background = max(set(grey), key=grey.count)
            off = sum(1 for g in grey if abs(g - background) > 32) / len(grey)
            print(f"{page.name}: {off:.2%} of the body off the background")
            self.assertGreater(len(set(grey)), 1, page.name)
            self.assertGreater(off, 0.001, page.name)

    def test_nothing_runs_into_the_right_margin(self):
        # The right margin is 16 mm (report.css, @page); the running header's right half ends
        # at its inner edge too. A table wider than the text (an eleven-column table whose
        # headers do not wrap) spills into it, and WeasyPrint clips it at the paper's edge,
        # so the outer 12 mm (19 px at 40 dpi), between the top and bottom margins, must be
        # background on every page.
        out = pathlib.Path(self.tmp.name) / "margin"
        out.mkdir()
        subprocess.run(["pdftoppm", "-r", "40", "-png", str(self.study_dir / "report.pdf"),
                        str(out / "page")], check=True)
        for page in sorted(out.glob("page-*.png")):
            width, height, channels, rows = read_png(page)
            top, bottom = round(18 / 25.4 * 40), height - round(20 / 25.4 * 40)
            strip = width - round(12 / 25.4 * 40)
            ink = sum(1 for row in rows[top:bottom]
                      for i in range(strip * channels, width * channels, channels)
                      if row[i] < 200)
            self.assertEqual(ink, 0, f"{page.name}: {ink} px of ink in the right margin")


class BadInput(unittest.TestCase):
    """Each case breaks the synthetic study one way: exit status 2 (3 for missing packages), a
    message naming the file and the key, and the directory left exactly as it was (an old
    report included)."""

    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="conepen-report-bad-")
        self.study_dir = pathlib.Path(self.tmp.name) / "study"
        self.study_dir.mkdir()
        self.document = synthetic_study.write_study(self.study_dir)
        (self.study_dir / "report.html").write_text("previous report")

    def tearDown(self):
        self.tmp.cleanup()

    def write(self, document):
        (self.study_dir / "study.json").write_text(json.dumps(document))

    def assert_refused(self, *needles):
        before = listing(self.study_dir)
        result = make_report(self.study_dir)
        self.assertEqual(result.returncode, 2, result.stderr)
        for needle in ("study.json",) + needles:
            self.assertIn(needle, result.stderr)
        self.assertEqual(listing(self.study_dir), before)
        self.assertEqual((self.study_dir / "report.html").read_text(), "previous report")

    def test_missing_study_json(self):
        (self.study_dir / "study.json").unlink()
        self.assert_refused("missing")

    def test_malformed_json(self):
        text = (self.study_dir / "study.json").read_text()
        (self.study_dir / "study.json").write_text(text[: len(text) // 2])
        self.assert_refused("malformed JSON", "line")

    def test_missing_top_level_key(self):
        del self.document["provenance"]
        self.write(self.document)
        self.assert_refused("'/provenance'", "missing")

    def test_missing_run_key(self):
        del self.document["runs"][1]["D_MALT"]
        self.write(self.document)
        self.assert_refused("'/runs/1/D_MALT'", "missing")

    def test_wrong_type(self):
        self.document["runs"][0]["D_TS"] = "1.0"
        self.write(self.document)
        self.assert_refused("'/runs/0/D_TS'", "expected number or null", '("1.0")')

    def test_unknown_top_level_key(self):
        self.document["figuers"] = {}
        self.write(self.document)
        self.assert_refused("'/figuers'", "not allowed", "figures")

    def test_value_not_allowed(self):
        self.document["runs"][3]["status"] = "ok"
        self.write(self.document)
        self.assert_refused("'/runs/3/status'", "'complete'")

    def test_not_a_finite_number(self):
        text = (self.study_dir / "study.json").read_text()
        text = text.replace('"psi_bulk": 0.6013', '"psi_bulk": NaN', 1)
        (self.study_dir / "study.json").write_text(text)
        self.assert_refused("malformed JSON", "NaN")

    def test_run_names_an_unknown_material(self):
        self.document["runs"][2]["material"] = "Z"
        self.write(self.document)
        self.assert_refused("'/runs/2/material'", "'Z'")

    def test_figure_outside_the_study(self):
        self.document["figures"]["deviation"] = "../outside.png"
        self.write(self.document)
        self.assert_refused("'/figures/deviation'", "leaves the study directory")

    def test_missing_python_packages(self):
        # python -S leaves out site-packages, where jinja2 and weasyprint live; the mark stops
        # the script from re-running itself under Debian's interpreter.
        before = listing(self.study_dir)
        result = subprocess.run([sys.executable, "-S", str(MAKE_REPORT), str(self.study_dir)],
                                capture_output=True, text=True, timeout=300,
                                env=dict(os.environ, CONEPEN_REPORT_REEXEC="1"))
        self.assertEqual(result.returncode, 3, result.stderr)
        self.assertRegex(result.stderr, r"Python package '(jinja2|weasyprint)' is missing")
        self.assertEqual(listing(self.study_dir), before)

    def test_not_a_directory(self):
        result = make_report(self.study_dir / "absent")
        self.assertEqual(result.returncode, 2)
        self.assertIn("absent", result.stderr)
        self.assertFalse((self.study_dir / "absent").exists())


if __name__ == "__main__":
    sys.exit(test_runner.main(sys.modules[__name__], sys.argv[1:]))
