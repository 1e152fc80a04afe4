"""traction: multibody simulation of cervical traction therapy, from Python.

A thin, typed layer over the C++ library (the extension ``traction._core``):
every number comes from the library, and the results are the command line's
(``traction run --json`` and friends). Units are in the names: ``_mm``,
``_deg``, ``_n`` (newton), ``_s``; model parameters set without a unit are SI.

    >>> import traction
    >>> r = traction.run_trial(model="model2", device="inclined", angle_deg=30, force_n=148)
    >>> r.c2c7.posterior_mm          # change of the C2-C7 posterior disc space, mm
    >>> r.series.t_s, r.series.posterior_mm   # numpy arrays (rows) and (rows, segments)

See docs/python.md.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from typing import Any, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _core
from ._core import DivergenceError, ModelError, ModelSpec, Device, Protocol
from ._core import DEFAULT_ENGINE  # the engine every function uses unless told: "bullet"

__all__ = [
    "DEFAULT_ENGINE", "ModelSpec", "Device", "Protocol", "ModelError", "DivergenceError",
    "Sides", "Movement", "Series", "TrialResult", "Trial", "MeasuredData",
    "load_model", "load_device", "protocol", "models", "devices", "engines", "protocols",
    "scale_groups", "run_trial", "run_trials", "compare_engines", "sweep", "effects",
    "synth", "read_measured", "calibrate", "discover",
]
__version__ = "0.1.0"

ModelLike = Union[str, "os.PathLike[str]", ModelSpec]
DeviceLike = Union[str, "os.PathLike[str]", Device]
ProtocolLike = Union[str, Protocol]


# ---- models and devices ------------------------------------------------------

def load_model(name_or_path: Union[str, "os.PathLike[str]"], strict: bool = False) -> ModelSpec:
    """Read a model and check it; return it as an editable ModelSpec.

    name_or_path: a shipped model's name ("model2", "model2-calibrated", see
        models()) or a model file (.urdf or a derived .xml).
    strict: unknown elements and attributes are errors instead of warnings.

    Raises ModelError (a ValueError) listing every problem with its file:line
    (also as ``err.diagnostics``: dicts with file, line, element, message), and
    RuntimeError naming the places searched when there is no such model.

    Edit the result with ``spec.scale(group, factor)`` and
    ``spec.set(name, value)``; ``spec.describe()`` returns what it contains.
    """
    return _core.load_model(os.fspath(name_or_path), strict)


def load_device(name_or_path: Union[str, "os.PathLike[str]"], strict: bool = False) -> Device:
    """Read a device ("inclined", "sitting" or a device file). Raises ModelError with file:line."""
    return _core.load_device(os.fspath(name_or_path), strict)


def protocol(name: str = "ch45") -> Protocol:
    """A protocol to run or edit: "ch45" (10 s ramp, 5 s hold), "ch3" (60 s ramp),
    "intermittent", or "quick" (short, for tests). Fields in s (and m/s):
    dt_s, settle_s, settle_max_s, rest_speed_m_s, baseline_window_s,
    measure_window_s, ramp_s, hold_s, settle_at_rest_s; start_at_rest is
    "auto" (the default), "frictionless", "on" or "off"."""
    return Protocol(name)


def models() -> List[str]:
    """Names of the shipped models found on the search path."""
    return list(_core.list_models())


def devices() -> List[str]:
    """Names of the shipped devices found on the search path."""
    return list(_core.list_devices())


def engines() -> List[str]:
    """Physics engines built into this library ("bullet", "ode", ...)."""
    return list(_core.engines())


def protocols() -> List[str]:
    """Protocol names run_trial accepts."""
    return list(_core.protocols())


def scale_groups() -> List[str]:
    """Parameter groups ModelSpec.scale accepts (rotational, axial, ..., all_disc)."""
    return list(_core.scale_group_names())


# ---- results -------------------------------------------------------------------

@dataclass(frozen=True)
class Sides:
    """Anterior and posterior change of disc space, mm (positive = opened)."""
    anterior_mm: float
    posterior_mm: float

    @staticmethod
    def _of(d: Mapping[str, float]) -> "Sides":
        return Sides(float(d["anterior_mm"]), float(d["posterior_mm"]))


@dataclass(frozen=True)
class Movement:
    """How the subject moved from baseline to the end of traction."""
    head_displacement_mm: float  #: head CoM, relative to the chair, mm
    c2_displacement_mm: float    #: C2 CoM, relative to the chair, mm
    c2_rotation_deg: float       #: C2's angle relative to C7, deg
    trunk_lean_deg: float        #: hip angle change (+ = back toward extension), deg
    left_backrest: bool          #: a back contact lost touch during traction


@dataclass(frozen=True)
class Series:
    """The time series of a trial (numpy arrays; one row per recorded step).

    t_s (n,): time since the start of traction, s;
    force_n (n,): traction force, N; hip_deg (n,): hip angle, deg;
    anterior_mm, posterior_mm (n, len(segments)): change of each segment from
    baseline, mm; c2c7_anterior_mm, c2c7_posterior_mm (n,): their sums.
    """
    segments: List[str]
    t_s: np.ndarray
    force_n: np.ndarray
    hip_deg: np.ndarray
    anterior_mm: np.ndarray
    posterior_mm: np.ndarray
    c2c7_anterior_mm: np.ndarray
    c2c7_posterior_mm: np.ndarray

    def __len__(self) -> int:
        return int(self.t_s.shape[0])

    def columns(self) -> Dict[str, np.ndarray]:
        """The columns of ``traction run --out``'s series.csv, by the same names."""
        cols: Dict[str, np.ndarray] = {"t_s": self.t_s, "force_N": self.force_n, "hip_deg": self.hip_deg}
        for i, s in enumerate(self.segments):
            cols[f"{s}_anterior_mm"] = self.anterior_mm[:, i]
            cols[f"{s}_posterior_mm"] = self.posterior_mm[:, i]
        cols["c2c7_anterior_mm"] = self.c2c7_anterior_mm
        cols["c2c7_posterior_mm"] = self.c2c7_posterior_mm
        return cols


