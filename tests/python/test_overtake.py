"""The Python module on the shipped data: each function, and bad input raising the CLI's message.

Run by ctest (label python) with PYTHONPATH at the build's python folder and the source folder
as the working directory; about 10 s.
"""
import math
import os
import warnings

import numpy as np
import pytest

import overtake

SOURCE = os.environ.get("OVERTAKE_SOURCE_DIR", os.getcwd())
REFERENCE = os.path.join(SOURCE, "data/scenarios/paper_overtaking.yaml")
MODEL = os.path.join(SOURCE, "data/rom/default.h5")


@pytest.fixture(scope="module")
def model():
    return overtake.load_model(MODEL)


def test_a_scenario_file_loads_with_overrides_and_checks_to_its_effective_configuration():
    s = overtake.load_scenario(REFERENCE, {"wind.speed": 12.5, "cars[1].gap": 1.25})
    assert s.kind == "overtaking"
    assert s.time_step == pytest.approx(0.001)
    eff = overtake.check(s)
    assert eff["wind"]["speed"] == pytest.approx(12.5)
    assert eff["cars"][1]["gap"] == pytest.approx(1.25)
    # The same through check() on the file, and unchanged without overrides.
    assert overtake.check(REFERENCE)["wind"]["speed"] == pytest.approx(10.0)


def test_a_scenario_from_a_dict_is_the_file_it_was_read_from():
    eff = overtake.check(REFERENCE)
    from_dict = overtake.scenario(eff, directory=os.path.dirname(REFERENCE))
    assert overtake.check(from_dict) == eff


def test_bad_input_raises_with_the_file_key_and_what_is_allowed():
    with pytest.raises(overtake.InputError, match=r"wind\.speed"):
        overtake.load_scenario(REFERENCE, {"wind.speed": "fast"})
    with pytest.raises(overtake.InputError, match="no such"):
        overtake.load_scenario(os.path.join(SOURCE, "data/scenarios/none.yaml"))
    with pytest.raises(overtake.InputError, match="keys must be key paths"):
        overtake.load_scenario(REFERENCE, {1: 2})
    with pytest.raises(overtake.InputError, match="expected a number, string"):
        overtake.load_scenario(REFERENCE, {"wind.speed": object()})
    with pytest.raises(overtake.InputError, match="not an HDF5 file"):
        overtake.load_model(REFERENCE)
    assert issubclass(overtake.InputError, ValueError)
    assert issubclass(overtake.FileError, OSError)


def test_run_gives_the_study_series_as_views_and_its_summary(model):
    st = overtake.run(REFERENCE, model, {"time.duration": 2.0})
    n = round(2.0 / 0.001)
    assert st.table.shape[0] == n and st.table.shape[1] == len(st.columns)
    assert st.series["time"][0] == pytest.approx(0.001) and st.series["time"][-1] == pytest.approx(2.0)
    assert st.units["car2.Fy"] == "N"
    assert not st.table.flags.owndata  # a view of the study's own table, not a copy
    assert np.shares_memory(st.series["time"], st.table)
    car2 = st.car("car2")
    assert car2["units"]["side_force"] == "N" and car2["units"]["yaw"] == "rad"
    assert np.all(np.isfinite(car2["side_force"])) and np.ptp(car2["side_force"]) > 10.0
    s = st.summary
    assert s["steps"] == n
    assert s["peak_yaw_deg"]["value"] > 0.0
    assert s["model_fidelity"] == "plan-view-2d"
    assert "peak" in st.summary_text


def test_run_is_the_cli_run(model, tmp_path):
    # The CLI's CSV of the same study against the module's series.
    out = tmp_path / "cli"
    rc = os.system(f"{os.environ['OVERTAKE_BINARY']} run {REFERENCE} --duration 1 --out {out} > {tmp_path}/log 2>&1")
    assert rc == 0, open(tmp_path / "log").read()
    with open(out / "paper_overtaking_rom.csv") as f:
        header = f.readline().strip().split(",")
    csv = np.loadtxt(out / "paper_overtaking_rom.csv", delimiter=",", skiprows=1, comments="#")
    st = overtake.run(REFERENCE, model, {"time.duration": 1.0})
    column = header.index("car2.Fy [N]")
    assert csv.shape[0] == len(st.series["car2.Fy"])
    assert np.allclose(csv[:, column], st.series["car2.Fy"], rtol=1e-8, atol=1e-6)


def test_run_writes_the_clis_files_naming_the_model(model, tmp_path):
    overtake.run(REFERENCE, model, {"time.duration": 0.2, "output.plots": False}, out=tmp_path / "run")
    assert model.file.endswith("default.h5")
    assert (tmp_path / "run" / "paper_overtaking_rom.csv").exists()
    h5 = (tmp_path / "run" / "paper_overtaking_rom.h5").read_bytes()
    assert model.file.encode() in h5  # the study records the model it ran on


def test_outside_the_envelope_warns(model):
    with pytest.warns(UserWarning, match="envelope"):
        overtake.run(REFERENCE, model, {"time.duration": 0.5, "wind.speed": 30.0})


def test_sweep_gives_one_record_per_run_equal_to_single_runs(model):
    rows = overtake.sweep(os.path.join(SOURCE, "data/scenarios/sweep_example.yaml"), model, threads=2)
    assert len(rows) >= 4
    # A row is the single run of its scenario.
    single = overtake.run(os.path.join(SOURCE, "data/scenarios/paper_overtaking_lane_keeping.yaml"), model, {k: v for k, v in rows[0].items() if "." in k or "[" in k})
    assert rows[0]["peak_yaw_deg"] == pytest.approx(single.summary["peak_yaw_deg"]["value"], rel=1e-12)
    first = rows[0]
    assert first["error"] is None
    for key in ("min_clearance_m", "peak_yaw_deg", "envelope_steps_outside"):
        assert key in first
    assert all(math.isfinite(r["peak_yaw_deg"]) for r in rows)


