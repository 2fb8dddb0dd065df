# SPDX-License-Identifier: GPL-3.0-or-later
"""Regression test of seed 001's pneumatic increase factor at small size: `brisance study` runs a
single hole with and without detonation gas at 10 and 30 MPa isotropic in-situ stress
(study.toml, base.toml) and its PIF = equivalent radius with gas / without gas is checked against
physics and against reference.json.

Usage: /usr/bin/python3 tests/regression/pif_single_hole/pif_regression_test.py /path/to/brisance [--update]

  --update  rerun and rewrite reference.json (review the diff: a change of reference is a change of
            results).

What is checked, and why:
* Physics, whatever the reference (seed 001 section 4.1.1 and conclusion 1): the gas lengthens the
  cracks, PIF > 1.08 at 10 MPa (measured 1.18, with the 5 % path-dependence allowance below; a gas
  model that does not reach the crack tips, or pressure that does not act on the crack faces,
  gives 1.0), and the PIF falls with the in-situ stress, which closes the cracks against the gas
  (measured 1.01 at 30 MPa).
* The gas pressure follows seed 001's eq. 7 exactly in the run's own output: a single hole's gas
  keeps its content, so p V^gamma (gas.csv: pressure and the volume its gas fills) is the same in
  every row once the gas flows (to 1e-6, the CSV's nine digits), and the first pressure is at most
  p_gm (the pulse has widened the hole before the gas starts).
* Reference values: the equivalent radius of every run and the PIF within 5 %. Fracture is path
  dependent (near-tied joints flip between compilers, see tests/regression/blast_fracture); the
  radius is set by the few longest cracks, so it moves by more than the 2 % of the joint counts.
  Any change of the gas coupling, the pulse or the cohesive law moves the PIF by far more.
(That a study gives the same table when run again is tests/unit/cli/study_test.py's check.)
"""
import csv
import json
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

HERE = Path(__file__).resolve().parent
STUDY = HERE / "study.toml"
REFERENCE = HERE / "reference.json"
TOLERANCE = 0.05
GAMMA = 3.0
BRISANCE = None


def read_rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def measure(brisance):
    """Runs the study on two cores; returns the compared values and the gas.csv checks."""
    with tempfile.TemporaryDirectory(prefix="brisance_pif_") as tmp:
        out = Path(tmp) / "out"
        result = subprocess.run([brisance, "study", str(STUDY), "-o", str(out), "--threads", "2"], cwd=tmp,
                                capture_output=True, text=True, timeout=1200)
        if result.returncode != 0:
            raise AssertionError(f"brisance study failed with exit {result.returncode}:\n{result.stdout}{result.stderr}")
        runs = {r["run"]: {"stress": r["stress"], "gas": r["gas"],
                           "equivalent_radius": float(r["holes.blasthole.equivalent_radius"]),
                           "broken_joints": int(float(r["fracture.broken_joints"])), "exit_code": int(r["exit_code"])}
                for r in read_rows(out / "study.csv")}
        pif = {r["stress"]: float(r["PIF(holes.blasthole.equivalent_radius)"]) for r in read_rows(out / "PIF.csv")}
        gas = {}
        for name, run in runs.items():
            if run["gas"] != "with gas":
                continue
            summary = json.loads((out / "runs" / name / "summary.json").read_text())
            rows = [r for r in read_rows(out / "runs" / name / "gas.csv") if float(r["blasthole_pressure"]) > 0.0]
            invariant = [float(r["blasthole_pressure"]) * float(r["blasthole_volume"]) ** GAMMA for r in rows]
            gas[name] = {"rows": len(rows), "first_pressure": float(rows[0]["blasthole_pressure"]) if rows else 0.0,
                         "fill_pressure": summary["holes"]["blasthole"]["borehole_pressure"],
                         "invariant_spread": (max(invariant) - min(invariant)) / max(invariant) if rows else 1.0,
                         "last_wetted": int(rows[-1]["blasthole_wetted_cracks"]) if rows else 0,
                         # gas/volume_split.hpp: hole + crushed zone + cracks = V on every row.
                         "split_error": max(abs(float(r["blasthole_volume_hole"]) + float(r["blasthole_volume_crushed_zone"])
                                                + float(r["blasthole_volume_cracks"]) - float(r["blasthole_volume"]))
                                            / float(r["blasthole_volume"]) for r in rows) if rows else 1.0,
                         "last_parts": {k: float(rows[-1][f"blasthole_volume_{k}"]) for k in ("hole", "crushed_zone", "cracks")}
                         if rows else {}}
    return {"runs": runs, "pif": pif}, gas


class PifRegressionTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.measured, cls.gas = measure(BRISANCE)
        cls.reference = json.loads(REFERENCE.read_text())

    def test_runs_succeed(self):
        self.assertEqual(sorted(self.measured["runs"]), sorted(self.reference["runs"]))
        for name, run in self.measured["runs"].items():
            self.assertEqual(run["exit_code"], 0, name)

    def test_pif_physics(self):
        pif = self.measured["pif"]
        self.assertGreater(pif["10 MPa"], 1.08, "the gas lengthens the cracks")
        self.assertLess(pif["30 MPa"], pif["10 MPa"], "the PIF falls with the in-situ stress")
        self.assertGreaterEqual(pif["30 MPa"], 0.95, "the gas does not shorten the cracks")

    def test_gas_follows_the_adiabat(self):
        self.assertEqual(len(self.gas), 2)
        for name, gas in self.gas.items():
            with self.subTest(run=name):
                self.assertGreater(gas["rows"], 100)
                self.assertLessEqual(gas["first_pressure"], gas["fill_pressure"] * (1 + 1e-9))
                self.assertLess(gas["invariant_spread"], 1e-6, "p V^gamma is constant for one hole's gas")
                self.assertGreater(gas["last_wetted"], 0, "the gas has entered the cracks")
                # To the rounding of gas.csv's 10 significant digits (four numbers, 5e-10 each).
                self.assertLess(gas["split_error"], 3e-9, "the volume's parts add up to V")
                print(f"{name}: gas volume at the end {gas['last_parts']}", file=sys.stderr)
                self.assertGreater(gas["last_parts"]["crushed_zone"] + gas["last_parts"]["cracks"], 0.0)

    def test_against_reference(self):
        for name, run in self.measured["runs"].items():
            expected = self.reference["runs"][name]["equivalent_radius"]
            self.assertLessEqual(abs(run["equivalent_radius"] - expected), TOLERANCE * expected,
                                 f"{name}: equivalent radius {run['equivalent_radius']} vs reference {expected}")
        for stress, value in self.measured["pif"].items():
            expected = self.reference["pif"][stress]
            self.assertLessEqual(abs(value - expected), TOLERANCE * expected,
                                 f"PIF at {stress}: {value} vs reference {expected}")


if __name__ == "__main__":
    arguments = [a for a in sys.argv[1:] if a != "--update"]
    if not arguments:
        sys.exit(f"usage: {sys.argv[0]} /path/to/brisance [--update] [unittest options]")
    BRISANCE = str(Path(arguments[0]).resolve())
    if "--update" in sys.argv:
        measured, _ = measure(BRISANCE)
        REFERENCE.write_text(json.dumps(measured, indent=2, sort_keys=True) + "\n")
        print(f"wrote {REFERENCE}")
        sys.exit(0)
    unittest.main(argv=[sys.argv[0]] + arguments[1:])
