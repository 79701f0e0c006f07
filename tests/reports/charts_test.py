#!/usr/bin/env python3
"""Tests of the report's charts (reports/charts.py) on the chart data of synthetic_study.py:
each chart's SVG names its series, its labels and the paper's reference values; no legend,
key or note overlaps the plot area; bad chart data becomes a ChartDataError (and, in a report,
a visible placeholder).

Run: python3 charts_test.py [TestClass ...]; CONEPEN_SOURCE_DIR names the source tree.
"""

import json
import os
import pathlib
import re
import sys
import tempfile
import unittest

sys.dont_write_bytecode = True

HERE = pathlib.Path(__file__).resolve().parent
SOURCE_DIR = pathlib.Path(os.environ.get("CONEPEN_SOURCE_DIR", HERE.parents[1]))
sys.path.insert(0, str(SOURCE_DIR / "reports"))

import charts  # noqa: E402
from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402
import synthetic_study  # noqa: E402
import test_runner  # noqa: E402

SVG_NS = "{http://www.w3.org/2000/svg}"


def documents():
    """kind -> one chart-data document of that kind."""
    by_path = synthetic_study.chart_documents(synthetic_study.study_document())
    return {
        "force_depth": by_path["figures/force_depth_A.json"],
        "deviation": by_path["figures/deviation.json"],
        "speed_error": by_path["figures/speed_error.json"],
        "equivalence": by_path["figures/equivalence.json"],
        "sandpiles": synthetic_study.sandpile_chart(),
        "intervals": by_path["figures/paper_scale_beta.json"],
        "piles": by_path["figures/piles.json"],
    }


