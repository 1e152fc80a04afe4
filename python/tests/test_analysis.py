"""Sweeps, synth, calibrate and discover return what their commands write."""
import json
import pathlib
import subprocess

import pytest

import traction

QUICK_GRID_PROTOCOL = {"base": "ch45", "name": "quick", "settle_s": 1.0, "settle_max_s": 1.0,
                       "baseline_window_s": 0.25, "measure_window_s": 0.25, "ramp_s": 2.0, "hold_s": 1.0}


def test_sweep_matches_cli_and_resumes(cli, tmp_path, quick):
    grid = {"models": ["model2"], "devices": ["inclined"], "angles_deg": [20, 30], "engines": ["ode"],
            "protocols": [QUICK_GRID_PROTOCOL]}
    (tmp_path / "grid.json").write_text(json.dumps(grid))
    subprocess.run([cli, "sweep", str(tmp_path / "grid.json"), "--out", str(tmp_path / "cli"), "-q"],
                   check=True, capture_output=True)
    s = traction.sweep(tmp_path / "py", models=["model2"], devices=["inclined"], angles_deg=[20, 30],
                       engines=["ode"], protocols=[quick], jobs=2)
    assert s["complete"] and s["total"] == 2 and s["computed"] == 2
    cli_csv = (tmp_path / "cli" / "results.csv").read_text()
    assert pathlib.Path(s["csv_path"]).read_text() == cli_csv
    assert sorted(p.name for p in (tmp_path / "cli" / "trials").iterdir()) == \
        sorted(r["key"] + ".json" for r in s["records"])
    again = traction.sweep(tmp_path / "py", models=["model2"], devices=["inclined"], angles_deg=[20, 30],
                           engines=["ode"], protocols=[quick], jobs=1)
    assert again["computed"] == 0 and again["skipped"] == 2
    r30 = traction.run_trial(angle_deg=30, protocol=quick, engine="ode")
    rec = next(r for r in s["records"] if abs(r["summary"]["angle_deg"] - 30) < 1e-9)
    assert rec["summary"]["c2c7"]["posterior_mm"] == pytest.approx(r30.c2c7.posterior_mm, abs=1e-9)


def test_synth_matches_cli(cli, tmp_path):
    out = tmp_path / "cli.csv"
    subprocess.run([cli, "synth", "--model", "model1-ch5", "--effect", "hip_stiffness=2", "--noise-mm", "0.1",
                    "--seed", "7", "--out", str(out), "--protocol", "quick", "--angles", "20", "30"],
                   check=True, capture_output=True)
    d = traction.synth("model1-ch5", effects={"hip_stiffness": 2}, noise_mm=0.1, seed=7, protocol="quick",
                       angles_deg=[20, 30], out=tmp_path / "py.csv")
    assert d.csv == out.read_text() == (tmp_path / "py.csv").read_text()
    assert len(d.rows) == 2 * 2 * 2 * 6  # devices x angles x sides x (5 segments + C27)
    assert d.change_mm().shape == (len(d.rows),)
    back = traction.read_measured(tmp_path / "py.csv")
    assert back.find("inclined", "posterior", "C45", 30) == pytest.approx(d.find("inclined", "posterior", "C45", 30),
                                                                           abs=1e-6)


@pytest.fixture(scope="module")
def synthetic(tmp_path_factory):
    f = tmp_path_factory.mktemp("data") / "synth.csv"
    traction.synth("model2", noise_mm=0.0, protocol="quick", angles_deg=[30], devices=["inclined"], out=f)
    return f


def test_calibrate_matches_cli(cli, tmp_path, synthetic):
    subprocess.run([cli, "calibrate", "--model", "model2", "--data", str(synthetic), "--free", "scale:hip",
                    "--protocol", "ch45", "--max-evals", "3", "--out", str(tmp_path / "cli"), "--angles", "30",
                    "--devices", "inclined"], check=True, capture_output=True)
    ref = json.loads((tmp_path / "cli" / "calibration.json").read_text())
    got, fitted = traction.calibrate("model2", synthetic, free=["scale:hip"], protocol="ch45", max_evals=3,
                                     angles_deg=[30], devices=["inclined"], out=tmp_path / "py")
    for d in (ref, got):
        d.pop("wall_time_s"), d.pop("command"), d.pop("provenance", None)  # provenance has the date
    assert got == ref
    assert isinstance(fitted, traction.ModelSpec)
    assert (tmp_path / "py" / "calibration.json").exists()


def test_discover_runs_and_reports(tmp_path, synthetic):
    got, final = traction.discover("model2", synthetic, protocol="quick", effects=["hip_stiffness"],
                                   bootstrap=10, refine=1, max_effects=1, noise_mm=0.3)
    assert "named" in got and "rmse_before_mm" in got and got["seed"] == 1
    assert isinstance(final, traction.ModelSpec)
