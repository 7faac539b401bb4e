"""proptrade from Python: propeller blade-twist optimisation and mission trade studies.

The engine is proptrade's Rust library (Dorfling & Rokhsaz, J. Aircraft 52(4), 2015, with
the displaced wake of docs/model.md); this package is a thin layer over it: every number
comes from the same code as the ``proptrade`` command, and every result holds the JSON
that ``--format json`` prints (``result.data``) beside its tables as polars DataFrames.

Quantities are unit strings as in the input files (``"300 kt"``, ``"850 hp"``,
``"15000 ft"``, ``"26 deg"``) or plain numbers in SI units (m, m/s, W, N, rad). Options are
their words (``tip_loss="prandtl"``, ``wake="light"``). A keyword left out takes the
command line's default. Errors raise by their kind, each a :class:`Error`:
:class:`InputError` (bad input, also a ``ValueError``; the message names the field, as the
keyword it is given by), :class:`InfeasibleError` (a case the model or the aircraft cannot
fly) and :class:`ConvergenceError` (an iteration that did not settle); :class:`Error`
itself for a file that cannot be written.

>>> import proptrade
>>> study = proptrade.Mission.from_toml("missions/tbm850-loiter-dash.toml").run()
>>> study.verdict["lost_energy_saving_percent"]  # doctest: +SKIP
"""

from __future__ import annotations

import io
import json
import os
from pathlib import Path
from typing import Any, Dict, List, Mapping, Optional, Sequence, Union

import polars as pl

from . import _native
from ._native import ConvergenceError, Error, InfeasibleError, InputError

__all__ = [
    "Error",
    "InputError",
    "InfeasibleError",
    "ConvergenceError",
    "Propeller",
    "Mission",
    "Study",
    "Result",
    "Analysis",
    "Optimum",
    "Design",
    "analyze",
    "optimize",
    "design",
    "map",
    "polar",
    "goldstein",
    "paper",
    "mission",
    "sweep",
    "merge",
]

Quantity = Union[str, float, int]
PathLike = Union[str, "os.PathLike[str]"]


def _frame(data: bytes) -> pl.DataFrame:
    return pl.read_parquet(io.BytesIO(data))


def _kwargs(**given: Any) -> str:
    """The keyword arguments given (``None`` meaning "not given") as a request's JSON."""
    return json.dumps({k: v for k, v in given.items() if v is not None})


def _model(tip_loss, compressibility, stations, wake) -> Dict[str, Any]:
    return dict(
        tip_loss=tip_loss, compressibility=compressibility, stations=stations, wake=wake
    )


def _source_of_file(path: PathLike) -> tuple:
    return ("file", os.fspath(path), "", "")


def _source_of(value: Any, argument: str, kind: type) -> tuple:
    """The source of a ``Propeller`` or ``Mission`` argument: the object's own, or the
    file at a path (``str`` or ``os.PathLike``); anything else is a ``TypeError`` that
    names the argument."""
    if isinstance(value, kind):
        return value._source
    if isinstance(value, (str, os.PathLike)):
        return _source_of_file(value)
    raise TypeError(
        f"{argument} must be a proptrade.{kind.__name__} or the path of its file, "
        f"not {type(value).__name__}"
    )


def _source_of_table(table: Mapping[str, Any], base: PathLike, name: str) -> tuple:
    return ("table", json.dumps(table), os.fspath(base), name)


class Result:
    """A command's result: ``data`` is the JSON that ``--format json`` prints, as a dict;
    its fields are also attributes (``result.ct``); ``table`` is its table."""

    def __init__(self, data: Dict[str, Any], table: pl.DataFrame):
        self.data = data
        self.table = table

    def __getattr__(self, name: str) -> Any:
        try:
            return self.__dict__["data"][name]
        except KeyError:
            raise AttributeError(name) from None

    @property
    def warnings(self) -> List[str]:
        """Where the result lies outside the model's comfort (empty when it does not)."""
        return list(self.data.get("warnings", []))

    def __repr__(self) -> str:
        keys = ", ".join(
            f"{k}={self.data[k]!r}"
            for k in ("ct", "cp", "efficiency", "blades", "pitch")
            if k in self.data
        )
        return f"<{type(self).__name__} {keys}>"


