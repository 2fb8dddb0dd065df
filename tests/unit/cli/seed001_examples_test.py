# SPDX-License-Identifier: GPL-3.0-or-later
"""The seed 001 reproductions (examples/seed001/*/study.toml, and */radial.toml on the seed's kind
of mesh) at reduced size: every variant of every study reads, meshes, brings in its in-situ stress
and starts its blast, and each study writes its REPORT.md with the published numbers beside its
own. The full-size results are the committed REPORT.md files (radial/REPORT.md for a radial.toml
that has been run); this keeps the study files from rotting.

Usage: /usr/bin/python3 tests/unit/cli/seed001_examples_test.py /path/to/brisance [unittest options]
"""
import os
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]
STUDIES = sorted((ROOT / "examples" / "seed001").glob("*/study.toml"))
RADIAL_STUDIES = sorted((ROOT / "examples" / "seed001").glob("*/radial.toml"))
BRISANCE = None  # set from argv in __main__
# Coarse and short: a few thousand triangles, a few steps of blast after the relaxation.
REDUCED = ["mesh.size_at_holes=100 mm", "mesh.size_max=0.5 m", "mesh.size_far=1 m", "run.end_time=2 us"]
# A radial zone grows by whole rings of about the wall's element size: at 100 mm a zone of the full
# cases' radius would overlap the next hole of a row.
RADIAL_REDUCED = REDUCED + ["mesh.radial_radius=0.4 m"]


class Seed001ExamplesTest(unittest.TestCase):
    def run_reduced(self, studies, reduced, tmp):
        for study in studies:
            with self.subTest(study=study.relative_to(ROOT)):
                out = Path(tmp) / study.parent.name / study.stem
                command = [BRISANCE, "study", str(study), "-o", str(out)]
                for item in reduced:
                    command += ["--set", item]
                result = subprocess.run(command, capture_output=True, text=True, timeout=600)
                self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
                report = (out / "REPORT.md").read_text()
                for section in ["## Runs", "## Results", "## Crack patterns"]:
                    self.assertIn(section, report)
                if "[[study.report.reference]]" in study.read_text():
                    self.assertIn("## Against the published numbers", report)

    def test_every_study_runs_reduced_and_reports(self):
        self.assertGreaterEqual(len(STUDIES), 5, "examples/seed001 has the five studies")
        with tempfile.TemporaryDirectory(prefix="brisance_seed001_") as tmp:
            self.run_reduced(STUDIES, REDUCED, tmp)
        for study in STUDIES:
            # The committed full-size report sits beside the study file.
            self.assertTrue((study.parent / "REPORT.md").is_file(), f"{study.parent}/REPORT.md")

    def test_every_radial_study_runs_reduced_and_reports(self):
        self.assertGreaterEqual(len(RADIAL_STUDIES), 5, "examples/seed001 has the radial studies")
        with tempfile.TemporaryDirectory(prefix="brisance_seed001_radial_") as tmp:
            self.run_reduced(RADIAL_STUDIES, RADIAL_REDUCED, tmp)

if __name__ == "__main__":
    if len(sys.argv) < 2 or not os.access(sys.argv[1], os.X_OK):
        sys.exit(f"usage: {sys.argv[0]} /path/to/brisance [unittest options]")
    BRISANCE = os.path.abspath(sys.argv.pop(1))
    unittest.main()
