# How far apart are two full-order runs of one scenario (e.g. a run and its 1 mm replica)? Scores
# one against the other as overtake verify scores a ROM: per car, RMS difference of drag, side
# force and yaw moment over a window of X/L (default -2 ... 2) after the 3 Hz zero-phase low-pass,
# in % of the first run's peak-to-peak there.
#   python3 pair_difference.py DATASET_A.h5 DATASET_B.h5 [XL_MIN XL_MAX]
# (full-order datasets, .h5, read with the overtake Python module; the runs share speeds and time step,
# so they are aligned step by step.)
import math, os, sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from series import load, butter

if len(sys.argv) not in (3, 5):
    sys.exit("usage: pair_difference.py DATASET_A.h5 DATASET_B.h5 [XL_MIN XL_MAX]")
a, b = sys.argv[1], sys.argv[2]
lo, hi = (float(sys.argv[3]), float(sys.argv[4])) if len(sys.argv) == 5 else (-2.0, 2.0)
xl = [r[0] for r in load(a, "car1", "features")]
out = []
for car in ("car1", "car2"):
    A = load(a, car, "loads")
    B = load(b, car, "loads")
    n = min(len(A), len(B))
    for col in (0, 1, 5):  # Fx (drag = -Fx: the sign cancels in a difference), Fy, Mz
        fa = butter([x[col] for x in A[:n]], 0.001, 3.0)
        fb = butter([x[col] for x in B[:n]], 0.001, 3.0)
        w = [k for k in range(n) if lo <= xl[k] <= hi]
        span = max(fa[k] for k in w) - min(fa[k] for k in w)
        out.append(100 * math.sqrt(sum((fa[k] - fb[k]) ** 2 for k in w) / len(w)) / span)
print(f"{os.path.basename(b)} against {os.path.basename(a)}, X/L {lo:g} ... {hi:g}, % of the peak-to-peak (drag / side force / yaw moment):")
print(f"  car1 {out[0]:5.2f} {out[1]:5.2f} {out[2]:5.2f} | car2 {out[3]:5.2f} {out[4]:5.2f} {out[5]:5.2f}")