@dataclass(frozen=True)
class TrialResult:
    """One trial's result: what ``traction run --json`` prints, as attributes.

    segments: {"C23": Sides, ...} change of each disc space, mm;
    c2c7 / upper / lower: the C2-C7, C2-C4 and C4-C7 sums (Sides, mm);
    movement: Movement; series: Series (numpy arrays);
    end_speed_mm_s / fastest_body_end: largest body speed over the last second;
    settle_time_s, settled; warnings; wall_time_s.
    """
    engine: str
    model: str
    device: str
    protocol: str
    angle_deg: float
    force_n: float
    dt_s: float
    substeps: int
    segments: Dict[str, Sides]
    c2c7: Sides
    upper: Sides
    lower: Sides
    movement: Movement
    end_speed_mm_s: float
    fastest_body_end: str
    settle_time_s: float
    settle_speed_mm_s: float
    settled: bool
    warnings: List[str]
    wall_time_s: float
    series: Series
    _summary: Dict[str, Any] = field(repr=False, compare=False, default_factory=dict)

    @staticmethod
    def _of(summary: Dict[str, Any], series: Dict[str, Any]) -> "TrialResult":
        mv = summary["movement"]
        return TrialResult(
            engine=summary["engine"], model=summary["model"], device=summary["device"],
            protocol=summary["protocol"], angle_deg=summary["angle_deg"], force_n=summary["force_N"],
            dt_s=summary["dt_s"], substeps=summary["substeps"],
            segments={k: Sides._of(v) for k, v in summary["segments"].items()},
            c2c7=Sides._of(summary["c2c7"]), upper=Sides._of(summary["upper_c2c4"]),
            lower=Sides._of(summary["lower_c4c7"]),
            movement=Movement(mv["head_displacement_mm"], mv["c2_displacement_mm"], mv["c2_rotation_deg"],
                              mv["trunk_lean_deg"], bool(mv["left_backrest"])),
            end_speed_mm_s=summary["end_state"]["max_body_speed_mm_s"],
            fastest_body_end=summary["end_state"]["fastest_body"],
            settle_time_s=summary["settle"]["time_s"],
            settle_speed_mm_s=summary["settle"]["max_body_speed_mm_s"],
            settled=bool(summary["settle"]["at_rest"]), warnings=list(summary["warnings"]),
            wall_time_s=summary["wall_time_s"], series=Series(**series), _summary=summary)

    @property
    def segment_names(self) -> List[str]:
        return list(self.segments)

    def changes_mm(self) -> np.ndarray:
        """Segment changes as an array (len(segments), 2): columns anterior, posterior, mm."""
        return np.array([[s.anterior_mm, s.posterior_mm] for s in self.segments.values()])

    def to_dict(self, series: bool = False) -> Dict[str, Any]:
        """The summary exactly as ``traction run --json`` prints it (same keys,
        same numbers); with series=True also "series": the columns as lists."""
        import copy
        d = copy.deepcopy(self._summary)
        if series:
            d["series"] = {k: v.tolist() for k, v in self.series.columns().items()}
        return d

    def to_dataframe(self) -> Any:
        """The time series as a pandas DataFrame (series.csv's columns). Needs pandas."""
        try:
            import pandas as pd  # type: ignore[import-not-found]
        except ImportError as e:  # pragma: no cover - depends on the machine
            raise ImportError("TrialResult.to_dataframe() needs pandas (apt install python3-pandas); "
                              "series.columns() gives the same columns as numpy arrays") from e
        return pd.DataFrame(self.series.columns())


