# How well can any model that interpolates between trained scenarios do? Scores neighbouring
# scenarios' full-order ensemble means against a held-out scenario's, as overtake verify scores a
# ROM: per car, RMS error of drag, side force and yaw moment over -2 <= X/L <= 2 after the 3 Hz
# zero-phase low-pass, over the held-out mean's peak-to-peak there.
#   python3 neighbour_floor.py HELDOUT.h5... -- NEIGHBOUR_A.h5... [-- NEIGHBOUR_B.h5...]
# (full-order datasets, .h5, read with the overtake Python module; the runs share speeds and time step,
# so they are aligned step by step.) Prints each neighbour's mean and the mean of the neighbours.
import math, os, sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from series import load, butter

dt = 0.001
groups = [[]]
for a in sys.argv[1:]:
    if a == '--':
        groups.append([])
    else:
        groups[-1].append(a)
if len(groups) < 2 or any(not g for g in groups):
    sys.exit("usage: neighbour_floor.py HELDOUT.h5... -- NEIGHBOUR.h5... [-- NEIGHBOUR.h5...]")


def mean_loads(prefixes, car):
    runs = [load(p, car, "loads") for p in prefixes]
    n = min(len(r) for r in runs)
    return [[sum(r[k][c] for r in runs) / len(runs) for k in range(n)] for c in (0, 1, 5)], n


xl = [r[0] for r in load(groups[0][0], "car1", "features")]
for car in ("car1", "car2"):
    target, n = mean_loads(groups[0], car)
    others = [mean_loads(g, car) for g in groups[1:]]
    n = min([n] + [m for _, m in others])
    win = [k for k in range(n) if -2.0 <= xl[k] <= 2.0]
    t = [butter(s[:n], dt, 3.0) for s in target]
    preds = [[butter(s[:n], dt, 3.0) for s in o] for o, _ in others]
    if len(preds) > 1:
        preds.append([[sum(p[c][k] for p in preds) / len(preds) for k in range(n)] for c in range(3)])
    labels = [f"neighbour {i + 1} ({len(g)} runs)" for i, g in enumerate(groups[1:])] + (["mean of the neighbours"] if len(groups) > 2 else [])
    for label, p in zip(labels, preds):
        scores = []
        for c in range(3):
            vals = [t[c][k] for k in win]
            ptp = max(vals) - min(vals)
            rms = math.sqrt(sum((p[c][k] - t[c][k]) ** 2 for k in win) / len(win))
            scores.append(100.0 * rms / ptp)
        print(f"{car} {label:28s} drag {scores[0]:5.1f} %  side {scores[1]:5.1f} %  yaw moment {scores[2]:5.1f} %")
