"""The ROM against a full-order dataset of the same scenario: verify's scores printed, and both
cars' side force and yaw moment, full order against ROM (verify's 3 Hz low-pass), in one figure.

    PYTHONPATH=build/release/python python3 scripts/examples/rom_vs_fom.py SCENARIO.yaml DATASET.h5 \
        [--set key=value ...] [--rom MODEL.h5] [--out FIGURE.png]

SCENARIO and its overrides are those the dataset was run with (verify refuses another scenario).
"""
import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import yaml  # noqa: E402  (Debian's python3-yaml, a matplotlib dependency)

import overtake  # noqa: E402

ap = argparse.ArgumentParser()
ap.add_argument("scenario")
ap.add_argument("dataset")
ap.add_argument("--set", action="append", default=[], help="key=value, as the CLI's --set")
ap.add_argument("--rom", default="data/rom/default.h5")
ap.add_argument("--out", default="rom_vs_fom.png")
a = ap.parse_args()
overrides = {k: yaml.safe_load(v) for k, v in (s.split("=", 1) for s in a.set)}
model = overtake.load_model(a.rom)
scores = overtake.verify(a.scenario, model, a.dataset, overrides=overrides)
for c in scores["cars"]:
    print(f"{c['car']}: RMS error over the full-order peak-to-peak, -2 <= X/L <= 2: side force {100 * c['side_force']['rms']:.1f} % "
          f"(quasi-steady {100 * c['quasi_steady_side_force']['rms']:.1f} %), yaw moment {100 * c['yaw_moment']['rms']:.1f} % "
          f"({100 * c['quasi_steady_yaw_moment']['rms']:.1f} %)")
rom = overtake.run(a.scenario, model, overrides, end_at_contact=False)
ds = overtake.read_dataset(a.dataset)
dt = ds.run["time_step_s"]
xl = ds.features("car1")[:, 0]  # X/L of car 2 relative to car 1
fig, axes = plt.subplots(2, 2, figsize=(11, 7), sharex=True)
for col, car in enumerate(ds.cars):
    fom = ds.series(car)
    r = rom.car(car)
    role = "overtaken" if col == 0 else "overtaking"
    for row, (fom_key, rom_key, label) in enumerate((("Fy [N]", "side_force", "side force Fy [N]"), ("Mz [N m]", "yaw_moment", "yaw moment Mz [N m]"))):
        ax = axes[row][col]
        ax.plot(xl, overtake.lowpass(fom[fom_key], dt, 3.0), label="full order")
        ax.plot(r["X_over_L"], overtake.lowpass(r[rom_key], dt, 3.0), "--", label="ROM")
        ax.set_ylabel(label)
        ax.set_xlim(-3, 2)
        ax.grid(True, alpha=0.3)
        if row == 0:
            ax.set_title(f"{car} ({role})")
    axes[1][col].set_xlabel("X/L of car 2 relative to car 1 [-]")
axes[0][0].legend()
fig.suptitle(f"{ds.run['scenario']}: full order ({ds.run['grid']} grid) against the ROM, 3 Hz low-pass; body axes at the hub centre")
fig.tight_layout()
fig.savefig(a.out, dpi=110)
print("wrote", a.out)