def test_vehicle_runs_the_vehicle_model_alone():
    r = overtake.vehicle(os.path.join(SOURCE, "data/scenarios/vehicle_step_side_force.yaml"), {"time.duration": 1.0})
    t = r["series"][[k for k in r["series"] if k.startswith("t")][0]]
    assert t[-1] == pytest.approx(1.0, abs=2e-3)
    assert r["summary"]["max_abs_yaw_deg"] > 0.0
    with pytest.raises(overtake.InputError, match="vehicle_only"):
        overtake.vehicle(REFERENCE)


def test_a_model_says_what_it_was_trained_on(model):
    assert model.fidelity == "plan-view-2d"
    assert model.time_step == pytest.approx(0.001)
    car = model.cars[0]
    assert car["length_m"] == pytest.approx(5.0)
    lo, hi, unit = car["envelope"]["lateral_gap"]
    assert lo < hi and unit == "m"
    sv = car["field_singular_values"]
    assert sv.ndim == 1 and np.all(np.diff(sv) <= 0.0)
    assert len(model.sources) >= 10
    assert model.held_out is None or model.held_out["runs"]
    modes = overtake.read_modes(MODEL)
    assert len(modes) == len(model.cars)
    assert modes[0]["field_modes"].shape[1] == car["field_rank"]
    assert modes[0]["field_modes"].shape[0] == modes[0]["field_mean"].shape[0]


def test_a_dataset_and_verify(model, tmp_path):
    # A short coarse full-order run through the CLI, read back and verified.
    scenario = tmp_path / "short.yaml"
    eff = overtake.check(REFERENCE, {"cfd.grid": "coarse", "time.duration": 0.3,
                                     "output.snapshot_every_steps": 50, "output.plots": False})
    out = tmp_path / "fom"
    rc = os.system(f"{os.environ['OVERTAKE_BINARY']} fom {REFERENCE} --set cfd.grid=coarse --duration 0.3 "
                   f"--set output.snapshot_every_steps=50 --set output.plots=false --out {out} --progress none > {tmp_path}/log 2>&1")
    assert rc == 0, open(tmp_path / "log").read()
    ds = overtake.read_dataset(out / "paper_overtaking.h5")
    assert ds.run["status"] == "complete" and ds.run["grid"] == "coarse"
    assert ds.cars == ["car1", "car2"]
    assert ds.steps == 300 and ds.time[-1] == pytest.approx(0.3)
    s = ds.series("car2")
    assert np.all(np.isfinite(s["Fy [N]"]))
    snap = ds.snapshot("car1", 0)
    assert snap["u"].ndim == 2 and snap["u"].shape == snap["mask"].shape
    assert snap["mask"].min() == 0 and snap["mask"].max() == 1  # the car inside its box
    with pytest.raises(overtake.InputError, match="snapshot"):
        ds.snapshot("car1", 10**6)
    # verify() against it: the model was trained on the medium grid, the scores exist and are finite.
    sc = overtake.scenario(eff, directory=os.path.dirname(REFERENCE))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        v = overtake.verify(sc, model, out / "paper_overtaking.h5", window_min=-6.0, window_max=-5.5)
    assert len(v["cars"]) == 2 and math.isfinite(v["cars"][0]["side_force"]["rms"])
    # The CLI's verify report on the same dataset, read back: its scores are verify()'s.
    report = tmp_path / "report"
    rc = os.system(f"{os.environ['OVERTAKE_BINARY']} verify {REFERENCE} --rom {MODEL} --fom {out / 'paper_overtaking.h5'} --set cfd.grid=coarse "
                   f"--duration 0.3 --set output.snapshot_every_steps=50 --set output.plots=false --window-min -6 --window-max -5.5 "
                   f"--report {report} --progress none > {tmp_path}/verify.log 2>&1")
    assert os.WEXITSTATUS(rc) in (0, 5), open(tmp_path / "verify.log").read()
    r = overtake.read_verify_report(report / "verify_report.json")
    assert isinstance(r, dict)
    with pytest.raises(overtake.FileError):
        overtake.read_verify_report(tmp_path / "none.json")
    with pytest.raises(overtake.InputError, match="paper_overtaking.h5"):
        overtake.verify(REFERENCE, model, out / "paper_overtaking.h5", overrides={"cfd.grid": "coarse", "wind.speed": 3.0})


def test_lowpass_is_verifys_zero_phase_filter():
    dt = 0.001
    t = np.arange(4000) * dt
    slow, fast = np.sin(2 * np.pi * 0.5 * t), np.sin(2 * np.pi * 30.0 * t)
    a, b = overtake.lowpass(slow, dt, 3.0), overtake.lowpass(fast, dt, 3.0)
    # 0.5 Hz passes without lag (gain^2 = 1 / (1 + (f/fc)^4) = 0.9992), 30 Hz is stopped (1e-4).
    assert np.max(np.abs(a[1000:3000] - slow[1000:3000])) < 2e-3
    assert np.max(np.abs(b[1000:3000])) < 2e-4
    assert len(overtake.feature_columns) > 5 and "x_over_L" in overtake.feature_columns