class Analysis(Result):
    """A blade at one condition: CT, CP, efficiency, thrust [N], power [W] (``data``) and the
    station table (``stations``: x, blade angle, angles of attack and induced, Mach,
    Reynolds, Cl, Cd, dCT/dx, dCP/dx)."""

    @property
    def stations(self) -> pl.DataFrame:
        return self.table


class Optimum(Analysis):
    """The optimum twist at one condition; ``propeller`` is the optimum blade (write it with
    ``optimum.write(path)``, and ``analyze`` reads it back to the same CT and CP)."""

    def __init__(self, data: Dict[str, Any], table: pl.DataFrame, blade_toml: str):
        super().__init__(data, table)
        self.blade_toml = blade_toml
        self.propeller = Propeller.from_toml_text(blade_toml)

    def write(self, path: PathLike, force: bool = False) -> Path:
        """Writes the optimum blade as a propeller file, the one that
        ``optimize --write-blade`` writes."""
        return _write_new(path, self.blade_toml, force)


class Design(Result):
    """A designed blade (chord and twist) at one condition: CT, CP, efficiency, activity
    factor and solidity (``data``), the stations (``stations``: x, chord over the tip
    radius, blade angle, Cl), the blade as a propeller (``propeller``; ``write(path)``
    writes its file, which ``analyze`` reads back) and the plot of its chord and blade
    angle (``svg``; ``write_plot(path)``)."""

    def __init__(self, data: Dict[str, Any], table: pl.DataFrame, blade_toml: str, svg: str):
        super().__init__(data, table)
        self.blade_toml = blade_toml
        self.svg = svg
        self.propeller = Propeller.from_toml_text(blade_toml)

    @property
    def stations(self) -> pl.DataFrame:
        return self.table

    def write(self, path: PathLike, force: bool = False) -> Path:
        """Writes the designed blade as a propeller file, the one that
        ``design --write-blade`` writes."""
        return _write_new(path, self.blade_toml, force)

    def write_plot(self, path: PathLike, force: bool = False) -> Path:
        """Writes the plot of chord and blade angle, the one that ``design --plot`` writes."""
        return _write_new(path, self.svg, force)


def _write_new(path: PathLike, text: str, force: bool) -> Path:
    """Writes ``text`` to ``path`` whole or not at all; refuses to replace a file unless
    ``force``."""
    return Path(_native.write_new_file(os.fspath(path), text, force))