# ---- trials --------------------------------------------------------------------

@dataclass
class Trial:
    """One trial for run_trials / compare_engines; the fields are run_trial's arguments."""
    model: ModelLike = "model2"
    device: DeviceLike = "inclined"
    angle_deg: float = 30.0
    force_n: float = 148.0
    protocol: ProtocolLike = "ch45"
    engine: str = DEFAULT_ENGINE
    substeps: int = 0
    dt_s: Optional[float] = None
    allow_out_of_range: bool = False
    series_stride: int = 36
    scale: Mapping[str, float] = field(default_factory=dict)
    set: Mapping[str, Union[float, str]] = field(default_factory=dict)

    def _kw(self) -> Dict[str, Any]:
        model: Any = self.model
        if not isinstance(model, ModelSpec):
            model = os.fspath(model)
        device: Any = self.device if isinstance(self.device, Device) else os.fspath(self.device)
        sets = dict(self.set)
        if any(isinstance(v, str) for v in sets.values()):
            # values with units: converted (and their dimension checked) by ModelSpec.set
            if not isinstance(model, ModelSpec):
                model = load_model(model)
            else:
                model = model.copy()
            for k, v in self.scale.items():
                model.scale(k, float(v))
            for k, v in sets.items():
                model.set(k, v)
            scale: Dict[str, float] = {}
            sets = {}
        else:
            scale = {k: float(v) for k, v in self.scale.items()}
        return {"model": model, "device": device, "angle_deg": float(self.angle_deg),
                "force_n": float(self.force_n), "protocol": self.protocol, "engine": self.engine,
                "substeps": int(self.substeps), "dt_s": self.dt_s,
                "allow_out_of_range": bool(self.allow_out_of_range),
                "series_stride": int(self.series_stride), "scale": scale,
                "set": {k: float(v) for k, v in sets.items()}}


