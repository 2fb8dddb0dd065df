# SPDX-License-Identifier: GPL-3.0-or-later
"""Mesh objectivity of FDEM fracture (issue 14): the same blast on jittered meshes of different
seeds gives the same fracturing radius.

Case: tests/regression/pif_single_hole/base.toml without gas (lined hole), 10 MPa isotropic
in-situ stress, run to crack arrest (run.stop_at_arrest, 0.5 ms without a break). Three meshes
differ only in mesh.seed (mesh.jitter 0.3, the default with fracture). Checked:

* the equivalent fracturing radius of every seed lies within 10 % of the seeds' mean (the bound
  issue 14 sets; the lattice bias it removes moved the radius by 35 % at 10 MPa, 1.52 m on the
  lattice against 1.08-1.12 m jittered, on a 4 m model);
* every run ended by arrest, not by end_time (otherwise the radius is the run's, not the rock's);
* no six-fold pattern: the six-fold angular harmonic H_6 = |sum L e^(6i theta)| / sum L of the main
  cracks beyond the crushed zone (summary crack_rose, analysis/fracture_reach.hpp) stays below
  0.25 on every seed. Measured 0.13 / 0.12 / 0.09; the unjittered lattice gives 0.16 (its rows near
  the hole follow the wall, so the polar pattern stays weak); a random set of N equal radial cracks
  has E[H] = sqrt(pi / 4N), 0.16 for N = 30, so 0.25 admits the scatter of about 13 cracks;
* the mesh rotated against the problem: anisotropic stress (30 / 10 MPa) with its major axis along
  x and then turned by 37 degrees (in_situ.shear) on the same mesh. The radii agree within 10 % and
  the cracks' preferred axis (direction of the harmonic H_2) follows the stress within 15 degrees
  (measured 0.636 / 0.645 m, axes at 6 and 37 degrees).

Usage: /usr/bin/python3 tests/verification/mesh_objectivity/mesh_objectivity_test.py /path/to/brisance
"""
import json
import math
import statistics
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]
BASE = ROOT / "tests" / "regression" / "pif_single_hole" / "base.toml"
SEEDS = (1, 2, 3)
TOLERANCE = 0.10
BRISANCE = None


MAJOR, MINOR, TURN = 30.0, 10.0, 37.0  # MPa, MPa, degrees


def rotated_stress(degrees):
    """in_situ overrides (compressive positive) for the principal stresses MAJOR along `degrees`
    from x and MINOR across it."""
    c, s = math.cos(math.radians(degrees)), math.sin(math.radians(degrees))
    xx, yy, xy = MAJOR * c * c + MINOR * s * s, MAJOR * s * s + MINOR * c * c, (MAJOR - MINOR) * s * c
    return [f'in_situ.horizontal="{xx:.6f} MPa"', f'in_situ.vertical="{yy:.6f} MPa"', f'in_situ.shear="{xy:.6f} MPa"']


def run_seed(folder, seed, name=None, extra=()):
    out = folder / (name or f"seed_{seed}")
    overrides = ["hole[0].liner=true", f"mesh.seed={seed}", "run.stop_at_arrest=true", 'run.arrest_time="0.5 ms"',
                 'run.end_time="5 ms"', *extra]
    args = [BRISANCE, "run", str(BASE), "-o", str(out), "--threads", "2"]
    for item in overrides:
        args += ["--set", item]
    result = subprocess.run(args, capture_output=True, text=True, timeout=1200)
    if result.returncode != 0:
        raise AssertionError(f"seed {seed}: exit {result.returncode}\n{result.stdout}{result.stderr}")
    return json.loads((out / "summary.json").read_text())


class MeshObjectivityTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        with tempfile.TemporaryDirectory(prefix="brisance_objectivity_") as tmp:
            cls.summaries = {seed: run_seed(Path(tmp), seed) for seed in SEEDS}
            cls.turned = {angle: run_seed(Path(tmp), 1, f"turned_{angle:g}", rotated_stress(angle)) for angle in (0.0, TURN)}

    def test_runs_end_at_arrest(self):
        for seed, summary in self.summaries.items():
            self.assertEqual(summary["run"]["stopped_by"], "arrest", f"seed {seed}")
            self.assertEqual(summary["mesh"]["seed"], seed)

    def test_fracturing_radius_is_the_same_on_every_mesh(self):
        radii = {seed: s["holes"]["blasthole"]["equivalent_radius"] for seed, s in self.summaries.items()}
        mean = statistics.mean(radii.values())
        print(f"equivalent radius by mesh seed: {radii}, mean {mean:.4g} m", file=sys.stderr)
        for seed, radius in radii.items():
            self.assertLessEqual(abs(radius - mean), TOLERANCE * mean, f"seed {seed}: {radius:.4g} m, mean {mean:.4g} m")

    def test_no_six_fold_pattern(self):
        for seed, summary in self.summaries.items():
            rose = summary["holes"]["blasthole"]["crack_rose"]
            print(f"seed {seed}: H_6 = {rose['harmonic_6']:.3f}, H_2 = {rose['harmonic_2']:.3f}", file=sys.stderr)
            self.assertLess(rose["harmonic_6"], 0.25, f"seed {seed}")

    def test_cracks_follow_the_stress_not_the_mesh(self):
        radii, axes = {}, {}
        for angle, summary in self.turned.items():
            self.assertEqual(summary["run"]["stopped_by"], "arrest", f"turned {angle}")
            hole = summary["holes"]["blasthole"]
            radii[angle] = hole["equivalent_radius"]
            axes[angle] = hole["crack_rose"]["harmonic_2_direction_degrees"]
            # Axes are modulo 180 degrees.
            off = (axes[angle] - angle + 90.0) % 180.0 - 90.0
            print(f"stress turned {angle:g} deg: radius {radii[angle]:.4g} m, crack axis {axes[angle]:.1f} deg, "
                  f"H_2 {hole['crack_rose']['harmonic_2']:.3f}", file=sys.stderr)
            self.assertLess(abs(off), 15.0, f"crack axis {axes[angle]:.1f} deg for stress along {angle:g} deg")
            self.assertGreater(hole["crack_rose"]["harmonic_2"], 0.15, "a 3:1 stress ratio must give a preferred axis")
        mean = statistics.mean(radii.values())
        for angle, radius in radii.items():
            self.assertLessEqual(abs(radius - mean), TOLERANCE * mean, f"turned {angle:g}: {radius:.4g} m, mean {mean:.4g} m")


if __name__ == "__main__":
    BRISANCE = sys.argv.pop(1)
    unittest.main()
