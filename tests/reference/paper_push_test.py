#!/usr/bin/env python3
"""Tests of make_paper_push.py's bookkeeping: the push's wall time read back from a study's log
(one session, a push in legs, a leg lost without its signal line) and the size of a push
(grains and steps) against figures worked out by hand in the comments.

Run: /usr/bin/python3 paper_push_test.py (Debian's, with h5py); CONEPEN_SOURCE_DIR names the
source tree.
"""

import math
import os
import pathlib
import sys
import tempfile
import unittest

sys.dont_write_bytecode = True
HERE = pathlib.Path(__file__).resolve().parent
SOURCE_DIR = pathlib.Path(os.environ.get("CONEPEN_SOURCE_DIR", HERE.parents[1]))
sys.path.insert(0, str(SOURCE_DIR / "data" / "reference"))
sys.path.insert(0, str(SOURCE_DIR / "tests" / "reports"))

import make_paper_push as mpp  # noqa: E402
import test_runner  # noqa: E402

# The lines a study prints that the log is read for, as conepen writes them; timed_study puts
# the seconds since its start in front of each.
START = "conepen study: run 1/1: B_cone60"
BED = "bed: 100.0 % after 14 min 12 s, ETA 0 s  1009856 grains, psi_bulk = 0.6022, z_s = 109.63 mm"
PROGRESS = "penetration: 27.0 % after 1 h 2 min, ETA 2 h 48 min"
SIGNAL = ("conepen: interrupted by signal 15 at step 128817; checkpoint saved in "
          "out/B_cone60/run.h5.checkpoint; resume with: conepen study s.toml -o out")
RESUME = ("conepen: resuming from the checkpoint in out/B_cone60/run.h5.checkpoint at step "
          "128817 (penetration, 37500 of 140599 push steps)")
WROTE = ("conepen: wrote out/B_cone60/run.h5 (1009856 grains, 231916 steps of which 140599 "
         "penetration (103099 in this session), 3 h 18 min, 1.97e+07 particle-steps/s)")


def log_of(*sessions):
    """A log file of timed_study: each session a list of (t, line), t restarting at 0."""
    f = tempfile.NamedTemporaryFile("w", suffix=".log", delete=False)
    for session in sessions:
        for t, line in session:
            f.write(f"{t:10.1f} {line}\n")
    f.close()
    return f.name