class Propeller:
    """A propeller: its blade count, diameter, hub ratio, sections and (optionally) blade
    angles, from a propeller file or from a dict with the file's fields."""

    def __init__(self, source: tuple):
        self._source = source
        self._info = json.loads(_native.propeller_info(source))

    @classmethod
    def from_toml(cls, path: PathLike) -> "Propeller":
        """Reads a propeller file (its polar files are taken relative to it)."""
        return cls(_source_of_file(path))

    @classmethod
    def from_dict(
        cls, table: Mapping[str, Any], base: PathLike = ".", name: str = "propeller"
    ) -> "Propeller":
        """A propeller from the ``[propeller]`` table's fields (or ``{"propeller": {...}}``);
        polar files are taken relative to ``base``; ``name`` is used when it has none."""
        return cls(_source_of_table(table, base, name))

    @classmethod
    def from_toml_text(
        cls, text: str, base: PathLike = ".", name: str = "propeller"
    ) -> "Propeller":
        """A propeller from a propeller file's text."""
        return cls(("toml", text, os.fspath(base), name))

    @property
    def name(self) -> str:
        return self._info["name"]

    @property
    def blades(self) -> int:
        return self._info["blades"]

    @property
    def diameter(self) -> float:
        """Diameter [m]."""
        return self._info["diameter_m"]

    @property
    def hub_ratio(self) -> float:
        return self._info["hub_ratio"]

    def to_toml(self) -> str:
        """The propeller file's text."""
        return _native.propeller_toml(self._source)

    def write(self, path: PathLike, force: bool = False) -> Path:
        """Writes the propeller file (refuses to replace a file unless ``force``)."""
        return _write_new(path, self.to_toml(), force)

    def analyze(self, **kwargs: Any) -> Analysis:
        """See :func:`analyze`."""
        return analyze(self, **kwargs)

    def optimize(self, **kwargs: Any) -> Optimum:
        """See :func:`optimize`."""
        return optimize(self, **kwargs)

    def design(self, **kwargs: Any) -> "Design":
        """See :func:`design`."""
        return design(self, **kwargs)

    def map(self, **kwargs: Any) -> Result:
        """See :func:`map`."""
        return map(self, **kwargs)

    def polar(self, **kwargs: Any) -> Result:
        """See :func:`polar`."""
        return polar(self, **kwargs)

    def __repr__(self) -> str:
        return (
            f"<Propeller {self.name!r}: {self.blades} blades, "
            f"D = {self.diameter:.4g} m, hub ratio {self.hub_ratio:g}>"
        )


def analyze(
    propeller: Union["Propeller", PathLike],
    *,
    rpm: float,
    advance_ratio: Optional[float] = None,
    speed: Optional[Quantity] = None,
    altitude: Optional[Quantity] = None,
    pitch: Optional[Quantity] = None,
    power: Optional[Quantity] = None,
    power_coefficient: Optional[float] = None,
    thrust: Optional[Quantity] = None,
    thrust_coefficient: Optional[float] = None,
    tip_loss: Optional[str] = None,
    compressibility: Optional[str] = None,
    stations: Optional[int] = None,
    wake: Optional[str] = None,
) -> Analysis:
    """The blade of a propeller file at one condition, as ``proptrade analyze``.

    The condition: ``rpm`` [rev/min] and ``advance_ratio`` (J = V/(n D)) or ``speed``,
    at ``altitude`` (ISA 1976, default sea level). Optionally re-pitched: ``pitch`` (the
    blade angle at x = 0.75), or to a ``power``/``power_coefficient``/``thrust``/
    ``thrust_coefficient`` (at most one). Model: ``tip_loss`` (goldstein, prandtl, none),
    ``compressibility`` (kaplan, prandtl-glauert, none), ``stations`` (4 to 2000, default
    40), ``wake`` (displaced, the default, or light: the paper's).
    """
    request = _kwargs(
        rpm=rpm,
        advance_ratio=advance_ratio,
        speed=speed,
        altitude=altitude,
        pitch=pitch,
        power=power,
        power_coefficient=power_coefficient,
        thrust=thrust,
        thrust_coefficient=thrust_coefficient,
        **_model(tip_loss, compressibility, stations, wake),
    )
    data, table = _native.analyze(_source_of(propeller, "propeller", Propeller), request)
    return Analysis(json.loads(data), _frame(table))


