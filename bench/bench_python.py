"""The Python module against the C++ it calls: the cost of going through Python.

  1. run(): the two-car ten-second study of bench_runtime (lane-keeping drivers, crosswind 10 m/s)
     on the default model: the whole call (scenario check, study construction, the study, the
     hand-over of its series) against the study loop alone (Study.wall_seconds, timed in C++).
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

import overtake

binary = sys.argv[1] if len(sys.argv) > 1 else "build/release/bin/overtake"
rounds = int(sys.argv[2]) if len(sys.argv) > 2 else 5
model = overtake.load_model("data/rom/default.h5")
scenario = "data/scenarios/paper_overtaking_lane_keeping.yaml"
over = {"time.duration": 10.0}
call, loop, py_sweep, cli_sweep = [], [], [], []
with tempfile.TemporaryDirectory() as tmp:
    for k in range(rounds):
        t0 = time.perf_counter()
        st = overtake.run(scenario, model, over)
        call.append(time.perf_counter() - t0)
        loop.append(st.wall_seconds)
        t0 = time.perf_counter()
        rows = overtake.sweep("data/scenarios/sweep_example.yaml", model, threads=2)
        py_sweep.append(time.perf_counter() - t0)
        out = os.path.join(tmp, f"cli{k}")
        t0 = time.perf_counter()
        subprocess.run([binary, "sweep", "data/scenarios/sweep_example.yaml", "--parallel", "2", "--out", out],
                       check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        cli_sweep.append(time.perf_counter() - t0)
m = statistics.median
print(f"run(), two-car 10 s study: {1e3 * m(call):.1f} ms the call, {1e3 * m(loop):.1f} ms the study loop in C++ "
      f"(ratio {m(call) / m(loop):.3f}; {10.0 / m(call):.0f}x real time)")
print(f"sweep(), {len(rows)} runs on 2 threads: {1e3 * m(py_sweep):.0f} ms; overtake sweep --parallel 2: {1e3 * m(cli_sweep):.0f} ms "
      f"(ratio {m(py_sweep) / m(cli_sweep):.3f})")
