"""A what-if study from Python: the reference overtaking at three crosswind speeds on the default
ROM, both cars' side force against X/L and yaw angle against time, written to what_if.png.

    PYTHONPATH=build/release/python python3 scripts/examples/what_if.py [OUT.png]

Run from the source folder (the scenario and model paths are relative to it).
"""
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import overtake  # noqa: E402

out = sys.argv[1] if len(sys.argv) > 1 else "what_if.png"
model = overtake.load_model("data/rom/default.h5")
fig, (ax_f, ax_y) = plt.subplots(2, 1, figsize=(8, 7))
for wind, style in ((6.0, ":"), (10.0, "-"), (14.0, "--")):
    st = overtake.run("data/scenarios/paper_overtaking_lane_keeping.yaml", model, {"wind.speed": wind})
    for car, colour in (("car1", "tab:blue"), ("car2", "tab:red")):
        s = st.car(car)
        role = "car 1 (overtaken, 20 m/s)" if car == "car1" else "car 2 (overtaking, 30 m/s)"
        settled = s["t"] >= 0.2  # the impulsive start's first 0.2 s would set the scale
        ax_f.plot(s["X_over_L"][settled], s["side_force"][settled], style, color=colour, label=f"{role}, crosswind {wind:.0f} m/s")
        ax_y.plot(s["t"], [math.degrees(v) for v in s["yaw"]], style, color=colour, label=f"{role}, crosswind {wind:.0f} m/s")
    print(f"crosswind {wind:4.1f} m/s: peak yaw {st.summary['peak_yaw_deg']['value']:.2f} deg ({st.summary['peak_yaw_deg']['where']}), "
          f"min clearance {st.summary['min_clearance_m']['value']:.2f} m")
ax_f.set_xlabel("X/L of car 2 relative to car 1 [-]")
ax_f.set_ylabel("side force Fy [N] (body axes, to the left)")
ax_f.set_title("side force after the start-up (t >= 0.2 s)", fontsize=9)
ax_f.set_xlim(-6, 2)
ax_f.axvline(0.0, color="grey", lw=0.8)
ax_y.set_xlabel("t [s]")
ax_y.set_ylabel("yaw angle [deg] (nose left +)")
for ax in (ax_f, ax_y):
    ax.grid(True, alpha=0.3)
ax_f.legend(fontsize=7, ncol=2)
fig.suptitle("Lane-keeping drivers, default ROM: what the crosswind speed changes")
fig.tight_layout()
fig.savefig(out, dpi=110)
print("wrote", out)
