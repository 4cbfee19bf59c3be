# Findings of the reference study checked on a full-order run: python3 findings.py DATASET.h5 [DATASET.h5...]
# (full-order datasets, .h5, read with the overtake Python module; 3 Hz zero-phase 2nd-order
# Butterworth, verify's filter).
import math, os, sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from series import load, butter
dt = 0.001
for pre in sys.argv[1:]:
    print("==", pre)
    for car in ("car1", "car2"):
        l = load(pre, car, "loads"); st = load(pre, car, "state")
        xl = [r[0] for r in load(pre, "car1", "features")]  # car 2 relative to car 1
        drag = butter([-r[0] for r in l], dt, 3.0); side = butter([r[1] for r in l], dt, 3.0); mz = butter([r[5] for r in l], dt, 3.0)
        win = [k for k in range(len(xl)) if -2.0 <= xl[k] <= 2.0]
        def ext(s, fn): k = fn(win, key=lambda i: s[i]); return s[k], xl[k]
        def std(s): m = sum(s[k] for k in win) / len(win); return math.sqrt(sum((s[k] - m) ** 2 for k in win) / len(win))
        dmax = ext(drag, max); dmin = ext(drag, min); smin = ext(side, min); mmin = ext(mz, min)
        rise = next((xl[k] for k in win if drag[k] > drag[win[0]] + 0.5 * (dmax[0] - drag[win[0]])), float('nan'))
        yaw = max(abs(r[2]) for r in st) * 180 / math.pi; lat = max(abs(r[1] - st[0][1]) for r in st)
        print(f"  {car}: drag max {dmax[0]:7.0f} N at X/L {dmax[1]:+.2f} (half-rise at {rise:+.2f}), min {dmin[0]:7.0f} N at {dmin[1]:+.2f}; "
              f"side min {smin[0]:6.0f} N at {smin[1]:+.2f}; "
              f"Mz min {mmin[0]:6.0f} at {mmin[1]:+.2f}; std D/Fy/Mz {std(drag):5.0f} {std(side):5.0f} {std(mz):5.0f}; "
              f"peak |yaw| {yaw:5.2f} deg, peak |dy| {lat:5.2f} m")
