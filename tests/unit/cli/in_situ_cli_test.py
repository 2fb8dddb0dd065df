# SPDX-License-Identifier: GPL-3.0-or-later
"""End-to-end test of the in-situ stage: runs examples/in_situ/scenario.toml and checks insitu.vtu,
insitu.png, the summary's in_situ block (static solve by default), the blast starting from the
relaxed state, and the exit
codes of a relaxation that does not converge (3) and of a bad [in_situ] value (2).

Usage: /usr/bin/python3 tests/unit/cli/in_situ_cli_test.py /path/to/brisance [unittest options]
"""
import json
import os
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

import meshio
import numpy as np

ROOT = Path(__file__).resolve().parents[3]
EXAMPLE = ROOT / "examples" / "in_situ" / "scenario.toml"
BRISANCE = None  # set from argv in __main__


def brisance(*args, cwd=None):
    return subprocess.run([BRISANCE, *map(str, args)], cwd=cwd, capture_output=True, text=True, timeout=300)


def describe(result):
    return f"exit {result.returncode}\n--- stdout ---\n{result.stdout}\n--- stderr ---\n{result.stderr}"


class InSituExampleTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls._tmp = tempfile.TemporaryDirectory(prefix="brisance_in_situ_")
        cls.tmp = Path(cls._tmp.name)
        cls.out = cls.tmp / "out"
        cls.result = brisance("run", EXAMPLE, "-o", cls.out, "--set", 'run.end_time="50 us"', cwd=cls.tmp)

    @classmethod
    def tearDownClass(cls):
        cls._tmp.cleanup()

    def test_relaxed_then_blasted(self):
        self.assertEqual(self.result.returncode, 0, describe(self.result))
        for name in ("insitu.vtu", "insitu.png", "summary.json", "fields.pvd"):
            self.assertTrue((self.out / name).is_file(), f"{name} missing")
        summary = json.loads((self.out / "summary.json").read_text())
        block = summary["in_situ"]
        self.assertTrue(block["converged"])
        self.assertGreater(block["steps"], 0)
        self.assertLess(block["max_speed"], block["critical_speed"])
        self.assertEqual(block["vertical"], 30e6, "in_situ.vertical is reported in Pa, compression positive")
        # The default method: a static solve, then a short relaxation (no ramp) that confirms it.
        self.assertEqual(block["method"], "static")
        solve = block["static_solve"]
        self.assertTrue(solve["applicable"] and solve["converged"], solve)
        self.assertLess(solve["residual_ratio"], 1e-6)
        self.assertEqual(block["ramp_time"], 0.0)
        self.assertIn("in-situ static solve", self.result.stderr)
        self.assertGreater(summary["run"]["steps"], 0)
        # Far from the hole the relaxed stress is the far field, tension positive: (-10, -30) MPa.
        state = meshio.read(self.out / "insitu.vtu")
        points = state.points[state.cells_dict["triangle"]].mean(axis=1)
        far = np.hypot(points[:, 0], points[:, 1]) > 0.35
        for name, expected in (("stress_xx", -10e6), ("stress_yy", -30e6)):
            value = np.concatenate(state.cell_data[name])[far].mean()
            self.assertAlmostEqual(value / expected, 1.0, delta=0.03, msg=f"{name} far from the hole: {value}")
        # The blast's first snapshot, at t = 0, is the relaxed state.
        first = meshio.read(self.out / "fields" / "fields_0000.vtu")
        np.testing.assert_allclose(np.concatenate(first.cell_data["stress_yy"]),
                                   np.concatenate(state.cell_data["stress_yy"]), rtol=1e-12)

    def test_not_converged_is_numerical_failure(self):
        out = self.tmp / "short"
        result = brisance("run", EXAMPLE, "-o", out, "--set", 'in_situ.method="relaxation"', "--set",
                          'in_situ.ramp_time="0.1 ms"', "--set", 'in_situ.max_time="0.2 ms"', cwd=self.tmp)
        self.assertEqual(result.returncode, 3, describe(result))
        self.assertIn("did not converge", result.stderr)
        summary = json.loads((out / "summary.json").read_text())
        self.assertEqual(summary["exit_status"], "numerical_failure")
        self.assertFalse(summary["in_situ"]["converged"])
        self.assertTrue((out / "insitu.vtu").is_file(), "the state reached is written")

    def test_bad_value_names_the_key(self):
        result = brisance("check", EXAMPLE, "--set", 'in_situ.horizontal="10 m"', cwd=self.tmp)
        self.assertEqual(result.returncode, 2, describe(result))
        self.assertIn("in_situ.horizontal", result.stderr)


if __name__ == "__main__":
    if len(sys.argv) < 2 or not os.access(sys.argv[1], os.X_OK):
        sys.exit(f"usage: {sys.argv[0]} /path/to/brisance [unittest options]")
    BRISANCE = os.path.abspath(sys.argv.pop(1))
    unittest.main()
