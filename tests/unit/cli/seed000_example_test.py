# SPDX-License-Identifier: GPL-3.0-or-later
"""The seed 000 plan-view study (examples/seed000/plan/study.toml) at reduced size: a coarse mesh
(40-80 mm) and 0.4 ms, so that each variant (stemmed, open collar, lined) reads, runs with Rankine
cracking and the implicit porous flow, and reports its blast metrics and gas, and the study writes
its REPORT.md. The full-size results are the committed REPORT.md; this keeps the study from rotting.

Usage: /usr/bin/python3 tests/unit/cli/seed000_example_test.py /path/to/brisance [unittest options]
"""
import csv
import os
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]
STUDY = ROOT / "examples" / "seed000" / "plan" / "study.toml"
BRISANCE = None  # set from argv in __main__
REDUCED = ["mesh.size_at_holes=40 mm", "mesh.size_max=80 mm", "run.end_time=0.4 ms",
           "run.output_interval=0.4 ms", "gas.cell_size=160 mm"]


class Seed000ExampleTest(unittest.TestCase):
    def test_study_runs_reduced_and_reports(self):
        with tempfile.TemporaryDirectory(prefix="brisance_seed000_") as tmp:
            out = Path(tmp) / "seed000"
            command = [BRISANCE, "study", str(STUDY), "-o", str(out), "--threads", "1"]
            for item in REDUCED:
                command += ["--set", item]
            result = subprocess.run(command, capture_output=True, text=True, timeout=900)
            self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
            with open(out / "study.csv") as f:
                rows = {row["hole"]: row for row in csv.DictReader(f)}
            self.assertEqual(len(rows), 3, "stemmed, open collar, lined")
            for label, row in rows.items():
                self.assertEqual(row["exit_code"], "0", label)
                self.assertGreater(float(row["fracture.broken_joints"]), 0.0, label)
            stemmed, open_collar, lined = (rows[k] for k in sorted(rows, key=lambda k: ("unstemmed" in k, "lined" in k)))
            # The lined hole releases no gas; the open collar vents some, the stemmed hole none there.
            self.assertEqual(float(lined["gas.mass"]), 0.0)
            self.assertGreater(float(stemmed["gas.mass"]), 0.0)
            self.assertGreater(float(open_collar["gas.vented_mass"]), float(stemmed["gas.vented_mass"]))
            report = (out / "REPORT.md").read_text()
            for section in ["## Runs", "## Results"]:
                self.assertIn(section, report)
            self.assertTrue((STUDY.parent / "REPORT.md").is_file(), "the committed full-size report")


if __name__ == "__main__":
    if len(sys.argv) < 2 or not os.access(sys.argv[1], os.X_OK):
        sys.exit(f"usage: {sys.argv[0]} /path/to/brisance [unittest options]")
    BRISANCE = os.path.abspath(sys.argv.pop(1))
    unittest.main()