def optimize(
    propeller: Union["Propeller", PathLike],
    *,
    rpm: float,
    advance_ratio: Optional[float] = None,
    speed: Optional[Quantity] = None,
    altitude: Optional[Quantity] = None,
    max_efficiency: bool = False,
    power: Optional[Quantity] = None,
    power_coefficient: Optional[float] = None,
    thrust: Optional[Quantity] = None,
    thrust_coefficient: Optional[float] = None,
    multiplier: Optional[float] = None,
    lock_multiplier: Optional[float] = None,
    tip_loss: Optional[str] = None,
    compressibility: Optional[str] = None,
    stations: Optional[int] = None,
    wake: Optional[str] = None,
    write_blade: Optional[PathLike] = None,
    force: bool = False,
) -> Optimum:
    """The optimum twist at one condition by the Euler-Lagrange equation, as
    ``proptrade optimize``: maximum efficiency (the default), maximum thrust at a
    ``power``/``power_coefficient``, minimum power at a ``thrust``/``thrust_coefficient``,
    or the family member at a Lagrange ``multiplier`` or Lock's ``lock_multiplier`` (at
    most one). The condition and the model as for :func:`analyze`. ``write_blade``: also
    writes the optimum blade's propeller file there (``force``: replacing a file; the
    policy is checked before the optimisation, as the command's ``--write-blade``).
    """
    if write_blade is not None:
        # Refused before any work, as the command refuses it.
        _native.check_new_file(os.fspath(write_blade), force)
    request = _kwargs(
        rpm=rpm,
        advance_ratio=advance_ratio,
        speed=speed,
        altitude=altitude,
        max_efficiency=max_efficiency or None,
        power=power,
        power_coefficient=power_coefficient,
        thrust=thrust,
        thrust_coefficient=thrust_coefficient,
        multiplier=multiplier,
        lock_multiplier=lock_multiplier,
        **_model(tip_loss, compressibility, stations, wake),
    )
    data, table, blade = _native.optimize(_source_of(propeller, "propeller", Propeller), request)
    optimum = Optimum(json.loads(data), _frame(table), blade)
    if write_blade is not None:
        optimum.write(write_blade, force=force)
    return optimum


def design(
    propeller: Union["Propeller", PathLike],
    *,
    rpm: float,
    design_cl: str,
    advance_ratio: Optional[float] = None,
    speed: Optional[Quantity] = None,
    altitude: Optional[Quantity] = None,
    max_efficiency: bool = False,
    power: Optional[Quantity] = None,
    power_coefficient: Optional[float] = None,
    thrust: Optional[Quantity] = None,
    thrust_coefficient: Optional[float] = None,
    multiplier: Optional[float] = None,
    lock_multiplier: Optional[float] = None,
    loading: Optional[str] = None,
    tip_loss: Optional[str] = None,
    compressibility: Optional[str] = None,
    stations: Optional[int] = None,
    wake: Optional[str] = None,
    write_blade: Optional[PathLike] = None,
    plot: Optional[PathLike] = None,
    force: bool = False,
) -> Design:
    """The blade itself, chord and twist, at one condition and requirement, as
    ``proptrade design``: the Euler-Lagrange optimum (the objectives of :func:`optimize`)
    with every station at the design lift coefficient ``design_cl`` (``"0.5"``, or
    ``"0.8,0.4"`` linear from the hub to the tip); the propeller gives the blade count,
    diameter, hub and sections. ``loading``: ``"viscous"`` (the default: the optimum at each
    station's drag-lift ratio) or ``"inviscid"`` (the minimum-induced-loss loading with the
    drag added to the totals, as XROTOR's DESI). ``write_blade`` and ``plot``: also write the
    blade's file and the plot there (``force``: replacing files; checked before the
    design)."""
    for path in (write_blade, plot):
        if path is not None:
            _native.check_new_file(os.fspath(path), force)
    request = _kwargs(
        rpm=rpm,
        design_cl=design_cl,
        loading=loading,
        advance_ratio=advance_ratio,
        speed=speed,
        altitude=altitude,
        max_efficiency=max_efficiency or None,
        power=power,
        power_coefficient=power_coefficient,
        thrust=thrust,
        thrust_coefficient=thrust_coefficient,
        multiplier=multiplier,
        lock_multiplier=lock_multiplier,
        **_model(tip_loss, compressibility, stations, wake),
    )
    data, table, blade, svg = _native.design(
        _source_of(propeller, "propeller", Propeller), request
    )
    designed = Design(json.loads(data), _frame(table), blade, svg)
    if write_blade is not None:
        designed.write(write_blade, force=force)
    if plot is not None:
        designed.write_plot(plot, force=force)
    return designed


