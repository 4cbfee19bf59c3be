# Findings of the reference study checked on a full-order run: python3 findings.py PREFIX [PREFIX...]
# (PREFIX_car{1,2}_{features,loads,state}.txt from extract_series.sh). Pure Python: 3 Hz zero-phase
# 2nd-order Butterworth, as overtake verify.
import math, sys
def load(path, ncol):
    v = [float(x) for x in open(path).read().replace(',', ' ').split()]
    return [v[i:i + ncol] for i in range(0, len(v), ncol)]
def butter(x, dt, fc):
    K = math.tan(math.pi * fc * dt); q = math.sqrt(2.0); n = 1 + q * K + K * K
    b0 = K * K / n; b1 = 2 * b0; b2 = b0; a1 = 2 * (K * K - 1) / n; a2 = (1 - q * K + K * K) / n
    def run(s):
        y = []; x1 = x2 = y1 = y2 = s[0]
        for v in s:
            o = b0 * v + b1 * x1 + b2 * x2 - a1 * y1 - a2 * y2
            x2, x1, y2, y1 = x1, v, y1, o; y.append(o)
        return y
    pad = int(3 / (fc * dt)); s = [2 * x[0] - v for v in x[pad:0:-1]] + x + [2 * x[-1] - v for v in x[-2:-pad - 2:-1]]
    y = run(run(s)[::-1])[::-1]
    return y[pad:pad + len(x)]
dt = 0.001
for pre in sys.argv[1:]:
    print("==", pre)
    for car in ("car1", "car2"):
        l = load(f"{pre}_{car}_loads.txt", 6); st = load(f"{pre}_{car}_state.txt", 11)
        xl = [r[0] for r in load(f"{pre}_car1_features.txt", 11)]  # car 2 relative to car 1
        drag = butter([-r[0] for r in l], dt, 3.0); side = butter([r[1] for r in l], dt, 3.0); mz = butter([r[5] for r in l], dt, 3.0)
        win = [k for k in range(len(xl)) if -2.0 <= xl[k] <= 2.0]
        def ext(s, fn): k = fn(win, key=lambda i: s[i]); return s[k], xl[k]
        def std(s): m = sum(s[k] for k in win) / len(win); return math.sqrt(sum((s[k] - m) ** 2 for k in win) / len(win))
        dmax = ext(drag, max); smin = ext(side, min); mmin = ext(mz, min)
        rise = next((xl[k] for k in win if drag[k] > drag[win[0]] + 0.5 * (dmax[0] - drag[win[0]])), float('nan'))
        yaw = max(abs(r[2]) for r in st) * 180 / math.pi; lat = max(abs(r[1] - st[0][1]) for r in st)
        print(f"  {car}: drag max {dmax[0]:7.0f} N at X/L {dmax[1]:+.2f} (half-rise at {rise:+.2f}); side min {smin[0]:6.0f} N at {smin[1]:+.2f}; "
              f"Mz min {mmin[0]:6.0f} at {mmin[1]:+.2f}; std D/Fy/Mz {std(drag):5.0f} {std(side):5.0f} {std(mz):5.0f}; "
              f"peak |yaw| {yaw:5.2f} deg, peak |dy| {lat:5.2f} m")
