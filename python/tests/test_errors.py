"""Bad input raises Python exceptions; model errors carry the file and line."""
import re

import pytest

import traction

BAD_MODEL = """<?xml version="1.0"?>
<traction name="bad" version="1">
  <extends model="model2"/>
  <set name="C45.axial.k_neg" value="oops"/>
</traction>
"""


def test_model_error_has_file_and_line(tmp_path):
    f = tmp_path / "bad.xml"
    f.write_text(BAD_MODEL)
    with pytest.raises(traction.ModelError) as e:
        traction.load_model(f)
    assert isinstance(e.value, ValueError)
    assert re.search(re.escape(str(f)) + r":\d+", str(e.value)), str(e.value)
    d = e.value.diagnostics
    assert d and d[0]["file"] == str(f) and d[0]["line"] > 0 and d[0]["severity"] == "error"


def test_run_trial_with_bad_model_file(tmp_path):
    f = tmp_path / "bad.xml"
    f.write_text(BAD_MODEL)
    with pytest.raises(traction.ModelError, match=re.escape(str(f)) + r":\d+"):
        traction.run_trial(model=str(f))


def test_unknown_names():
    with pytest.raises(RuntimeError, match="model"):
        traction.load_model("no-such-model")
    spec = traction.load_model("model2")
    with pytest.raises(ValueError, match="unknown parameter"):
        spec.set("C45.axial.nothing", 1.0)
    with pytest.raises(ValueError, match="unknown parameter group"):
        spec.scale("nothing", 2.0)
    with pytest.raises(RuntimeError, match="bullet"):
        traction.run_trial(engine="no-such-engine", protocol="quick")


def test_units_are_checked():
    spec = traction.load_model("model2")
    spec.set("C45.axial.k_neg", "400 N/mm")
    assert spec.get("C45.axial.k_neg") == pytest.approx(400e3)
    spec.set("hip.theta.k", "0.5 Nm/deg")
    assert spec.get("hip.theta.k") == pytest.approx(0.5 * 180 / 3.141592653589793)
    with pytest.raises(ValueError, match="rot_stiffness|rotational"):
        spec.set("hip.theta.k", "3 N/mm")
    with pytest.raises(ValueError, match="unknown unit"):
        spec.set("hip.theta.k", "3 furlongs")


def test_inputs_out_of_range():
    with pytest.raises(ValueError, match="angle"):
        traction.run_trial(angle_deg=80, protocol="quick")
    with pytest.raises(ValueError, match="force"):
        traction.run_trial(force_n=1000, protocol="quick")


def test_invalid_edit_is_reported_with_the_element_and_line():
    spec = traction.load_model("model2")
    lig = spec.ligaments[0]
    spec.set(f"ligament.{lig}.k", -5.0)  # accepted by set, rejected by validation
    problems = spec.validate()
    assert problems and any(lig in p and re.search(r"model2\.urdf:\d+", p) for p in problems), problems
    with pytest.raises(traction.ModelError, match=r"model2\.urdf:\d+"):
        traction.run_trial(model=spec, protocol="quick")


def test_bad_measured_data_has_file_and_line(tmp_path):
    f = tmp_path / "data.csv"
    f.write_text("position,side,segment,angle_deg,change_mm\ninclined,posterior,C45,30,abc\n")
    with pytest.raises(traction.ModelError, match=re.escape(str(f)) + r":2"):
        traction.read_measured(f)


def test_batch_errors():
    trials = [dict(protocol="quick"), dict(protocol="quick", angle_deg=80)]
    with pytest.raises(RuntimeError, match="trial 1"):
        traction.run_trials(trials, jobs=2)
    ok, failed = traction.run_trials(trials, jobs=2, raise_on_error=False)
    assert isinstance(ok, traction.TrialResult)
    assert isinstance(failed, RuntimeError) and "angle" in str(failed)