def map(
    propeller: Union["Propeller", PathLike],
    *,
    rpm: float,
    advance_ratio: Optional[str] = None,
    speed: Optional[str] = None,
    altitude: Optional[Quantity] = None,
    pitch: Union[Quantity, Sequence[Quantity], None] = None,
    pitch_range: Optional[str] = None,
    tip_loss: Optional[str] = None,
    compressibility: Optional[str] = None,
    stations: Optional[int] = None,
    wake: Optional[str] = None,
    out: Optional[PathLike] = None,
) -> Result:
    """The off-design map of the file's blade, as ``proptrade map``: ``advance_ratio``
    (``"0.2..2.4:23"``) or ``speed`` (``"60kt..320kt:27"``) at ``rpm`` and ``altitude``, at
    each collective setting ``pitch`` (a blade angle at x = 0.75, or a list of them; default
    the file's) or ``pitch_range`` (``"15deg..45deg:7"``). ``table``: one row per point
    (rpm, altitude_m, advance_ratio, speed_kt, beta75_deg, ct, cp, efficiency, thrust_n,
    power_kw, regime, tip_mach). ``out``: also write the table and the SVG plots there.
    """
    if isinstance(pitch, (str, float, int)):
        pitch = [pitch]
    request = _kwargs(
        rpm=rpm,
        advance_ratio=advance_ratio,
        speed=speed,
        altitude=altitude,
        pitch=list(pitch) if pitch is not None else None,
        pitch_range=pitch_range,
        **_model(tip_loss, compressibility, stations, wake),
    )
    data, table, _ = _native.map(
        _source_of(propeller, "propeller", Propeller),
        request,
        os.fspath(out) if out is not None else None,
    )
    return Result(json.loads(data), _frame(table))


def polar(
    propeller: Union["Propeller", PathLike],
    *,
    x: float = 0.75,
    rpm: Optional[float] = None,
    advance_ratio: Optional[float] = None,
    speed: Optional[Quantity] = None,
    altitude: Optional[Quantity] = None,
    reynolds: Optional[float] = None,
    mach: Optional[float] = None,
    compressibility: Optional[str] = None,
    alpha: Optional[Sequence[float]] = None,
    flap_chord: Optional[float] = None,
    flap_deflection: Optional[Quantity] = None,
    flap_effectiveness: Optional[float] = None,
    flap_drag_factor: Optional[float] = None,
    out: Optional[PathLike] = None,
) -> Result:
    """The section polar the engine uses at station ``x``, as ``proptrade polar``: at an
    operating condition (``rpm`` with ``advance_ratio`` or ``speed``, ``altitude``), at a
    ``reynolds`` and ``mach`` number, or with neither at the section's reference Reynolds
    number and Mach 0; ``alpha`` = (from, to, step) [deg], default (-10, 25, 0.5); with a
    trailing-edge flap of ``flap_chord`` deflected by ``flap_deflection``.
    """
    request = _kwargs(
        x=x,
        rpm=rpm,
        advance_ratio=advance_ratio,
        speed=speed,
        altitude=altitude,
        reynolds=reynolds,
        mach=mach,
        compressibility=compressibility,
        alpha=list(alpha) if alpha is not None else None,
        flap_chord=flap_chord,
        flap_deflection=flap_deflection,
        flap_effectiveness=flap_effectiveness,
        flap_drag_factor=flap_drag_factor,
    )
    data, table, _ = _native.polar(
        _source_of(propeller, "propeller", Propeller),
        request,
        os.fspath(out) if out is not None else None,
    )
    return Result(json.loads(data), _frame(table))


