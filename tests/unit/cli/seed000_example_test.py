# SPDX-License-Identifier: GPL-3.0-or-later
"""The seed 000 studies at reduced size. The plan view (examples/seed000/plan/study.toml): a coarse
mesh (40-80 mm) and 0.4 ms, so that each variant (stemmed, open collar, lined) reads, runs with
Rankine cracking and the implicit porous flow, and reports its blast metrics and gas, and the study
writes its REPORT.md. The elevation (examples/seed000/elevation/study.toml): a 0.3 m slot in a
polygon bench, 0.25-0.5 m triangles and 0.6 ms, each column (Fig. 6, stemmed, open collar) runs and
the open collar vents. The full-size results are the committed REPORT.md files; this keeps the
studies from rotting.

Usage: /usr/bin/python3 tests/unit/cli/seed000_example_test.py /path/to/brisance [unittest options]
"""
import csv
import json
import os
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]
STUDY = ROOT / "examples" / "seed000" / "plan" / "study.toml"
ELEVATION = ROOT / "examples" / "seed000" / "elevation" / "study.toml"
BRISANCE = None  # set from argv in __main__
REDUCED = ["mesh.size_at_holes=40 mm", "mesh.size_max=80 mm", "run.end_time=0.4 ms",
           "run.output_interval=0.4 ms", "gas.cell_size=160 mm"]
ELEVATION_REDUCED = ["mesh.size_at_holes=250 mm", "mesh.size_max=500 mm", "run.end_time=0.6 ms",
                     "run.output_interval=0.3 ms", "gas.cell_size=1 m", "run.crack_frames=true"]


class Seed000ExampleTest(unittest.TestCase):
    def run_study(self, study, reduced, out):
        """Runs `study` with the `reduced` overrides into `out`; its study.csv rows, every run passed."""
        command = [BRISANCE, "study", str(study), "-o", str(out), "--threads", "1"]
        for item in reduced:
            command += ["--set", item]
        result = subprocess.run(command, capture_output=True, text=True, timeout=900)
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        with open(out / "study.csv") as f:
            rows = list(csv.DictReader(f))
        for row in rows:
            self.assertEqual(row["exit_code"], "0", row["run"])
            self.assertGreater(float(row["fracture.broken_joints"]), 0.0, row["run"])
        self.assertTrue((study.parent / "REPORT.md").is_file(), "the committed full-size report")
        return rows

    def test_study_runs_reduced_and_reports(self):
        with tempfile.TemporaryDirectory(prefix="brisance_seed000_") as tmp:
            out = Path(tmp) / "seed000"
            rows = {row["hole"]: row for row in self.run_study(STUDY, REDUCED, out)}
            self.assertEqual(len(rows), 3, "stemmed, open collar, lined")
            stemmed, open_collar, lined = (rows[k] for k in sorted(rows, key=lambda k: ("unstemmed" in k, "lined" in k)))
            # The lined hole releases no gas; the open collar vents some, the stemmed hole none there.
            self.assertEqual(float(lined["gas.mass"]), 0.0)
            self.assertGreater(float(stemmed["gas.mass"]), 0.0)
            self.assertGreater(float(open_collar["gas.vented_mass"]), float(stemmed["gas.vented_mass"]))
            report = (out / "REPORT.md").read_text()
            for section in ["## Runs", "## Results"]:
                self.assertIn(section, report)

    def test_elevation_study_runs_reduced(self):
        with tempfile.TemporaryDirectory(prefix="brisance_seed000_elevation_") as tmp:
            out = Path(tmp) / "elevation"
            rows = self.run_study(ELEVATION, ELEVATION_REDUCED, out)
            self.assertEqual(len(rows), 6, "three columns, two charges")
            for charge in {row["charge"] for row in rows}:
                same = [row for row in rows if row["charge"] == charge]
                open_collar = next(row for row in same if "open" in row["column"])
                stemmed = next(row for row in same if "Fig. 10" in row["column"])
                self.assertGreater(float(open_collar["gas.vented_mass"]), float(stemmed["gas.vented_mass"]), charge)
            # A bench section writes its muckpile, and measures the burden to the named face.
            run = next((out / "runs").iterdir())
            self.assertTrue((run / "muckpile.csv").is_file() and (run / "muckpile.png").is_file())
            # run.crack_frames: a crack map per snapshot, numbered as the snapshots (every 0.3 ms and the end).
            snapshots = sorted(p.name for p in (run / "fields").glob("fields_*.vtu"))
            frames = sorted(p.name for p in (run / "frames").glob("cracks_*.png"))
            self.assertGreaterEqual(len(snapshots), 3)
            self.assertEqual([f.replace("cracks_", "fields_").replace(".png", ".vtu") for f in frames], snapshots)
            with open(run / "summary.json") as f:
                summary = json.load(f)
            self.assertEqual(summary["blast"]["free_face"], "face")
            self.assertAlmostEqual(summary["blast"]["burden"], 6.0, places=9)
            self.assertIsNotNone(summary["muckpile"]["throw"])


if __name__ == "__main__":
    if len(sys.argv) < 2 or not os.access(sys.argv[1], os.X_OK):
        sys.exit(f"usage: {sys.argv[0]} /path/to/brisance [unittest options]")
    BRISANCE = os.path.abspath(sys.argv.pop(1))
    unittest.main()
