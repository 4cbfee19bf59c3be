# How far is one full-order run, or the mean of three, from the full-order answer? For an ensemble
# of N runs of one scenario (replicas), scores (as overtake verify scores a ROM: per car, RMS
# difference of drag, side force and yaw moment over -2 <= X/L <= 2 after the 3 Hz zero-phase
# low-pass, over the reference's peak-to-peak there):
#   - each run against the mean of the other N - 1,
#   - each disjoint group of three (runs 1-3, 4-6, ...) against the mean of the other N - 3,
# and prints the median and range of each: the floor under which no model can be judged against a
# single run or a three-run mean.
#   python3 ensemble_floor.py DATASET.h5... (full-order datasets, .h5, read with the overtake Python module;
#   the runs share speeds and time step, so they are aligned step by step)
import math, os, sys
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from series import load, butter

dt = 0.001
prefixes = sys.argv[1:]
if len(prefixes) < 4:
    sys.exit("usage: ensemble_floor.py DATASET.h5... (at least four runs)")
xl = [r[0] for r in load(prefixes[0], "car1", "features")]
channels = (("drag", 0, -1.0), ("side force", 1, 1.0), ("yaw moment", 5, 1.0))


def score(pred, ref, win):
    span = max(ref[k] for k in win) - min(ref[k] for k in win)
    return 100.0 * math.sqrt(sum((pred[k] - ref[k]) ** 2 for k in win) / len(win)) / span


def mean_of(series, members, n):
    return [sum(series[m][k] for m in members) / len(members) for k in range(n)]


print(f"{len(prefixes)} runs; RMS difference in % of the reference's peak-to-peak, -2 <= X/L <= 2, 3 Hz low-pass")
print("car   load         one run vs the other N-1: median [min, max]   three runs vs the other N-3: median [min, max]")
for car in ("car1", "car2"):
    runs = [load(p, car, "loads") for p in prefixes]
    n = min(len(r) for r in runs)
    win = [k for k in range(n) if -2.0 <= xl[k] <= 2.0]
    everyone = range(len(runs))
    for name, col, sign in channels:
        filtered = [butter([sign * r[k][col] for k in range(n)], dt, 3.0) for r in runs]  # linear: the mean of filtered = filtered mean
        ones = [score(filtered[i], mean_of(filtered, [j for j in everyone if j != i], n), win) for i in everyone]
        triples = []
        for g in range(len(runs) // 3):
            group = [3 * g, 3 * g + 1, 3 * g + 2]
            rest = [j for j in everyone if j not in group]
            if len(rest) >= 3:
                triples.append(score(mean_of(filtered, group, n), mean_of(filtered, rest, n), win))
        med = lambda v: sorted(v)[len(v) // 2] if len(v) % 2 else 0.5 * (sorted(v)[len(v) // 2 - 1] + sorted(v)[len(v) // 2])
        t = f"{med(triples):5.1f} [{min(triples):5.1f}, {max(triples):5.1f}]" if triples else "   -"
        print(f"{car}  {name:11s}  {med(ones):5.1f} [{min(ones):5.1f}, {max(ones):5.1f}]                        {t}")