def run_trial(model: ModelLike = "model2", device: DeviceLike = "inclined", angle_deg: float = 30.0,
              force_n: float = 148.0, protocol: ProtocolLike = "ch45", engine: str = DEFAULT_ENGINE, *,
              substeps: int = 0, dt_s: Optional[float] = None, allow_out_of_range: bool = False,
              series_stride: int = 36, scale: Optional[Mapping[str, float]] = None,
              set: Optional[Mapping[str, Union[float, str]]] = None) -> TrialResult:
    """Run one traction trial (place, settle, baseline, pull, hold, measure).

    Arguments (the command ``traction run``'s options):
      model: a model name ("model2"), a model file, or a ModelSpec (load_model).
      device: "inclined" (chair reclined by the angle, vertical pull),
          "sitting" (upright, pull rotated forward by the angle), a device file
          or a Device (load_device).
      angle_deg: traction angle, degrees (the device allows 10..40).
      force_n: target traction force, newtons (the device allows 60..200).
      protocol: "ch45" (10 s ramp, 5 s hold), "ch3" (60 s ramp, 5 s hold),
          "intermittent", "quick", or a Protocol object.
      engine: physics engine, "bullet" or "ode" (see engines()).
      substeps: internal steps per time step; 0 = the engine's choice.
      dt_s: time step, s; None = the protocol's (1/360 s).
      allow_out_of_range: run outside the device's angle/force ranges (a warning is recorded).
      series_stride: record the time series every N steps (0 = none).
      scale: {GROUP: FACTOR} parameter-group scales (``--scale``), applied first.
      set: {NAME: VALUE} named parameters (``--set``): a number in SI units,
          or a string with a unit ("63.5 N/mm", "1.5 Nm/deg").

    Returns a TrialResult (attributes in mm, deg, N, s; time series as numpy arrays).
    Raises ModelError (file:line) for a bad model or device, ValueError for
    inputs out of range or unknown names, DivergenceError when the simulation
    diverges. The GIL is released while the trial runs.
    """
    t = Trial(model, device, angle_deg, force_n, protocol, engine, substeps, dt_s, allow_out_of_range,
              series_stride, dict(scale or {}), dict(set or {}))
    return TrialResult._of(*_core.run_trial(t._kw()))


TrialLike = Union[Trial, Mapping[str, Any]]


def _trial(t: TrialLike) -> Trial:
    return t if isinstance(t, Trial) else Trial(**dict(t))


def run_trials(trials: Iterable[TrialLike], jobs: int = 2,
               raise_on_error: bool = True) -> List[Union[TrialResult, RuntimeError]]:
    """Run many trials on the library's worker threads (the GIL is released).

    trials: Trial objects or dicts of run_trial's keyword arguments.
    jobs: worker threads (<= 0: one per hardware thread); the results do not depend on it.
    raise_on_error: raise RuntimeError naming the first failed trial; if False,
        a failed trial's entry is a RuntimeError with its message.
    Returns the results in the order of ``trials``, identical to running each
    with ``traction run``.
    """
    kws = [_trial(t)._kw() for t in trials]
    out: List[Union[TrialResult, RuntimeError]] = []
    for i, item in enumerate(_core.run_trials(kws, int(jobs))):
        if isinstance(item, str):
            if raise_on_error:
                raise RuntimeError(f"trial {i}: {item}")
            out.append(RuntimeError(item))
        else:
            out.append(TrialResult._of(*item))
    return out


def compare_engines(trial: TrialLike, engines: Sequence[str] = ("bullet", "ode")) -> Dict[str, Any]:
    """Run one trial on several engines and compare (``traction compare-engines``).

    Returns {label, max_diff_mm, max_rel, worst, series_max_rel, within_tolerance,
    at_rest, ok, runs: {engine: TrialResult}}.
    """
    d = _core.compare_engines(_trial(trial)._kw(), list(engines))
    d["runs"] = {k: TrialResult._of(*v) for k, v in d["runs"].items()}
    return d


