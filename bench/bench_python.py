"""The Python module against the C++ it calls: the cost of going through Python.

  1. run(): the two-car ten-second study of bench_runtime (lane-keeping drivers, crosswind 10 m/s)
     on the default model: the whole call against what it runs in C++, timed there: the study's
     construction (Study.construct_seconds: vehicle models, static equilibrium) and its loop
     (Study.wall_seconds). The difference is the scenario check and the hand-over.
  2. sweep(): data/scenarios/sweep_example.yaml on 2 threads against `overtake sweep --parallel 2`
     on the same file (the CLI also writes its table and risk maps).

Alternately, N rounds, the median of each. Run from the source folder on an idle machine:
    PYTHONPATH=build/release/python /usr/bin/python3 bench/bench_python.py build/release/bin/overtake [N]
"""
import os
import statistics
import subprocess
import sys
import tempfile
import time
import warnings

import overtake

warnings.simplefilter("ignore")  # the ten-second study runs past the model's X/L range, as bench_runtime's

binary = sys.argv[1] if len(sys.argv) > 1 else "build/release/bin/overtake"
rounds = int(sys.argv[2]) if len(sys.argv) > 2 else 5
model = overtake.load_model("data/rom/default.h5")
scenario = "data/scenarios/paper_overtaking_lane_keeping.yaml"
over = {"time.duration": 10.0}
call, loop, construct, py_sweep, cli_sweep = [], [], [], [], []
with tempfile.TemporaryDirectory() as tmp:
    for k in range(rounds):
        t0 = time.perf_counter()
        st = overtake.run(scenario, model, over)
        call.append(time.perf_counter() - t0)
        loop.append(st.wall_seconds)
        construct.append(st.construct_seconds)
        t0 = time.perf_counter()
        rows = overtake.sweep("data/scenarios/sweep_example.yaml", model, threads=2)
        py_sweep.append(time.perf_counter() - t0)
        out = os.path.join(tmp, f"cli{k}")
        t0 = time.perf_counter()
        subprocess.run([binary, "sweep", "data/scenarios/sweep_example.yaml", "--parallel", "2", "--out", out],
                       check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        cli_sweep.append(time.perf_counter() - t0)
m = statistics.median
cpp = [a + b for a, b in zip(loop, construct)]
print(f"run(), two-car 10 s study: {1e3 * m(call):.1f} ms the call; in C++ {1e3 * m(loop):.1f} ms the study loop + "
      f"{1e3 * m(construct):.1f} ms its construction (call / C++ {m([c / p for c, p in zip(call, cpp)]):.3f}; "
      f"{10.0 / m(loop):.0f}x real time in the loop)")
print(f"sweep(), {len(rows)} runs on 2 threads: {1e3 * m(py_sweep):.0f} ms; overtake sweep --parallel 2: {1e3 * m(cli_sweep):.0f} ms "
      f"(ratio {m(py_sweep) / m(cli_sweep):.3f})")