class ChartSvg(unittest.TestCase):
    """Each kind drawn to SVG: its ids (gid) and its strings (matplotlib's text comments)."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory(prefix="conepen-charts-test-")
        cls.svg, cls.size = {}, {}
        for kind, data in documents().items():
            path = pathlib.Path(cls.tmp.name) / f"{kind}.svg"
            cls.size[kind] = charts.draw_chart(data, path)
            text = path.read_text(encoding="utf-8")
            cls.svg[kind] = (set(re.findall(r'<g id="([^"]+)"', text)),
                             re.findall(r"<!-- (.*?) -->", text), text)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def assert_has(self, kind, ids=(), strings=()):
        got_ids, got_strings, _ = self.svg[kind]
        for i in ids:
            self.assertIn(i, got_ids, kind)
        for s in strings:
            self.assertIn(s, got_strings, kind)

    def test_svg_is_a_vector_figure_of_the_page_width(self):
        for kind, (_, _, text) in self.svg.items():
            self.assertTrue(text.lstrip().startswith("<?xml"), kind)
            self.assertNotIn("<image", text, kind)  # no embedded bitmap
        for kind, (width, height) in self.size.items():
            # 7 in x 3.9 in at 96 px/in, trimmed to what is drawn (a long key widens it)
            self.assertGreater(width, 600, kind)
            self.assertLess(width, 1000, kind)
            self.assertGreater(height, 250, kind)

    def test_force_depth_has_a_dem_curve_per_cone_and_both_models(self):
        self.assert_has("force_depth",
                        ids=["series-dem-15.0", "series-dem-45.0", "series-dem-75.0",
                             "series-malt-15.0", "series-modified-75.0", "reference-notes"],
                        strings=["DEM, Θ = 15°", "DEM, Θ = 75°", "MALT, Eq. (1)",
                                 "modified model, Eq. (7)", "Type A", "F$_z$ (N)"])

    def test_force_depth_states_the_papers_phi_and_k_phi(self):
        _, strings, _ = self.svg["force_depth"]
        notes = [s for s in strings if "paper, Type A" in s]
        self.assertEqual(len(notes), 1, strings)
        self.assertIn("φ = 17.3°", notes[0])
        self.assertIn("K$_φ$ = 7.3", notes[0])

    def test_deviation_has_both_ratios_per_material_and_the_papers_ranges(self):
        self.assert_has("deviation",
                        ids=["series-D_MALT-Type_A", "series-D_TS-Type_A",
                             "series-D_MALT-Type_B", "reference-d-ts", "reference-d-malt",
                             "reference-one"],
                        strings=["Type A: D$_{MALT}$", "Type A: D$_{TS}$",
                                 "paper: D$_{TS}$ 0.5–1", "paper: largest D$_{MALT}$ ≈ 10"])

    def test_sandpiles_have_profiles_fits_and_the_papers_phi(self):
        self.assert_has("sandpiles",
                        ids=["series-profile-Type_A", "series-fit-A", "series-fit-B",
                             "reference-phi-A", "reference-phi-B"],
                        strings=["Type A", "Type B: fit, phi = 26.0 deg"])

    def test_speed_error_names_every_setting_in_its_key(self):
        self.assert_has("speed_error",
                        ids=["series-point-E_10_MPa", "series-point-grain_scale_2.5",
                             "series-mean-grain_scale_2.5_3_beds"],
                        strings=["E = 10 MPa", "grain scale 2.5", "grain scale 2.5 (3 beds)",
                                 "wall time (s)"])


    def test_equivalence_has_a_panel_per_law_with_both_engines(self):
        self.assert_has("equivalence",
                        ids=["series-equivalence-0-conepen", "series-equivalence-0-LIGGGHTS_3.8",
                             "series-equivalence-1-conepen"],
                        strings=["Both engines, none", "Both engines, epsd3", "z_p (mm)",
                                 "bias +2.0 % \u00b1 3.0 %"])

    def test_intervals_have_each_series_and_the_reference(self):
        self.assert_has("intervals",
                        ids=["series-intervals-75_half_jump",
                             "reference-beta_pred_32.5_deg_the_paper_s_phi"],
                        strings=["R / d (-)", "beta_pred = 32.5 deg (the paper's phi)",
                                 "\u0398 = 75\u00b0, shear ridge (1 without a zone left out)"])


    def test_piles_have_their_fits_and_the_papers_phi(self):
        self.assert_has("piles",
                        ids=["series-intervals-Type_C_sleeping_grains", "curve-Type_C_fit",
                             "reference-Type_C_the_paper_s_phi_35.6_deg"],
                        strings=["N, grains poured (-)", "Type C, every grain awake",
                                 "Type B: the paper's phi = 25.0 deg"])


class NothingCoversThePlot(unittest.TestCase):
    """Legends, keys and notes stand outside the axes: their boxes on the drawn figure do not
    meet the plot area (the title stands above it)."""

    def check(self, kind, data):
        with charts.plt.rc_context(charts.STYLE):
            fig, ax = charts.make_figure(data)
            try:
                canvas = FigureCanvasAgg(fig)  # the SVG canvas has no renderer to measure with
                canvas.draw()
                renderer = canvas.get_renderer()
                plot = ax.get_window_extent(renderer)
                legend_type = charts.matplotlib.legend.Legend
                text_type = charts.matplotlib.text.Text
                boxes = [(type(a).__name__, a.get_window_extent(renderer))
                         for a in ax.get_children() + fig.legends
                         if isinstance(a, legend_type)
                         or (isinstance(a, text_type) and a.get_visible() and a.get_text())]
                self.assertTrue(any(name == "Legend" for name, _ in boxes), kind)
                for name, box in boxes:
                    if box.width == 0 or box.height == 0:
                        continue
                    overlap = box.overlaps(plot) and not box.y0 >= plot.y1 - 0.5
                    self.assertFalse(overlap, f"{kind}: a {name} at {box} covers the plot "
                                              f"at {plot}")
            finally:
                charts.plt.close(fig)

    def test_every_kind(self):
        for kind, data in documents().items():
            with self.subTest(kind=kind):
                self.check(kind, data)

    def test_a_force_depth_chart_of_five_cones_with_a_long_title(self):
        data = documents()["force_depth"]
        data["title"] = "A_very_long_run_name_of_an_imported_study, Type A"
        data["curves"] = [dict(data["curves"][0], theta_deg=float(t))
                          for t in (15, 30, 45, 60, 75)]
        self.check("force_depth", data)


class BadChartData(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory(prefix="conepen-charts-test-")
        self.dir = pathlib.Path(self.tmp.name)

    def tearDown(self):
        self.tmp.cleanup()

    def test_refused(self):
        svg = self.dir / "x.svg"
        for data, needle in (({"chart": "pie"}, "unknown chart kind"),
                             ({"chart": "force_depth", "curves": []}, "no DEM curve"),
                             ({"chart": "deviation", "series": [{"material": "A"}]},
                              "no positive D_MALT"),
                             ({"chart": "speed_error", "points": [{"wall_s": 0, "error": 1}]},
                              "positive finite wall time"),
                             ({"chart": "sandpiles", "profiles": 3}, "malformed"),
                             ({"chart": "intervals", "series": [{"x": [1], "y": [None],
                                                                  "lo": [0], "hi": [2]}]},
                              "no point has a finite x and y")):
            with self.subTest(needle=needle):
                with self.assertRaisesRegex(charts.ChartDataError, needle):
                    charts.draw_chart(data, svg)
                self.assertFalse(svg.exists())
        self.assertEqual(list(self.dir.iterdir()), [])  # no partial file left

    def test_load_chart_checks_the_kind(self):
        path = self.dir / "d.json"
        path.write_text(json.dumps(documents()["deviation"]))
        self.assertEqual(charts.load_chart(path, "deviation")["chart"], "deviation")
        with self.assertRaisesRegex(charts.ChartDataError, "where a sandpiles chart belongs"):
            charts.load_chart(path, "sandpiles")
        path.write_text("{not json")
        with self.assertRaisesRegex(charts.ChartDataError, "not JSON"):
            charts.load_chart(path)
        path.write_text("[1, 2]")
        with self.assertRaisesRegex(charts.ChartDataError, "not a chart-data file"):
            charts.load_chart(path)

    def test_a_report_shows_a_placeholder_for_bad_chart_data(self):
        import figure_files

        (self.dir / "figures").mkdir()
        (self.dir / "figures" / "deviation.json").write_text('{"chart": "deviation"}')
        figure = figure_files.resolve_chart(self.dir, "figures/deviation.json", "/x",
                                            self.dir / "study.json", "deviation")
        self.assertIsNone(figure.src)
        self.assertIn("figures/deviation.json cannot be drawn: no positive D_MALT",
                      figure.missing)


if __name__ == "__main__":
    sys.exit(test_runner.main(sys.modules[__name__], sys.argv[1:]))