def sweep(out: Union[str, "os.PathLike[str]"], *, models: Sequence[str] = ("model2",),
          variants: Sequence[Mapping[str, Mapping[str, float]]] = ({},),
          devices: Sequence[str] = ("inclined",), angles_deg: Sequence[float] = (30.0,),
          forces_n: Sequence[float] = (148.0,), protocols: Sequence[ProtocolLike] = ("ch45",),
          engines: Sequence[str] = ("bullet",), substeps: int = 0, allow_out_of_range: bool = False,
          jobs: int = 1) -> Dict[str, Any]:
    """Run a grid of trials kept on disk under ``out`` (``traction sweep``, docs/sweep.md).

    The grid is models x variants x devices x angles_deg (deg) x forces_n (N) x
    protocols x engines. A variant is {"scale": {GROUP: FACTOR}, "set": {NAME: SI value}}.
    Trials already on disk are not run again (an interrupted sweep resumes).
    Returns {total, computed, skipped, failed, corrupted, not_run, complete,
    elapsed_s, csv_path, records: [{key, inputs, ok, error, summary}]} where a
    summary is the ``traction run --json`` dict (lengths round-trip through the
    result files in mm).
    """
    vs = [(sorted(dict(v.get("scale", {})).items()), sorted(dict(v.get("set", {})).items())) for v in variants]
    for v in variants:
        unknown = set(v) - {"scale", "set"}
        if unknown:
            raise ValueError(f"a variant has 'scale' and 'set', got {sorted(unknown)}")
    return _core.sweep(os.fspath(out), list(models), vs, list(devices), [float(a) for a in angles_deg],
                       [float(f) for f in forces_n], list(protocols), list(engines), int(substeps),
                       bool(allow_out_of_range), int(jobs))


# ---- analysis ----------------------------------------------------------------

def effects(library: str = "all") -> List[Dict[str, Any]]:
    """The candidate effects of discover(): what ``traction effects --library LIBRARY
    --json`` prints ([{name, library, summary, source, smooth, parameters: [{name,
    unit, doc, lower, upper, neutral, step}]}]). library: "builtin" (the
    rescalings), "physiology" or "all". Raises ValueError for any other."""
    return _core.effects(library)


@dataclass(frozen=True)
class MeasuredData:
    """Disc-space changes in the experiment CSV layout (models/data/segment_changes.csv).

    rows: [{position, side, segment, angle_deg, change_mm}]; csv: the file's text
    (from synth) and file: where it was read or written ("" if neither).
    """
    rows: List[Dict[str, Any]]
    csv: str = ""
    file: str = ""

    def change_mm(self) -> np.ndarray:
        """The change_mm column as an array (len(rows),), mm."""
        return np.array([r["change_mm"] for r in self.rows], dtype=float)

    def find(self, position: str, side: str, segment: str, angle_deg: float) -> Optional[float]:
        """The change (mm) of one device/side/segment/angle, or None."""
        for r in self.rows:
            if (r["position"], r["side"], r["segment"]) == (position, side, segment) and \
                    abs(r["angle_deg"] - angle_deg) < 1e-9:
                return float(r["change_mm"])
        return None


def read_measured(path: Union[str, "os.PathLike[str]"] = "segment_changes.csv") -> MeasuredData:
    """Read measured data (a file, or a name on the model search path's data/).
    Raises ModelError naming the file and line of every bad row."""
    rows, file = _core.read_measured(os.fspath(path))
    return MeasuredData(rows, "", file)


def synth(model: str = "model1-ch5", *, effects: Optional[Mapping[str, Union[float, Sequence[float]]]] = None,
          noise_mm: float = 0.0, seed: int = 1, engine: str = DEFAULT_ENGINE, protocol: ProtocolLike = "ch45",
          angles_deg: Sequence[float] = (10, 20, 30, 40), devices: Sequence[str] = ("inclined", "sitting"),
          segments: Sequence[str] = ("C23", "C34", "C45", "C56", "C67"), jobs: int = 2,
          out: Optional[Union[str, "os.PathLike[str]"]] = None) -> MeasuredData:
    """Synthetic "measured" data (``traction synth``): the model with effects
    applied (in order), simulated on the grid, plus Gaussian noise.

    effects: {EFFECT: value or [values]} in each parameter's unit (see effects()).
    noise_mm: noise SD per segment value, mm. seed: random seed (deterministic).
    engine, protocol: how the grid is simulated. angles_deg: traction angles, deg.
    jobs: worker threads. out: also write the CSV here (atomically).
    """
    eff = [(k, [float(v)] if isinstance(v, (int, float)) else [float(x) for x in v])
           for k, v in (effects or {}).items()]
    o = os.fspath(out) if out is not None else ""
    rows, csv = _core.synth(model, eff, float(noise_mm), int(seed), engine, protocol,
                            [float(a) for a in angles_deg], list(devices), list(segments), int(jobs), o)
    return MeasuredData(rows, csv, o)