def goldstein(
    blades: int,
    *,
    inv_pitch: Optional[float] = None,
    wake_pitch: Optional[float] = None,
    advance_ratio: Optional[float] = None,
    x: Optional[Sequence[float]] = None,
) -> Result:
    """Goldstein's tip-loss factor G0 = K/K_Betz over the span beside Prandtl's, as
    ``proptrade goldstein``: ``blades`` and the wake pitch as ``inv_pitch`` (1/l, as in
    Tibery & Wrench), ``wake_pitch`` (l) or ``advance_ratio`` (J = pi l), one of them;
    ``x``: the stations (default 0.1 ... 1)."""
    request = _kwargs(
        blades=blades,
        inv_pitch=inv_pitch,
        pitch=wake_pitch,
        advance_ratio=advance_ratio,
        x=list(x) if x is not None else None,
    )
    data, table = _native.goldstein(request)
    return Result(json.loads(data), _frame(table))


class Study:
    """A mission study: the optimum blade per segment, every blade at every segment, the
    mission energy and the verdict.

    ``summary`` is the JSON of ``proptrade mission --format json`` as a dict and
    ``verdict`` its verdict; ``tables`` holds every table that ``mission --out`` writes
    (``designs``, ``design_stations``, ``cross``, ``energy``, ``verdict``, the matrices, ``twist``, and
    ``takeoff``, ``mechanisms``, ``mechanism_segments``, ``authority``, ``actuation``, ``references``
    where the study has them), each also an attribute (``study.designs``).
    """

    def __init__(self, native: Any):
        self._native = native
        self.summary: Dict[str, Any] = json.loads(native.json())
        self.tables: Dict[str, pl.DataFrame] = {
            name: _frame(data) for name, data in native.tables()
        }

    def __getattr__(self, name: str) -> pl.DataFrame:
        tables = self.__dict__.get("tables", {})
        if name in tables:
            return tables[name]
        raise AttributeError(name)

    @property
    def verdict(self) -> Optional[Dict[str, Any]]:
        """Fixed against variable twist (None when the study has no verdict)."""
        return self.summary.get("verdict")

    @property
    def warnings(self) -> List[str]:
        return list(self.summary.get("warnings", []))

    def text(self, units: Optional[str] = None) -> str:
        """The readable summary the command prints: the answer first (units: si, us, both;
        default the mission file's)."""
        return self._native.text(units)

    def write(self, out: PathLike, units: Optional[str] = None) -> Path:
        """Writes the tables (CSV, Parquet, Markdown), SVG plots and report.md into ``out``
        (replaced atomically), as ``mission --out``."""
        return Path(self._native.write(os.fspath(out), units))

    def __repr__(self) -> str:
        return f"<Study {self.summary.get('name', '')!r}: tables {sorted(self.tables)}>"


class Mission:
    """A mission: the aircraft, its engine, its flight segments and the propeller, from a
    mission file or from a dict with the file's fields."""

    def __init__(self, source: tuple):
        self._source = source

    @classmethod
    def from_toml(cls, path: PathLike) -> "Mission":
        """Reads a mission file (its propeller file is taken relative to it)."""
        return cls(_source_of_file(path))

    @classmethod
    def from_dict(
        cls, table: Mapping[str, Any], base: PathLike = ".", name: str = "mission"
    ) -> "Mission":
        """A mission from the file's fields; ``propeller`` (a path) is taken relative to
        ``base``; ``name`` is used when the table has none."""
        return cls(_source_of_table(table, base, name))

    def run(
        self,
        *,
        authority: Optional[Sequence[float]] = None,
        tip_loss: Optional[str] = None,
        compressibility: Optional[str] = None,
        stations: Optional[int] = None,
        wake: Optional[str] = None,
        maps: bool = False,
    ) -> Study:
        """Runs the study, as ``proptrade mission``: model options over the file's
        ``[model]``; ``authority``: limits [deg] at which every mechanism is also flown;
        ``maps``: the blades' off-design maps too (``tables["blade_maps"]``; ``write``
        draws them either way)."""
        request = _kwargs(
            authority=list(authority) if authority is not None else None,
            maps=maps or None,
            **_model(tip_loss, compressibility, stations, wake),
        )
        return Study(_native.mission(self._source, request))

    def sweep(self, vary: Mapping[str, str], **kwargs: Any) -> pl.DataFrame:
        """See :func:`sweep`."""
        return sweep(self, vary, **kwargs)


