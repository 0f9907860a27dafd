#!/usr/bin/python3
"""Python module benchmark (issue 17): fleet.run against the CLI, and runs in Python threads.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_bench.py [--repeat 7]

1. `fleet.run` of worlds/crossing.yaml (median of --repeat runs, threads=1) against the CLI's
   in-process time for the same run: plan + coordinate + simulate of `fleet run --no-frames`'s
   timings.json (median of --repeat runs; loading and writing files are the CLI's own costs).
2. Four worlds (the warehouse with four idle weights) run in four Python threads at once against the same four one after another
   (threads=1 each, so the overlap comes from the GIL being released, not from Fleet's pool).
"""

import argparse
import json
import os
import resource
import statistics
import subprocess
import tempfile
import threading
import time

import fleet

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BINARY = os.path.join(ROOT, "build", "fleet")
FOUR_IDLE = [0.5, 1.0, 1.5, 2.0]  # four warehouse worlds of about the same cost


def cli_in_process(world, repeat):
    times = []
    with tempfile.TemporaryDirectory() as out:
        for k in range(repeat):
            subprocess.run([BINARY, "run", world, "--no-frames", "--out", f"{out}/r{k}"], check=True,
                           capture_output=True)
            with open(f"{out}/r{k}/timings.json") as f:
                t = json.load(f)["worlds"][0]
            times.append(t["plan"] + t["coordinate"] + t["simulate"])
    return statistics.median(times)


def python_run(world, repeat):
    w = fleet.load_world(world)
    times = []
    for _ in range(repeat):
        began = time.perf_counter()
        fleet.run(w, threads=1)
        times.append(time.perf_counter() - began)
    return statistics.median(times)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeat", type=int, default=7)
    args = parser.parse_args()
    crossing = os.path.join(ROOT, "worlds", "crossing.yaml")
    cli = cli_in_process(crossing, args.repeat)
    py = python_run(crossing, args.repeat)
    print(f"crossing: fleet.run {py * 1e3:.2f} ms, CLI in-process {cli * 1e3:.2f} ms "
          f"(ratio {py / cli:.3f})")

    warehouse = os.path.join(ROOT, "worlds", "warehouse.yaml")
    worlds = [fleet.load_world(warehouse, {"coordination.idle": v}) for v in FOUR_IDLE]
    sequential, threaded = [], []
    cpu = {"sequential": [], "threads": []}      # CPU seconds of the whole process (all threads)
    faults = {"sequential": [], "threads": []}   # minor page faults

    def measured(kind, work, into):
        faults_before = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
        cpu_before = time.process_time()
        began = time.perf_counter()
        work()
        into.append(time.perf_counter() - began)
        cpu[kind].append(time.process_time() - cpu_before)
        faults[kind].append(resource.getrusage(resource.RUSAGE_SELF).ru_minflt - faults_before)

    def one_after_another():
        for w in worlds:
            fleet.run(w, threads=1)

    def in_threads():
        threads = [threading.Thread(target=fleet.run, args=(w,), kwargs={"threads": 1})
                   for w in worlds]
        for t in threads:
            t.start()
        for t in threads:
            t.join()

    for _ in range(max(3, args.repeat // 2)):
        measured("sequential", one_after_another, sequential)
        measured("threads", in_threads, threaded)
    s, t = statistics.median(sequential), statistics.median(threaded)
    print(f"four warehouse worlds (coordination.idle {FOUR_IDLE}): one after another {s:.3f} s, four Python threads "
          f"{t:.3f} s (ratio {t / s:.3f}) on {os.cpu_count()} cores")
    cs, ct = statistics.median(cpu["sequential"]), statistics.median(cpu["threads"])
    print(f"  CPU {cs:.3f} s one after another, {ct:.3f} s in threads (x{ct / cs:.2f}); minor page "
          f"faults {statistics.median(faults['sequential']):.0f} and {statistics.median(faults['threads']):.0f}; "
          f"load average {os.getloadavg()[0]:.2f}")

if __name__ == "__main__":
    main()