def _data_path(data: Union[str, "os.PathLike[str]", MeasuredData]) -> str:
    if isinstance(data, MeasuredData):
        if not data.file:
            raise ValueError("this MeasuredData has no file; pass out=... to synth()")
        return data.file
    return os.fspath(data)


def calibrate(model: str = "model2", data: Union[str, "os.PathLike[str]", MeasuredData] = "segment_changes.csv",
              *, free: Sequence[str] = ("rotational_scale", "ligament_scale"),
              bounds: Optional[Mapping[str, Tuple[float, float]]] = None,
              start: Optional[Mapping[str, float]] = None, devices: Sequence[str] = (),
              angles_deg: Sequence[float] = (), include_totals: bool = False, engine: str = DEFAULT_ENGINE,
              protocol: ProtocolLike = "ch45", force_n: float = 148.0, jobs: int = 2,
              algorithm: str = "bobyqa", max_evals: int = 60,
              out: Optional[Union[str, "os.PathLike[str]"]] = None,
              name: str = "") -> Tuple[Dict[str, Any], ModelSpec]:
    """Fit named model parameters to measured data (``traction calibrate``).

    free: rotational_scale, ligament_scale (relative, 1 = the file), scale:GROUP,
        or a ModelSpec.set name (absolute, SI). bounds: {NAME: (lo, hi)};
        start: {NAME: value}. devices / angles_deg (deg): use only these rows.
    include_totals: fit the C2-C7 totals too. engine, protocol, force_n (N): the trials.
    jobs: worker threads per evaluation. algorithm: NLopt bobyqa, neldermead, sbplx, cobyla.
    max_evals: objective evaluations. out: also write the report directory
    (calibration.json, fit.csv, report.md, figures, NAME.xml).
    Returns (the calibration.json dict, the fitted ModelSpec).
    """
    b = {k: (float(v[0]), float(v[1])) for k, v in (bounds or {}).items()}
    s = {k: float(v) for k, v in (start or {}).items()}
    return _core.calibrate(model, _data_path(data), list(free), b, s, list(devices),
                           [float(a) for a in angles_deg], bool(include_totals), engine, protocol,
                           float(force_n), int(jobs), algorithm, int(max_evals),
                           os.fspath(out) if out is not None else "", name)


def discover(base: str = "model1-ch5", data: Union[str, "os.PathLike[str]", MeasuredData] = "segment_changes.csv",
             *, noise_mm: Optional[float] = None, seed: int = 1, engine: str = DEFAULT_ENGINE,
             protocol: ProtocolLike = "ch45", effects: Sequence[str] = (), free: Sequence[str] = (),
             angles_deg: Sequence[float] = (), jobs: int = 2, max_effects: int = 3, bootstrap: int = 200,
             refine: int = 4, out: Optional[Union[str, "os.PathLike[str]"]] = None
             ) -> Tuple[Dict[str, Any], ModelSpec]:
    """Find which candidate effect the base model is missing (``traction discover``).

    noise_mm: noise SD per segment value, mm (None: the default, 0.3, stated as such).
    seed: bootstrap seed. effects: candidates (default: all). free: base parameters
    to recalibrate first. angles_deg: use only these angles of the data, deg.
    jobs: worker threads (results do not depend on it). max_effects: stop after
    naming this many. bootstrap: resamples. refine: candidates fitted with real
    simulations per round. out: also write the report directory.
    Returns (the summary.json dict, the final ModelSpec with the named effects).
    """
    return _core.discover(base, _data_path(data), noise_mm, int(seed), engine, protocol, list(effects),
                          list(free), [float(a) for a in angles_deg], int(jobs), int(max_effects),
                          int(bootstrap), int(refine), os.fspath(out) if out is not None else "")
