"""A sweep from Python and its risk map: the minimum clearance between the cars over crosswind
speed and lateral gap (data/scenarios/sweep_example.yaml), cells of runs that left the model's
envelope, touched or left the road hatched. Written to risk_map.png.

    PYTHONPATH=build/release/python python3 scripts/examples/risk_map.py [OUT.png]
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import overtake  # noqa: E402

out = sys.argv[1] if len(sys.argv) > 1 else "risk_map.png"
rows = overtake.sweep("data/scenarios/sweep_example.yaml", "data/rom/default.h5", threads=0)
winds = sorted({r["wind.speed"] for r in rows})
gaps = sorted({r["cars[1].gap"] for r in rows})
value = np.full((len(gaps), len(winds)), np.nan)
marked = np.zeros_like(value, dtype=bool)
for r in rows:
    i, j = gaps.index(r["cars[1].gap"]), winds.index(r["wind.speed"])
    value[i, j] = r["min_clearance_m"]
    marked[i, j] = r["envelope_steps_outside"] > 0 or r["contact_time_s"] is not None or r["left_road_time_s"] is not None
fig, ax = plt.subplots(figsize=(7, 5))
mesh = ax.pcolormesh(winds, gaps, value, shading="nearest", cmap="RdYlGn")
fig.colorbar(mesh, label="min clearance between the cars [m]")
ax.contourf(winds, gaps, marked.astype(float), levels=[0.5, 1.5], hatches=["//"], colors="none")
ax.set_xlabel("crosswind speed [m/s] (wind.speed)")
ax.set_ylabel("car 2's lateral gap [m] (cars[1].gap)")
ax.set_title(f"{len(rows)} what-ifs on the default ROM; hatched: outside the envelope, contact or off the road")
fig.tight_layout()
fig.savefig(out, dpi=110)
print(f"{len(rows)} runs, {int(marked.sum())} marked; wrote {out}")
