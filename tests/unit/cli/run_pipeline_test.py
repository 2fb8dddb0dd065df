# SPDX-License-Identifier: GPL-3.0-or-later
"""End-to-end tests of the run pipeline (src/app/run_loop.hpp) through the command line: a run
never loses or fakes a result.

- an output folder that holds an earlier run's results is refused unless --overwrite, which
  removes the earlier run's files first;
- SIGINT and SIGTERM finish the step, write every output and exit 130 / 143;
- an inverted triangle stops the run with exit 3 even when the integrator stays stable;
- --threads is checked against the machine; duplicate probe names are bad input;
- probes.csv rows follow run.probe_interval while the peak velocity sees every step;
- `check` reports steps, wall time and output size, and warns of a delay after end_time.

Usage: /usr/bin/python3 tests/unit/cli/run_pipeline_test.py /path/to/brisance
"""
import json
import os
import re
import signal
import subprocess
import sys
import tempfile
import time
import unittest
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[3]
QUICKSTART = ROOT / "examples" / "quickstart" / "scenario.toml"
BRISANCE = None

EXIT_BAD_INPUT = 2
EXIT_NUMERICAL_FAILURE = 3
EXIT_SIGINT = 130
EXIT_SIGTERM = 143
# The quickstart on a coarse mesh: about 1500 triangles and 90 steps.
REDUCED = ['run.end_time="0.2 ms"', 'mesh.size_max="100 mm"', 'mesh.size_at_holes="20 mm"']


def sets(items):
    return [arg for item in items for arg in ("--set", item)]


def brisance(*args, cwd=None, timeout=300):
    return subprocess.run([BRISANCE, *map(str, args)], cwd=cwd, capture_output=True, text=True, timeout=timeout)


def describe(result):
    return f"exit {result.returncode}\n--- stdout ---\n{result.stdout}\n--- stderr ---\n{result.stderr}"


