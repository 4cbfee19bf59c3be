#!/usr/bin/env python3
"""The loads of a finished sedan_yaw case as the product reports them (docs/cfd.md).

Body axes at the centre of the four hubs (the surface's origin is on the ground below it; the yaw
moment about the vertical is the same), on q = rho U^2 / 2 with U = 20 / cos(psi), A = 2.334 m^2
and l = 2.85 m (the wheelbase):
  C_D = -Fx / (q A)   drag, positive rearward
  C_S =  Fy / (q A)   side force, positive to the left
  C_z =  Fz / (q A)   lift, positive up
  C_Mz = Mz / (q A l) yaw moment, positive nose left
Means and standard deviations over the last --average iterations; writes result.json in the case.
"""
import argparse
import json
import math
import pathlib
import re
import sys


def rows(path):
    """Time and the total (pressure + viscous) vector of each row of a forces .dat file."""
    out = []
    for line in path.read_text().splitlines():
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        numbers = [float(x) for x in re.findall(r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?", line)]
        if len(numbers) >= 4:
            out.append(numbers[:4])
    return out


def mean_std(values):
    m = sum(values) / len(values)
    return m, math.sqrt(sum((v - m) ** 2 for v in values) / len(values))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("case", type=pathlib.Path)
    ap.add_argument("--yaw", type=float, required=True)
    ap.add_argument("--level", required=True)
    ap.add_argument("--average", type=int, default=500)
    ap.add_argument("--seconds", type=float, default=float("nan"))
    a = ap.parse_args()

    base = a.case / "postProcessing" / "forces" / "0"
    force_file, moment_file = base / "force.dat", base / "moment.dat"
    if not force_file.exists() or not moment_file.exists():
        sys.exit(f"postprocess: no {force_file} or {moment_file}: did simpleFoam run (log.simpleFoam)?")
    f, m = rows(force_file), rows(moment_file)
    n = min(len(f), len(m))
    log = a.case / "log.simpleFoam"
    converged = log.exists() and "SIMPLE solution converged" in log.read_text()
    window = a.average
    if n < 2 * a.average:
        # A run that met its residual controls stopped early on a steady solution: its last
        # iterations are as good a mean as any; one that did not is refused.
        if not converged:
            sys.exit(f"postprocess: {n} iterations in {force_file}, fewer than twice the {a.average} averaged, and not converged")
        window = max(1, min(a.average, n // 2))
    f, m = f[n - window:n], m[n - window:n]
    psi = math.radians(a.yaw)
    q = 0.5 * 1.225 * (20.0 / math.cos(psi)) ** 2
    qa, l = q * 2.334, 2.85
    series = {
        "drag": [-r[1] / qa for r in f],
        "side": [r[2] / qa for r in f],
        "lift": [r[3] / qa for r in f],
        "yaw_moment": [r[3] / (qa * l) for r in m],
    }
    cells = None
    mesh_log = a.case / "log.checkMesh"
    if mesh_log.exists():
        found = re.search(r"^\s*cells:\s+(\d+)", mesh_log.read_text(), re.M)
        cells = int(found.group(1)) if found else None
    result = {"yaw_deg": a.yaw, "level": a.level, "cells": cells, "iterations": n, "converged": converged, "averaged": window,
              "seconds": a.seconds}
    for name, values in series.items():
        result[name], result[name + "_std"] = mean_std(values)
    (a.case / "result.json").write_text(json.dumps(result, indent=1) + "\n")
    state = "converged in" if converged else "stopped after"
    print(f"yaw {a.yaw:g} deg, {a.level} ({cells} cells, {state} {n} iterations, {a.seconds:.0f} s): "
          f"C_D {result['drag']:.4f} +- {result['drag_std']:.4f}  C_S {result['side']:.4f} +- {result['side_std']:.4f}  "
          f"C_Mz {result['yaw_moment']:.4f} +- {result['yaw_moment_std']:.4f}  C_z {result['lift']:.4f} (last {window} iterations)")


if __name__ == "__main__":
    main()
