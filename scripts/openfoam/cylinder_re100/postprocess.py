#!/usr/bin/env python3
"""Post-process the pimpleFoam Re = 100 cylinder run (plain python3, no numpy).

    python3 postprocess.py CASE_DIR [T_STATS]

Reads CASE_DIR/postProcessing/forceCoeffs/*/coefficient.dat (or forceCoeffs.dat), the cell
count from constant/polyMesh/owner, the time steps and Courant numbers from log.pimpleFoam and
the solver's wall seconds from solver_wall_s (written by Allrun). Prints mean Cd over
t >= T_STATS (default: the second half of the run), the Strouhal number from the upward zero
crossings of Cl over the same window, rms Cl, and cells x steps / wall seconds.
"""
import glob
import math
import os
import re
import sys


def read_coefficients(case):
    files = sorted(glob.glob(os.path.join(case, "postProcessing", "forceCoeffs", "*", "coefficient*.dat")))
    if not files:
        files = sorted(glob.glob(os.path.join(case, "postProcessing", "forceCoeffs", "*", "forceCoeffs*.dat")))
    if not files:
        sys.exit("postprocess: no forceCoeffs output under %s/postProcessing" % case)
    rows = {}
    for name in files:
        header = None
        with open(name) as f:
            for line in f:
                if line.startswith("#"):
                    words = line[1:].split()
                    if words and words[0] == "Time":
                        header = words
                    continue
                if header is None or not line.strip():
                    continue
                values = line.split()
                if len(values) != len(header):
                    continue  # a line cut off by a stopped run
                rec = dict(zip(header, (float(v) for v in values)))
                rows[rec["Time"]] = rec  # a restart overwrites the overlap
    times = sorted(rows)
    return times, [rows[t]["Cd"] for t in times], [rows[t]["Cl"] for t in times]


def cell_count(case):
    with open(os.path.join(case, "constant", "polyMesh", "owner"), errors="replace") as f:
        head = f.read(4096)
    m = re.search(r"nCells:\s*(\d+)", head)
    return int(m.group(1)) if m else None


def log_stats(case, t_stats):
    steps, co_max, co_max_late, exec_s = 0, 0.0, 0.0, None
    t = 0.0
    path = os.path.join(case, "log.pimpleFoam")
    if not os.path.exists(path):
        return None, None, None, None
    with open(path) as f:
        for line in f:
            if line.startswith("Time = "):
                steps += 1
                t = float(line.split()[2])
            elif line.startswith("Courant Number"):
                co = float(line.split()[-1])
                co_max = max(co_max, co)
                if t >= t_stats:
                    co_max_late = max(co_max_late, co)
            elif line.startswith("ExecutionTime"):
                exec_s = float(line.split()[2])
    return steps, co_max, co_max_late, exec_s


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    case = sys.argv[1]
    times, cd, cl = read_coefficients(case)
    t_end = times[-1]
    t_stats = float(sys.argv[2]) if len(sys.argv) > 2 else 0.5 * t_end
    idx = [i for i, t in enumerate(times) if t >= t_stats]
    cd_w = [cd[i] for i in idx]
    cl_w = [cl[i] for i in idx]
    t_w = [times[i] for i in idx]

    mean_cd = sum(cd_w) / len(cd_w)
    mean_cl = sum(cl_w) / len(cl_w)
    rms_cl = math.sqrt(sum(c * c for c in cl_w) / len(cl_w))
    rms_cl_fluct = math.sqrt(sum((c - mean_cl) ** 2 for c in cl_w) / len(cl_w))

    # Upward zero crossings of Cl - mean(Cl), linearly interpolated.
    ups = []
    for k in range(1, len(cl_w)):
        a, b = cl_w[k - 1] - mean_cl, cl_w[k] - mean_cl
        if a < 0.0 <= b:
            ups.append(t_w[k - 1] + (t_w[k] - t_w[k - 1]) * (-a) / (b - a))
    if len(ups) >= 2:
        period = (ups[-1] - ups[0]) / (len(ups) - 1)
        st = 1.0 / period  # St = f D / U with D = U = 1
        periods = [ups[k] - ups[k - 1] for k in range(1, len(ups))]
        spread = (max(periods) - min(periods)) / period
    else:
        period = st = spread = float("nan")
    # Mean Cd over whole lift cycles as well (between the first and last upward crossing).
    if len(ups) >= 2:
        cyc = [cd[i] for i in idx if ups[0] <= times[i] < ups[-1]]
        mean_cd_cycles = sum(cyc) / len(cyc)
    else:
        mean_cd_cycles = float("nan")

    cells = cell_count(case)
    steps, co_max, co_max_late, exec_s = log_stats(case, t_stats)
    if steps is None:
        steps = len(times)
    wall = None
    wall_file = os.path.join(case, "solver_wall_s")
    if os.path.exists(wall_file):
        with open(wall_file) as f:
            wall = float(f.read().split()[0])
    dt = (times[-1] - times[0]) / (len(times) - 1) if len(times) > 1 else float("nan")

    print("case               %s" % case)
    print("cells              %s" % cells)
    print("time step          %.6g" % dt)
    print("time steps         %d (t = %.6g .. %.6g)" % (steps, times[0] - dt, t_end))
    print("max Courant        %.3f (all), %.3f (t >= %g)" % (co_max or 0.0, co_max_late or 0.0, t_stats))
    print("stats window       t >= %g: %d samples, %d lift cycles" % (t_stats, len(idx), max(len(ups) - 1, 0)))
    print("mean Cd            %.4f (whole cycles: %.4f)" % (mean_cd, mean_cd_cycles))
    print("Strouhal           %.4f (period %.4f, cycle-to-cycle spread %.2g)" % (st, period, spread))
    print("rms Cl             %.4f (mean Cl %.2e, rms of fluctuation %.4f, max |Cl| %.4f)"
          % (rms_cl, mean_cl, rms_cl_fluct, max(abs(c) for c in cl_w)))
    print("Cd in band         %s (1.33 +- 3 %%: %.4f .. %.4f; %+.2f %%)"
          % (abs(mean_cd - 1.33) <= 0.03 * 1.33, 1.33 * 0.97, 1.33 * 1.03, 100 * (mean_cd / 1.33 - 1)))
    print("St in band         %s (0.164-0.165 +- 2 %%: %.4f .. %.4f)"
          % (0.164 * 0.98 <= st <= 0.165 * 1.02, 0.164 * 0.98, 0.165 * 1.02))
    if wall:
        print("solver wall s      %.3f (OpenFOAM ExecutionTime %s s)" % (wall, exec_s))
        if cells:
            print("cell_updates_per_s %.4g" % (cells * steps / wall))


if __name__ == "__main__":
    main()