def mission(
    mission: Union["Mission", PathLike],
    *,
    authority: Optional[Sequence[float]] = None,
    tip_loss: Optional[str] = None,
    compressibility: Optional[str] = None,
    stations: Optional[int] = None,
    wake: Optional[str] = None,
    out: Optional[PathLike] = None,
    units: Optional[str] = None,
) -> Study:
    """The study of a mission (a :class:`Mission` or the path of its file), as
    ``proptrade mission``: see :meth:`Mission.run`; with ``out``, its report written there
    too, in ``units`` (si, us, both; default the file's), as ``--out``."""
    if not isinstance(mission, Mission):
        if not isinstance(mission, (str, os.PathLike)):
            raise TypeError(
                "mission must be a proptrade.Mission or the path of its file, "
                f"not {type(mission).__name__}"
            )
        mission = Mission.from_toml(mission)
    study = mission.run(
        authority=authority,
        tip_loss=tip_loss,
        compressibility=compressibility,
        stations=stations,
        wake=wake,
    )
    if out is not None:
        study.write(out, units=units)
    return study


def sweep(
    mission: Union["Mission", PathLike],
    vary: Mapping[str, str],
    *,
    threads: Optional[int] = None,
    shard: Optional[str] = None,
    out: Optional[PathLike] = None,
    progress: bool = False,
    tip_loss: Optional[str] = None,
    compressibility: Optional[str] = None,
    stations: Optional[int] = None,
    wake: Optional[str] = None,
) -> pl.DataFrame:
    """A grid of complete studies, as ``proptrade sweep``: ``vary`` maps each field
    (``"dash.speed"``, ``"aircraft.weight"``) to its values ``"START..END:COUNT"``
    (``"220kt..320kt:11"``); one row per point with its verdict. ``threads``: worker
    threads (default every core); ``shard``: ``"I/N"`` for one part of the grid (merge the
    parts with :func:`merge`); ``out``: also write sweep.csv/.parquet/.md and saving.svg
    (and a part's part.json) there; ``progress``: a progress bar on stderr (in a
    terminal)."""
    request = _kwargs(
        vary=[f"{k}={v}" for k, v in vary.items()],
        threads=threads,
        shard=shard,
        **_model(tip_loss, compressibility, stations, wake),
    )
    _, table, _ = _native.sweep(
        _source_of(mission, "mission", Mission),
        request,
        os.fspath(out) if out is not None else None,
        progress,
    )
    return _frame(table)


def paper(
    propeller: Union["Propeller", PathLike],
    *,
    data: Optional[PathLike] = None,
    out: PathLike = "out/paper",
    tip_loss: Optional[str] = None,
    compressibility: Optional[str] = None,
    stations: Optional[int] = None,
    wake: Optional[str] = None,
) -> Path:
    """The paper's Table 2 conditions and Table 3 optima reproduced with ``propeller``, as
    ``proptrade paper``: writes the report into ``out`` (a folder proptrade did not write
    is refused) and returns the path of its ``paper.md``. ``data``: a folder with the
    paper's tables (default: the copies built into proptrade). The paper's cases are
    light-loading ones: ``wake`` may only be ``"light"``."""
    request = _kwargs(
        data=os.fspath(data) if data is not None else None,
        out=os.fspath(out),
        **_model(tip_loss, compressibility, stations, wake),
    )
    _summary, report = _native.paper(_source_of(propeller, "propeller", Propeller), request)
    return Path(report)


def merge(out: PathLike, parts: Sequence[PathLike]) -> Path:
    """Joins the parts of a sharded sweep (each written by ``sweep(..., shard=..., out=...)``)
    into ``out``, as ``proptrade merge``; returns the path of the merged sweep.csv."""
    return Path(_native.merge(os.fspath(out), [os.fspath(p) for p in parts]))