class PipelineTest(unittest.TestCase):
    def setUp(self):
        self._tmp = tempfile.TemporaryDirectory(prefix="brisance_pipeline_")
        self.tmp = Path(self._tmp.name)

    def tearDown(self):
        self._tmp.cleanup()

    def assertExit(self, result, code):
        self.assertEqual(result.returncode, code, f"expected exit {code}; got {describe(result)}")

    def summary(self, folder):
        return json.loads((folder / "summary.json").read_text())

    # ------------------------------------------------------------------------------ output folder
    def test_existing_results_refused_then_overwritten(self):
        out = self.tmp / "out"
        self.assertExit(brisance("run", QUICKSTART, "-o", out, *sets(REDUCED)), 0)
        stale = out / "cracks.png"  # an output the next (elastic) run does not write
        stale.write_bytes(b"an earlier run's picture")
        mine = out / "notes.txt"  # not a Brisance output: never removed
        mine.write_text("the user's notes")
        before = (out / "summary.json").read_text()
        refused = brisance("run", QUICKSTART, "-o", out, *sets(REDUCED))
        self.assertExit(refused, EXIT_BAD_INPUT)
        self.assertIn("--overwrite", refused.stderr, "the refusal must say how to replace the results")
        self.assertIn(str(out), refused.stderr)
        self.assertEqual((out / "summary.json").read_text(), before, "a refused run must not touch the folder")
        self.assertExit(brisance("run", QUICKSTART, "-o", out, "--overwrite", *sets(REDUCED)), 0)
        self.assertFalse(stale.exists(), "--overwrite must remove the earlier run's files")
        self.assertTrue(mine.exists(), "--overwrite must leave files that are not a run's outputs")
        self.assertEqual(self.summary(out)["exit_status"], "success")

    def test_every_written_file_is_a_known_output(self):
        """--overwrite removes the names in output/output_folder.hpp: a run may write nothing else."""
        known = {"summary.json", "scenario.toml", "energy.csv", "probes.csv", "gas.csv", "holes.csv", "fragments.csv",
                 "passing.csv", "passing.png", "joints.csv", "fields.pvd", "fields", "particles.pvd", "particles",
                 "particles.vtu", "bonds.vtu", "cracks.vtu", "cracks.png", "insitu.vtu", "insitu.png", "mesh.vtu",
                 "boundary.vtu", "checkpoint"}
        out = self.tmp / "out"
        fracture = REDUCED + ['fracture.enabled=true']
        result = brisance("run", QUICKSTART, "-o", out, *sets(fracture))
        if result.returncode == EXIT_BAD_INPUT:  # the quickstart has no [fracture] table to enable
            result = brisance("run", QUICKSTART, "-o", out, *sets(REDUCED))
        self.assertExit(result, 0)
        written = {p.name for p in out.iterdir()}
        self.assertLessEqual(written, known, f"unlisted outputs: {sorted(written - known)}")

    # ------------------------------------------------------------------------------- interruption
    def interrupt(self, which, code):
        out = self.tmp / "out"
        # Long enough that the signal arrives mid-run (the reduced mesh takes minutes to reach 2 s).
        items = REDUCED[1:] + ['run.end_time="2 s"', 'run.output_interval="1 s"', 'run.energy_interval="10 us"',
                               'run.probe_interval="10 us"']
        process = subprocess.Popen([BRISANCE, "run", str(QUICKSTART), "-o", str(out), *sets(items)],
                                   stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        deadline = time.time() + 60
        while not (out / "fields.pvd").exists() and time.time() < deadline:  # the loop has started
            time.sleep(0.05)
        time.sleep(1.0)
        process.send_signal(which)
        stdout, stderr = process.communicate(timeout=120)
        self.assertEqual(process.returncode, code, f"exit {process.returncode}\n{stdout}\n{stderr}")
        summary = self.summary(out)
        self.assertEqual(summary["exit_status"], "interrupted")
        self.assertIn("stopped by", summary["error"])
        run = summary["run"]
        self.assertGreater(run["steps"], 0)
        self.assertLess(run["end_time"], 2.0)
        self.assertTrue((out / "fragments.csv").is_file(), "an interrupted run must write its fragments")
        energy = np.loadtxt(out / "energy.csv", delimiter=",", skiprows=1, ndmin=2)
        self.assertGreaterEqual(len(energy), 2, "energy.csv must be flushed when interrupted")
        self.assertGreaterEqual(energy[-1, 0], run["end_time"] - 10e-6 - 2 * run["time_step"],
                                "energy.csv must reach the state the run stopped at")
        probes = np.loadtxt(out / "probes.csv", delimiter=",", skiprows=1, ndmin=2)
        self.assertGreaterEqual(probes[-1, 0], run["end_time"] - 10e-6 - 2 * run["time_step"])
        times = [float(d.get("timestep")) for d in ET.parse(out / "fields.pvd").getroot().iter("DataSet")]
        self.assertAlmostEqual(times[-1], run["end_time"], delta=1e-12, msg="the last snapshot is the state reached")

    def test_sigterm(self):
        self.interrupt(signal.SIGTERM, EXIT_SIGTERM)

    def test_folder_held_by_a_live_run_is_refused(self):
        """A second run (even with --overwrite) or a resume into the folder of a run still writing is
        bad input naming that process, and deletes nothing; a lock left by a killed run is taken over."""
        out = self.tmp / "out"
        items = REDUCED[1:] + ['run.end_time="2 s"', 'run.output_interval="1 s"']
        process = subprocess.Popen([BRISANCE, "run", str(QUICKSTART), "-o", str(out), *sets(items)],
                                   stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        try:
            deadline = time.time() + 60
            while not (out / "fields.pvd").exists() and time.time() < deadline:  # the loop has started
                time.sleep(0.05)
            self.assertTrue((out / ".brisance-lock").is_file(), "a running run holds its folder")
            for args in (["run", QUICKSTART, "-o", out, "--overwrite", *sets(REDUCED)], ["resume", out]):
                second = brisance(*args)
                self.assertExit(second, EXIT_BAD_INPUT)
                self.assertIn(f"another brisance run (process {process.pid})", second.stderr)
            self.assertTrue((out / "energy.csv").is_file(), "the live run's files are untouched")
            self.assertIsNone(process.poll(), "the first run goes on")
        finally:
            process.send_signal(signal.SIGTERM)
            process.communicate(timeout=120)
        self.assertEqual(process.returncode, EXIT_SIGTERM)
        self.assertFalse((out / ".brisance-lock").exists(), "the lock goes with the run")
        # A lock whose process is gone (a run killed with SIGKILL) does not hold the folder.
        gone = subprocess.Popen(["true"])
        gone.wait()  # reaped: no process has that id now
        (out / ".brisance-lock").write_text(f"{gone.pid}\n")
        third = brisance("run", QUICKSTART, "-o", out, "--overwrite", *sets(REDUCED))
        self.assertExit(third, 0)
        self.assertFalse((out / ".brisance-lock").exists())

    def test_sigint(self):
        self.interrupt(signal.SIGINT, EXIT_SIGINT)

    # ------------------------------------------------------------------------ checkpoint / resume
    def resume_matches_whole_run(self, scenario, items, outputs, timings, snapshots):
        """Runs `scenario` whole, and again stopped by SIGTERM then resumed; the outputs must agree bit for bit."""
        whole, parts = self.tmp / "whole", self.tmp / "parts"
        self.assertExit(brisance("run", scenario, "-o", whole, "--threads", 1, *sets(items)), 0)
        process = subprocess.Popen([BRISANCE, "run", str(scenario), "-o", str(parts), "--threads", "1", *sets(items)],
                                   stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        deadline = time.time() + 60
        while not any(parts.glob("*.pvd")) and time.time() < deadline:  # the loop has started
            time.sleep(0.05)
        time.sleep(1.0)
        process.send_signal(signal.SIGTERM)
        stdout, stderr = process.communicate(timeout=120)
        self.assertEqual(process.returncode, EXIT_SIGTERM, f"the run ended before the signal?\n{stdout}\n{stderr}")
        self.assertEqual(self.summary(parts)["exit_status"], "interrupted")
        self.assertTrue((parts / "checkpoint" / "state.bin").is_file(), "an interrupted run leaves a checkpoint")
        resumed = brisance("resume", parts, "--threads", 1)
        self.assertExit(resumed, 0)
        self.assertFalse((parts / "checkpoint").exists(), "a complete run removes its checkpoint")
        for name in outputs:
            self.assertEqual((whole / name).read_bytes(), (parts / name).read_bytes(), f"{name} differs after resume")
        for vtu in (whole / snapshots).glob("*.vtu"):
            self.assertEqual(vtu.read_bytes(), (parts / snapshots / vtu.name).read_bytes(), f"{vtu.name} differs")
        a, b = self.summary(whole), self.summary(parts)
        for summary in (a, b):
            for section, key in timings:
                summary[section].pop(key, None)
        self.assertEqual(a, b, "summary.json differs after resume (timings aside)")
        return a

    def test_interrupted_fdem_run_resumes_bit_identically(self):
        """A blast with fracture, contact and breaking joints (the regression case, 0.5 ms: several seconds)."""
        summary = self.resume_matches_whole_run(
            ROOT / "tests" / "regression" / "blast_fracture" / "scenario.toml", ['run.end_time="0.5 ms"'],
            ("energy.csv", "probes.csv", "fragments.csv", "holes.csv", "passing.csv", "fields.pvd"),
            (("run", "wall_seconds"), ("run", "triangle_steps_per_second"), ("run", "phase_seconds")), "fields")
        self.assertGreater(summary["fracture"]["broken_joints"], 0)

    def test_interrupted_bonded_particle_run_resumes_bit_identically(self):
        """The bonded-particle example (1675 disks, a blast that breaks bonds), 2 ms: several seconds."""
        summary = self.resume_matches_whole_run(
            ROOT / "examples" / "bonded_particles" / "scenario.toml", ['run.end_time="2 ms"'],
            ("energy.csv", "fragments.csv", "passing.csv", "particles.pvd", "particles.vtu", "bonds.vtu"),
            (("run", "wall_seconds"), ("run", "loop_seconds"), ("run", "particle_steps_per_second"),
             ("packing", "seconds"), ("packing", "from_cache")), "particles")
        self.assertGreater(summary["fracture"]["broken_bonds"], 0)

    def test_resume_without_checkpoint_is_bad_input(self):
        out = self.tmp / "out"
        self.assertExit(brisance("run", QUICKSTART, "-o", out, *sets(REDUCED)), 0)
        result = brisance("resume", out)
        self.assertExit(result, EXIT_BAD_INPUT)
        self.assertIn("no checkpoint", result.stderr)

    # ------------------------------------------------------------------------ inverted elements
    def test_inverted_triangles_stop_the_run(self):
        """A step pressure of 100 GPa inverts the triangles at the hole wall within a few steps; with a
        tenth of the critical step the integrator does not blow up, so only the Jacobian check can stop it."""
        text = QUICKSTART.read_text().replace('charge = "seed_charge"', 'charge = "crush"')
        text += '\n[[pressure]]\nname = "crush"\nshape = "step"\nvalue = "100 GPa"\nramp_time = "2 us"\n'
        scenario = self.tmp / "crush.toml"
        scenario.write_text(text)
        out = self.tmp / "out"
        items = REDUCED + ['run.time_step_safety=0.1', 'run.end_time="40 us"', 'run.output_interval="5 us"']
        result = brisance("run", scenario, "-o", out, *sets(items))
        self.assertExit(result, EXIT_NUMERICAL_FAILURE)
        self.assertRegex(result.stderr, r"triangle \d+ .*(inverted|collapsed) at step \d+ \(t = [-+0-9.e]+ s\): J = ")
        summary = self.summary(out)
        self.assertEqual(summary["exit_status"], "numerical_failure")
        self.assertTrue((out / "fields.pvd").is_file(), "the snapshots written so far must be kept")

    # ------------------------------------------------------------------------------- arguments
    def test_threads_checked(self):
        for bad in ("0", "100000", "two"):
            result = brisance("run", QUICKSTART, "-o", self.tmp / "x", "--threads", bad)
            self.assertExit(result, EXIT_BAD_INPUT)
            self.assertRegex(result.stderr, r"from 1 to \d+", f"--threads {bad}: the message must give the range")
            self.assertLess(len(result.stderr), 600, "no 300-digit range")
        self.assertFalse((self.tmp / "x").exists())

    def test_duplicate_probe_names(self):
        text = QUICKSTART.read_text().replace('name = "r500"', 'name = "r250"')
        scenario = self.tmp / "twice.toml"
        scenario.write_text(text)
        result = brisance("check", scenario)
        self.assertExit(result, EXIT_BAD_INPUT)
        self.assertIn("r250", result.stderr)
        self.assertIn(str(scenario), result.stderr)

    def test_calibrate_length_needs_a_unit(self):
        result = brisance("calibrate", QUICKSTART, "--element-size", "2.5", "-o", self.tmp / "c")
        self.assertExit(result, EXIT_BAD_INPUT)
        self.assertIn("--element-size", result.stderr)
        self.assertIn("unit", result.stderr)

    # --------------------------------------------------------------------------- output volume
    def test_probe_interval_and_peak_velocity(self):
        out = self.tmp / "out"
        items = REDUCED + ['run.probe_interval="20 us"']
        self.assertExit(brisance("run", QUICKSTART, "-o", out, *sets(items)), 0)
        summary = self.summary(out)
        data = np.loadtxt(out / "probes.csv", delimiter=",", skiprows=1, ndmin=2)
        steps, dt, end = summary["run"]["steps"], summary["run"]["time_step"], summary["run"]["end_time"]
        self.assertLess(len(data), steps / 2, "rows every 20 us, not every step")
        self.assertGreaterEqual(len(data), 10)
        gaps = np.diff(data[:, 0])
        # A row falls on the first step within half a step of its time: gaps of the interval ± one step.
        self.assertTrue(np.all(gaps[:-1] >= 20e-6 - dt - 1e-12), f"rows closer than the interval: {gaps}")
        self.assertTrue(np.all(gaps <= 20e-6 + dt + 1e-12), f"rows further apart than the interval: {gaps}")
        self.assertAlmostEqual(data[-1, 0], end, delta=1e-12, msg="the last step has a row")
        for k, name in enumerate(("r250", "r500")):
            ppv = summary["probes"][name]["ppv"]
            rows = np.hypot(data[:, 1 + 5 * k], data[:, 2 + 5 * k])
            # The peak over every step is at least the peak over the rows (and is sampled every step).
            self.assertGreaterEqual(ppv, rows.max() * (1 - 1e-12), name)
            self.assertGreater(ppv, 0.0)

    def test_check_reports_cost_and_warnings(self):
        text = QUICKSTART.read_text().replace('charge = "seed_charge"', 'charge = "seed_charge"\ndelay = "1 ms"')
        scenario = self.tmp / "late.toml"
        scenario.write_text(text)
        result = brisance("check", scenario, *sets(REDUCED))
        self.assertExit(result, 0)
        self.assertRegex(result.stdout, r"run: \d+ steps, at least [0-9.e+-]+ s of wall time .* about [0-9.e+-]+ MB of output")
        self.assertIn("never fires", result.stdout)
        # A 100 s end_time with snapshots every 10 us would write terabytes: check warns.
        huge = brisance("check", QUICKSTART, *sets(REDUCED[1:] + ['run.end_time="100 s"', 'run.output_interval="10 us"']))
        self.assertExit(huge, 0)
        self.assertIn("GB", huge.stdout)
        self.assertIn("warning", huge.stdout)
        # With an in-situ stress the relaxation comes first, and check says what it costs.
        self.assertNotIn("in-situ stress", result.stdout)
        stressed = brisance("check", QUICKSTART, *sets(REDUCED + ['in_situ.horizontal="10 MPa"', 'in_situ.vertical="10 MPa"']))
        self.assertExit(stressed, 0)
        pattern = (r"in-situ stress first: {}about ([1-9]\d*) relaxation steps of [0-9.e+-]+ s \(scaled masses\), "
                   r"about [0-9.e+-]+ s of wall time")
        after_solve = re.search(pattern.format(r"a static solve, then "), stressed.stdout)
        self.assertIsNotNone(after_solve, stressed.stdout)
        # Dynamic relaxation alone ramps the load up first: more steps than the hold after a solve.
        relaxed = brisance("check", QUICKSTART, *sets(REDUCED + ['in_situ.horizontal="10 MPa"', 'in_situ.vertical="10 MPa"',
                                                                'in_situ.method="relaxation"']))
        alone = re.search(pattern.format(""), relaxed.stdout)
        self.assertIsNotNone(alone, relaxed.stdout)
        self.assertGreater(int(alone.group(1)), 4 * int(after_solve.group(1)))


if __name__ == "__main__":
    if len(sys.argv) < 2 or not os.access(sys.argv[1], os.X_OK):
        sys.exit(f"usage: {sys.argv[0]} /path/to/brisance [unittest options]")
    BRISANCE = os.path.abspath(sys.argv.pop(1))
    unittest.main()
