# Shared by the analysis scripts: reading extract_series.sh output and the score filter of
# overtake verify (3 Hz zero-phase 2nd-order Butterworth, odd reflection at both ends). Pure Python.
import math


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
