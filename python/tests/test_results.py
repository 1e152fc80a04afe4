"""Results: numpy shapes and units, to_dict, to_dataframe, help texts."""
import numpy as np
import pytest

import traction


@pytest.fixture(scope="module")
def result():
    return traction.run_trial(model="model2", device="inclined", angle_deg=30, force_n=148,
                              protocol="quick", engine="ode")


def test_series_shapes(result):
    s = result.series
    n, k = len(s), len(s.segments)
    assert n > 10 and k == 5 and s.segments == result.segment_names == ["C23", "C34", "C45", "C56", "C67"]
    for a in (s.t_s, s.force_n, s.hip_deg, s.c2c7_anterior_mm, s.c2c7_posterior_mm):
        assert isinstance(a, np.ndarray) and a.shape == (n,) and a.dtype == np.float64
    assert s.anterior_mm.shape == (n, k) and s.posterior_mm.shape == (n, k)
    assert np.all(np.diff(s.t_s) > 0)
    np.testing.assert_allclose(s.c2c7_posterior_mm, s.posterior_mm.sum(axis=1), rtol=0, atol=1e-12)
    assert result.changes_mm().shape == (k, 2)


def test_series_units(result):
    s = result.series
    p = traction.protocol("quick")
    # seconds since the start of traction, every 36 steps of 1/360 s, to the end of ramp + hold
    np.testing.assert_allclose(np.diff(s.t_s), 0.1, rtol=1e-6)
    assert s.t_s[-1] == pytest.approx(p.ramp_s + p.hold_s, abs=0.11)
    # newtons: the ramp (linear from 0 to 148 N over ramp_s), then the full force
    ramp = s.t_s <= p.ramp_s
    np.testing.assert_allclose(s.force_n[ramp], 148.0 * s.t_s[ramp] / p.ramp_s, rtol=1e-9)
    assert s.force_n[-1] == pytest.approx(148.0)
    # millimetres: the last recorded C2-C7 change is close to the measured mean
    # over the last window (a few tenths of a mm; metres would be 1000x smaller)
    assert abs(s.c2c7_posterior_mm[-1] - result.c2c7.posterior_mm) < 0.05 * max(1.0, abs(result.c2c7.posterior_mm))
    assert 0.05 < abs(result.c2c7.posterior_mm) < 20


def test_summary_sums(result):
    segs = result.segments
    assert result.c2c7.posterior_mm == pytest.approx(sum(x.posterior_mm for x in segs.values()))
    assert result.upper.anterior_mm == pytest.approx(segs["C23"].anterior_mm + segs["C34"].anterior_mm)
    assert result.angle_deg == pytest.approx(30) and result.force_n == 148 and result.engine == "ode"


def test_to_dict_and_series(result):
    d = result.to_dict()
    assert set(d) >= {"engine", "segments", "c2c7", "upper_c2c4", "lower_c4c7", "movement", "settle"}
    assert d["c2c7"]["posterior_mm"] == result.c2c7.posterior_mm
    ds = result.to_dict(series=True)["series"]
    assert len(ds["t_s"]) == len(result.series) and "C45_posterior_mm" in ds


def test_to_dataframe(result):
    pd = pytest.importorskip("pandas")
    df = result.to_dataframe()
    assert isinstance(df, pd.DataFrame) and len(df) == len(result.series)


def test_to_dataframe_without_pandas(result, monkeypatch):
    import builtins
    real = builtins.__import__

    def no_pandas(name, *a, **k):
        if name == "pandas":
            raise ImportError("no pandas")
        return real(name, *a, **k)

    monkeypatch.setattr(builtins, "__import__", no_pandas)
    with pytest.raises(ImportError, match="pandas"):
        result.to_dataframe()


def test_docstrings_say_units():
    doc = traction.run_trial.__doc__
    for arg in ("model", "device", "angle_deg", "force_n", "protocol", "engine", "substeps", "scale", "set"):
        assert f"{arg}:" in doc, arg
    assert "degrees" in doc and "newtons" in doc


def test_listings_and_describe():
    assert set(traction.engines()) >= {"bullet", "ode"}
    assert "model2" in traction.models() and "inclined" in traction.devices()
    assert "ch45" in traction.protocols() and "rotational" in traction.scale_groups()
    d = traction.load_model("model2").describe()
    assert d["name"] == "model2" and d["moving_mass_kg"] > 1
    c45 = next(j for j in d["joints"] if j["name"] == "C45")
    assert c45["dofs"]["axial"]["mode"] == "spring" and c45["source"]["line"] > 0
    dev = traction.load_device("inclined").describe()
    assert dev["angle_range_deg"] == pytest.approx((10, 40)) and dev["planes"]


def test_spec_edit_changes_result(quick):
    base = traction.run_trial(protocol=quick, engine="ode", series_stride=0)
    spec = traction.load_model("model2")
    spec.scale("axial", 0.5)
    soft = traction.run_trial(model=spec, protocol=quick, engine="ode", series_stride=0)
    assert len(base.series) == 0
    assert soft.c2c7.anterior_mm != base.c2c7.anterior_mm