class StudyLog(unittest.TestCase):
    def tearDown(self):
        for path in getattr(self, "paths", []):
            os.unlink(path)

    def read(self, *sessions):
        self.paths = getattr(self, "paths", []) + [log_of(*sessions)]
        return mpp.read_study_log(self.paths[-1])

    def test_one_session_is_timed_from_the_bed_to_the_run_file(self):
        s = self.read([(0.2, START), (852.2, BED), (4000.0, PROGRESS), (9000.5, WROTE),
                       (9010.0, "analysis   2.86 s")])
        self.assertEqual(s["bed_done"], 852.2)
        self.assertEqual(s["run_done"], 9000.5)
        self.assertFalse(s["resumed"])
        self.assertEqual(s["command_wall_s"], 9010.0)
        # 9000.5 - 852.2 = 8148.3 s: the push alone, the bed's preparation left out.
        self.assertEqual(len(s["legs_s"]), 1)
        self.assertAlmostEqual(s["legs_s"][0], 8148.3, places=6)

    def test_a_push_in_legs_adds_the_push_time_of_each_leg(self):
        # Leg 1: bed done at 852.2 s, the signal at 3913.9 s: 3061.7 s of pushing. Leg 2: resumed
        # at 3.2 s, the run file at 8025.5 s: 8022.3 s. The bed's 852 s count in neither.
        s = self.read([(0.2, START), (852.2, BED), (3913.9, SIGNAL)],
                      [(0.2, START), (3.2, RESUME), (8025.5, WROTE)])
        self.assertTrue(s["resumed"])
        self.assertEqual(s["run_done"], 8025.5)
        self.assertEqual([round(x, 6) for x in s["legs_s"]], [3061.7, 8022.3])

    def test_a_resume_is_told_by_the_sessions_even_without_its_line(self):
        s = self.read([(0.2, START), (852.2, BED), (3913.9, SIGNAL)],
                      [(0.2, START), (100.0, PROGRESS)])
        self.assertTrue(s["resumed"])
        # The second session has no start line (no resume line) and no end: not timed.
        self.assertIsNone(s["legs_s"])

    def test_a_leg_lost_without_its_signal_line_leaves_the_legs_untold(self):
        # The first session ended without a signal line (the machine went away): its end is
        # unknown, so no sum of legs is right, even though the last session is whole.
        s = self.read([(0.2, START), (852.2, BED), (2000.0, PROGRESS)],
                      [(0.2, START), (3.2, RESUME), (8025.5, WROTE)])
        self.assertIsNone(s["legs_s"])
        self.assertTrue(s["resumed"])

    def test_a_resume_of_the_bed_does_not_start_the_push(self):
        # A checkpoint of the bed's preparation resumes without "(penetration": a session that
        # resumed the bed and was stopped before the bed was done never pushed, so its time is
        # no leg of the push (were the resume line taken for the push's start: 299 s).
        bed_resume = "conepen: resuming from the checkpoint in out/bed.checkpoint at step 900 (bed)"
        s = self.read([(0.2, START), (1.0, bed_resume), (300.0, SIGNAL)])
        self.assertIsNone(s["legs_s"])
        # Once the bed is done, its line starts the push: 400 s to 5400 s.
        s = self.read([(0.2, START), (1.0, bed_resume), (400.0, BED), (5400.0, WROTE)])
        self.assertEqual(s["legs_s"], [5000.0])


class PushSize(unittest.TestCase):
    def test_grains_of_a_bed_of_table_1s_type_b(self):
        # <d^3> = (1.7^3 + 2 * 2^3 + 2.3^3) / 4 = (4.913 + 16 + 12.167) / 4 = 8.27 mm^3, so
        # <V> = pi / 6 * 8.27 = 4.3302 mm^3, and 0.6 * 257.4^2 * 110 / 4.3302 = 1.00985e6 grains
        # (the stored bed of those sides holds 1 009 856).
        grains, _ = mpp.push_size("cone60", 257.4, 110.0)
        self.assertAlmostEqual(grains / 1.00985e6, 1.0, delta=2e-5)
        self.assertAlmostEqual(grains / 1009856, 1.0, delta=1e-3)
        # Grains twice as large: eight times fewer.
        coarse, _ = mpp.push_size("cone60", 257.4, 110.0, grain_scale=2.0)
        self.assertAlmostEqual(coarse * 8.0 / grains, 1.0, places=12)

    def test_steps_to_burial_of_the_60_degree_cone(self):
        # Burial R / tan 60 = 42.9 / 1.7321 = 24.768 mm, plus the 2.5 mm approach: 27.268 mm at
        # 0.05 m/s * 4.002e-6 s = 2.001e-4 mm a step, 136 272 steps (the stored push: 140 599,
        # from an approach of 3.4 mm).
        _, steps = mpp.push_size("cone60", 257.4, 110.0)
        burial = 42.9 / math.tan(math.radians(60.0))
        self.assertAlmostEqual(steps, (burial + 2.5) / 2.001e-4, delta=1e-6 * steps)
        self.assertAlmostEqual(steps / 136272, 1.0, delta=1e-4)
        # A cone made smaller by cone_scale buries proportionally sooner; the approach stays.
        _, half = mpp.push_size("cone60", 257.4, 110.0, cone_scale=0.5)
        self.assertAlmostEqual(half, (burial / 2 + 2.5) / 2.001e-4, delta=1e-6 * half)


if __name__ == "__main__":
    sys.exit(test_runner.main(sys.modules[__name__], sys.argv[1:]))
