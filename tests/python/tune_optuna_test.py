"""examples/tune_optuna.py on a tiny budget finds what `fleet sweep` finds on the same grid."""

import json
import os
import re
import subprocess
import sys
import tempfile
import unittest

SOURCE = os.environ.get("FLEET_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BINARY = os.environ.get("FLEET_BINARY", os.path.join(SOURCE, "build", "fleet"))
EXAMPLE = os.path.join(SOURCE, "examples", "tune_optuna.py")
WORLD = os.path.join(SOURCE, "worlds", "three_robots.yaml")

try:
    import optuna  # noqa: F401
    HAVE_OPTUNA = True
except ImportError:
    HAVE_OPTUNA = False


def best_line(output):
    match = re.search(r"^best trial \d+: weights.turn=(\S+) coordination.idle=(\S+) -> (\w+) (\S+)$",
                      output, re.M)
    if not match:
        raise AssertionError("no best trial in:\n" + output)
    return float(match[1]), float(match[2]), match[3], float(match[4])


@unittest.skipUnless(HAVE_OPTUNA, "Debian's python3-optuna is not installed")
class TuneOptuna(unittest.TestCase):
    def sweep_best(self, metric):
        with tempfile.TemporaryDirectory() as out:
            subprocess.run([BINARY, "sweep", WORLD, "--param", "weights.turn=0,2",
                            "--param", "coordination.idle=0,5", "--metric", metric, "--no-plots",
                            "--jobs", "1", "--out", out + "/s"], check=True, capture_output=True)
            with open(out + "/s/best.json") as f:
                return json.load(f)["worlds"][0]

    def run_example(self, *args):
        return subprocess.run([sys.executable, EXAMPLE, "--world", WORLD, *args], check=True,
                              capture_output=True, text=True, env=dict(os.environ)).stdout

    def test_a_two_by_two_grid_gives_the_sweeps_best(self):
        for metric in ("idle_time", "makespan"):
            with self.subTest(metric=metric):
                best = self.sweep_best(metric)
                out = self.run_example("--grid", "0,2", "0,5", "--metric", metric)
                turn, idle, name, value = best_line(out)
                self.assertEqual(name, metric)
                self.assertEqual(out.count("\ntrial ") + out.startswith("trial "), 4)  # every cell
                self.assertAlmostEqual(value, best[metric], delta=1e-4 * max(1.0, abs(value)))

    def test_a_seeded_search_repeats_itself(self):
        a = self.run_example("--trials", "3", "--seed", "7")
        b = self.run_example("--trials", "3", "--seed", "7")
        self.assertEqual(a, b)
        turn, idle, name, _ = best_line(a)
        self.assertTrue(0.0 <= turn <= 2.0 and 0.0 <= idle <= 5.0)
        self.assertEqual(name, "idle_time")


if __name__ == "__main__":
    unittest.main()
