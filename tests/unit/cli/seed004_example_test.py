# SPDX-License-Identifier: GPL-3.0-or-later
"""The seed 004 burden and spacing study (examples/seed004/study.toml) at reduced size: coarse disks
(80-160 mm, about 1,400 of them) and a short blast, so that every variant reads, packs, carves its
holes, runs and reports its blast metrics, and the study writes its REPORT.md. The full-size
results are the committed REPORT.md; this keeps the study file from rotting.

Usage: /usr/bin/python3 tests/unit/cli/seed004_example_test.py /path/to/brisance [unittest options]
"""
import csv
import os
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]
STUDY = ROOT / "examples" / "seed004" / "study.toml"
BRISANCE = None  # set from argv in __main__
REDUCED = ["bonded_particles.radius_min=80 mm", "bonded_particles.radius_max=160 mm", "run.end_time=0.3 ms",
           "run.output_interval=0.3 ms"] + [f"hole[{i}].diameter=400 mm" for i in range(6)]


class Seed004ExampleTest(unittest.TestCase):
    def test_study_runs_reduced_and_reports(self):
        with tempfile.TemporaryDirectory(prefix="brisance_seed004_") as tmp:
            out = Path(tmp) / "seed004"
            command = [BRISANCE, "study", str(STUDY), "-o", str(out)]
            for item in REDUCED:
                command += ["--set", item]
            result = subprocess.run(command, capture_output=True, text=True, timeout=900)
            self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
            with open(out / "study.csv") as f:
                rows = list(csv.DictReader(f))
            self.assertGreaterEqual(len(rows), 6, "three burdens x two spacings at least")
            for row in rows:
                self.assertEqual(row["exit_code"], "0", row["run"])
                self.assertGreaterEqual(float(row["blast.back_break"]), 0.0, row["run"])
                self.assertTrue(0.0 <= float(row["blast.oversize_fraction"]) <= 1.0, row["run"])
            # One packing serves every hole layout (holes = "carved").
            self.assertEqual(len(list((out / "runs" / "packing_cache").glob("*.packing"))), 1)
            report = (out / "REPORT.md").read_text()
            for section in ["## Runs", "## Results", "## Crack patterns", "## Discussion"]:
                self.assertIn(section, report)
            self.assertTrue((STUDY.parent / "REPORT.md").is_file(), "the committed full-size report")


if __name__ == "__main__":
    if len(sys.argv) < 2 or not os.access(sys.argv[1], os.X_OK):
        sys.exit(f"usage: {sys.argv[0]} /path/to/brisance [unittest options]")
    BRISANCE = os.path.abspath(sys.argv.pop(1))
    unittest.main()
