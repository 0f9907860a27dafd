"""The fleet Python module against the fleet binary: the same summaries, traces and plans."""

import csv
import glob
import json
import os
import subprocess
import sys
import tempfile
import threading
import time
import unittest

import fleet

SOURCE = os.environ.get("FLEET_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
BINARY = os.environ.get("FLEET_BINARY", os.path.join(SOURCE, "build", "fleet"))
WORLDS = sorted(glob.glob(os.path.join(SOURCE, "worlds", "*.yaml")))
BERLIN = os.path.join(SOURCE, "tests", "data", "movingai", "Berlin_1_256.map")


def cli_run(world, *extra):
    """summary.json and trace.csv rows of `fleet run WORLD --no-frames`."""
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([BINARY, "run", world, "--no-frames", "--out", out + "/r", *extra],
                       check=True, capture_output=True)
        with open(out + "/r/summary.json") as f:
            summary = json.load(f)
        with open(out + "/r/trace.csv", newline="") as f:
            rows = list(csv.reader(f))
    return summary, rows


class RunMatchesTheCli(unittest.TestCase):
    def test_every_shipped_world_has_the_cli_summary(self):
        self.assertGreaterEqual(len(WORLDS), 10)
        for path in WORLDS:
            if len(fleet.load_world(path).robots) > 100:
                continue  # city1000: minutes per run; the scaling benchmark runs it
            with self.subTest(world=os.path.basename(path)):
                summary, rows = cli_run(path)
                result = fleet.run(fleet.load_world(path))
                self.assertEqual(result.summary, summary)
                self.assertEqual(len(result.trace), len(rows) - 1)  # a header line

    def test_the_trace_holds_the_cli_numbers(self):
        path = os.path.join(SOURCE, "worlds", "crossing.yaml")
        _, rows = cli_run(path)
        result = fleet.run(fleet.load_world(path), threads=1)
        header, body = rows[0], rows[1:]
        self.assertEqual(list(result.trace.dtype.names), ["t", "robot", "x", "y", "vx", "vy", "mode"])
        column = {name: header.index(name) for name in header}
        for k in (0, 1, len(body) // 2, len(body) - 1):
            row, rec = body[k], result.trace[k]
            self.assertEqual(result.robots[rec["robot"]], row[column["robot"]])
            self.assertEqual(fleet.MODES[rec["mode"]], row[column["mode"]])
            for name in ("x", "y", "vx", "vy"):
                self.assertEqual(float(row[column[name]]), rec[name], (k, name))
            self.assertEqual(float(row[column["t"]]), rec["t"])

    def test_overrides_are_the_cli_params(self):
        path = os.path.join(SOURCE, "worlds", "crossing.yaml")
        summary, _ = cli_run(path, "--param", "coordination.idle=2.5", "--param", "robots.Jay.speed=0.5")
        world = fleet.load_world(path, {"coordination.idle": 2.5, "robots.Jay.speed": 0.5})
        self.assertEqual(fleet.run(world).summary, summary)
        plain = fleet.run(fleet.load_world(path)).summary
        self.assertNotEqual(plain["makespan"], summary["makespan"])

    def test_yaml_text_loads_like_a_file(self):
        text = ("name: tiny\ngrid: {width: 6, height: 3}\n"
                "robots:\n  - {name: Ana, start: [0, 1], goal: [5, 1]}\n")
        result = fleet.run(fleet.load_world(text))
        self.assertEqual(result.summary["status"], "ok")
        self.assertTrue(result.summary["robots"][0]["reached_goal"])
        last = result.trace[-1]
        self.assertAlmostEqual(last["x"], 5.0, delta=0.1)
        self.assertEqual(fleet.MODES[last["mode"]], "arrived")


class Errors(unittest.TestCase):
    def test_a_bad_world_raises_world_error_with_its_location(self):
        text = "grid: {width: 6, height: 3}\nrobots:\n  - {name: Ana, start: [0, 1], goal: [9, 1]}\n"
        with self.assertRaises(fleet.WorldError) as caught:
            fleet.load_world(text)
        e = caught.exception
        self.assertEqual((e.file, e.line, e.field), ("<string>", 3, "robots[0].goal"))
        self.assertGreater(e.column, 1)
        self.assertIn("outside", e.message)
        self.assertTrue(str(e).startswith("<string>:3:"))
        self.assertIsInstance(e, ValueError)

    def test_a_missing_file_and_a_bad_override(self):
        with self.assertRaises(fleet.WorldError) as caught:
            fleet.load_world("no/such/world.yaml")
        self.assertEqual(caught.exception.file, "no/such/world.yaml")
        crossing = os.path.join(SOURCE, "worlds", "crossing.yaml")
        with self.assertRaises(fleet.WorldError) as caught:
            fleet.load_world(crossing, {"coordination.idle": -1})
        self.assertIn("coordination.idle", str(caught.exception))
        with self.assertRaises(TypeError):
            fleet.load_world(crossing, {"coordination.idle": [1, 2]})
        with self.assertRaises(ValueError):
            fleet.run(fleet.load_world(crossing), threads=0)


class Threads(unittest.TestCase):
    def test_runs_release_the_gil(self):
        world = fleet.load_world(os.path.join(SOURCE, "worlds", "warehouse.yaml"))
        done = threading.Event()
        results = []

        def work():
            results.append(fleet.run(world, threads=1))
            done.set()

        worker = threading.Thread(target=work)
        began = time.monotonic()
        worker.start()
        ticks = 0
        while not done.is_set():  # this loop runs only while the worker does not hold the GIL
            ticks += 1
            time.sleep(0.001)
        worker.join()
        elapsed = time.monotonic() - began
        self.assertEqual(results[0].summary["status"], "ok")
        # with the GIL held for the whole run the loop would tick once or twice
        self.assertGreater(ticks, max(3, int(elapsed * 1000 * 0.2)), (ticks, elapsed))

    def test_threads_give_the_same_results(self):
        world = fleet.load_world(os.path.join(SOURCE, "worlds", "three_robots.yaml"))
        outs = [None] * 3

        def work(k):
            outs[k] = fleet.run(world, threads=1 + k)

        threads = [threading.Thread(target=work, args=(k,)) for k in range(3)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        self.assertEqual(outs[0].summary, outs[1].summary)
        self.assertEqual(outs[0].summary, outs[2].summary)
        self.assertEqual(outs[0].trace.tobytes(), outs[2].trace.tobytes())


class TraceBuffers(unittest.TestCase):
    def test_a_kept_trace_is_not_reused_and_a_freed_one_is_refilled_whole(self):
        crossing = fleet.load_world(os.path.join(SOURCE, "worlds", "crossing.yaml"))
        three = fleet.load_world(os.path.join(SOURCE, "worlds", "three_robots.yaml"))
        kept = fleet.run(crossing, threads=1).trace
        copy = kept.tobytes()  # (ndarray.copy would not keep the padding bytes)
        for _ in range(3):  # their buffers go back to the pool and come out again
            fleet.run(three, threads=1)
            fleet.run(crossing, threads=1)
        self.assertEqual(kept.tobytes(), copy)
        again = fleet.run(crossing, threads=1).trace
        self.assertEqual(again.tobytes(), copy)  # same rows, nothing left over
        self.assertEqual(len(fleet.run(three, threads=1).trace) % 3, 0)  # one row per robot per step


class Plan(unittest.TestCase):
    def test_a_movingai_query_matches_fleet_plan(self):
        out = subprocess.run([BINARY, "plan", "--map", BERLIN, "--start", "10,12", "--goal", "240,230",
                              "--json"], check=True, capture_output=True, text=True).stdout
        cli = json.loads(out)
        plan = fleet.plan(BERLIN, (10, 12), (240, 230))
        self.assertEqual(plan.status, cli["status"])
        self.assertEqual(plan.cost, cli["cost"])
        self.assertEqual(plan.expansions, cli["expansions"])
        self.assertEqual([list(c) for c in plan.path], cli["path"])

    def test_on_a_world_and_bad_cells(self):
        world = fleet.load_world(os.path.join(SOURCE, "worlds", "crossing.yaml"))
        plan = fleet.plan(world, (0, 10), (20, 10))
        self.assertEqual(plan.path[0], (0, 10))
        self.assertEqual(plan.path[-1], (20, 10))
        self.assertAlmostEqual(plan.cost, 20.0, delta=1e-9)
        with self.assertRaises(ValueError):
            fleet.plan(world, (0, 10), (99, 10))


class Frames(unittest.TestCase):
    def test_frames_dir_gets_the_frames(self):
        world = fleet.load_world(
            "name: tiny\ngrid: {width: 6, height: 3}\nrender: {width: 64, height: 64, fps: 2}\n"
            "robots:\n  - {name: Ana, start: [0, 1], goal: [5, 1]}\n")
        with tempfile.TemporaryDirectory() as d:
            result = fleet.run(world, frames_dir=d)
            frames = sorted(os.listdir(d))
            self.assertEqual(len(frames), result.summary["frames_written"])
            self.assertGreaterEqual(len(frames), 10)  # 5 s at 2 frames/s
            with open(os.path.join(d, frames[0]), "rb") as f:
                self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        with open("/proc/self/maps") as f:
            self.assertIn("libfleet_gl.so", f.read())  # drawn by the GL module, opened now


TINY = "name: tiny\ngrid: {width: 6, height: 3}\nrobots:\n  - {name: Ana, start: [0, 1], goal: [5, 1]}\n"


def python(code, **env):
    """stdout of `code` run by this Python in a fresh process (the GL module opens once)."""
    return subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True,
                          env={**os.environ, **env}).stdout


class GlModule(unittest.TestCase):
    def test_import_and_headless_runs_map_neither_osmesa_nor_llvm(self):
        maps = python("import fleet\nfleet.run(fleet.load_world(%r))\n"
                      "print(open('/proc/self/maps').read())" % TINY)
        self.assertIn("/fleet.", maps)  # the maps are this process's, with the module
        for lib in ("libOSMesa", "libLLVM", "libfleet_gl"):
            self.assertNotIn(lib, maps)

    def test_a_missing_gl_module_is_an_error_naming_the_places_tried(self):
        with tempfile.TemporaryDirectory() as d:
            out = python("import fleet\nw = fleet.load_world(%r)\ntry:\n"
                         "    fleet.run(w, frames_dir=%r)\nexcept RuntimeError as e:\n    print(e)\n"
                         "print(fleet.run(w).summary['status'])" % (TINY, d + "/frames"),
                         FLEET_GL_MODULE="/nonexistent/libfleet_gl.so")
            self.assertIn("/nonexistent/libfleet_gl.so: not found", out)
            self.assertIn("without frames_dir", out)
            self.assertTrue(out.endswith("ok\n"), out)  # headless runs still work
            self.assertFalse(os.path.exists(d + "/frames"))


if __name__ == "__main__":
    unittest.main()
