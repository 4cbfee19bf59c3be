# Shared by the analysis scripts: a full-order dataset's per-step series and verify's score filter,
# both through the overtake Python module (`import overtake`: the build's python folder on
# PYTHONPATH, README "Python").
import overtake

_datasets = {}


def load(dataset, car, what):
    """Rows of one car's `what` of a dataset (.h5): "features" (the relative state the ROM reads,
    X/L first), "loads" (Fx, Fy, Fz [N], Mx, My, Mz [N m], body axes) or "state" (the vehicle's)."""
    if dataset not in _datasets:
        _datasets[dataset] = overtake.read_dataset(dataset)
    return getattr(_datasets[dataset], what)(car).tolist()


def butter(x, dt, fc):
    """verify's filter: 2nd-order Butterworth at fc [Hz], forward and backward (zero phase)."""
    return list(overtake.lowpass(list(x), dt, fc))
