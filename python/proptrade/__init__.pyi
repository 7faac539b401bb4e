"""Typed signatures of the proptrade package (see its docstrings for units and meaning).

Quantities: unit strings ("300 kt", "850 hp", "15000 ft", "26 deg") or SI numbers (m, m/s,
W, N, rad). Options: their words (tip_loss: goldstein | prandtl | none; compressibility:
kaplan | prandtl-glauert | none; wake: displaced | light).
"""

import os
from pathlib import Path
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import polars as pl

from ._native import Error as Error
from ._native import InputError as InputError
from ._native import InfeasibleError as InfeasibleError
from ._native import ConvergenceError as ConvergenceError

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
PathLike = Union[str, os.PathLike[str]]

class Result:
    data: Dict[str, Any]
    table: pl.DataFrame
    def __init__(self, data: Dict[str, Any], table: pl.DataFrame) -> None: ...
    @property
    def warnings(self) -> List[str]: ...
    def __getattr__(self, name: str) -> Any: ...

class Analysis(Result):
    ct: float
    cp: float
    cq: float
    efficiency: Optional[float]
    thrust_n: float
    power_w: float
    power_hp: float
    beta75_deg: float
    advance_ratio: float
    wake_advance_ratio: float
    @property
    def stations(self) -> pl.DataFrame: ...

class Optimum(Analysis):
    mode: str
    # None where the file's own blade, more efficient than the optimum family's best, is
    # the answer (see its warnings).
    multiplier: Optional[float]
    beta_hub_deg: float
    beta_tip_deg: float
    total_twist_deg: float
    blade_toml: str
    propeller: Propeller
    def __init__(self, data: Dict[str, Any], table: pl.DataFrame, blade_toml: str) -> None: ...
    def write(self, path: PathLike, force: bool = ...) -> Path: ...

class Design(Result):
    blade_toml: str
    svg: str
    propeller: Propeller
    def __init__(
        self, data: Dict[str, Any], table: pl.DataFrame, blade_toml: str, svg: str
    ) -> None: ...
    @property
    def stations(self) -> pl.DataFrame: ...
    def write(self, path: PathLike, force: bool = ...) -> Path: ...
    def write_plot(self, path: PathLike, force: bool = ...) -> Path: ...

class Propeller:
    # Built by from_toml / from_dict (the source is the native module's).
    def __init__(self, source: Tuple[str, str, str, str]) -> None: ...
    @classmethod
    def from_toml(cls, path: PathLike) -> Propeller: ...
    @classmethod
    def from_dict(cls, table: Mapping[str, Any], base: PathLike = ..., name: str = ...) -> Propeller: ...
    @classmethod
    def from_toml_text(cls, text: str, base: PathLike = ..., name: str = ...) -> Propeller: ...
    @property
    def name(self) -> str: ...
    @property
    def blades(self) -> int: ...
    @property
    def diameter(self) -> float: ...
    @property
    def hub_ratio(self) -> float: ...
    def to_toml(self) -> str: ...
    def write(self, path: PathLike, force: bool = ...) -> Path: ...
    def analyze(self, **kwargs: Any) -> Analysis: ...
    def optimize(self, **kwargs: Any) -> Optimum: ...
    def design(self, **kwargs: Any) -> Design: ...
    def map(self, **kwargs: Any) -> Result: ...
    def polar(self, **kwargs: Any) -> Result: ...

def analyze(
    propeller: Union[Propeller, PathLike],
    *,
    rpm: float,
    advance_ratio: Optional[float] = ...,
    speed: Optional[Quantity] = ...,
    altitude: Optional[Quantity] = ...,
    pitch: Optional[Quantity] = ...,
    power: Optional[Quantity] = ...,
    power_coefficient: Optional[float] = ...,
    thrust: Optional[Quantity] = ...,
    thrust_coefficient: Optional[float] = ...,
    tip_loss: Optional[str] = ...,
    compressibility: Optional[str] = ...,
    stations: Optional[int] = ...,
    wake: Optional[str] = ...,
) -> Analysis: ...
def optimize(
    propeller: Union[Propeller, PathLike],
    *,
    rpm: float,
    advance_ratio: Optional[float] = ...,
    speed: Optional[Quantity] = ...,
    altitude: Optional[Quantity] = ...,
    max_efficiency: bool = ...,
    power: Optional[Quantity] = ...,
    power_coefficient: Optional[float] = ...,
    thrust: Optional[Quantity] = ...,
    thrust_coefficient: Optional[float] = ...,
    multiplier: Optional[float] = ...,
    lock_multiplier: Optional[float] = ...,
    tip_loss: Optional[str] = ...,
    compressibility: Optional[str] = ...,
    stations: Optional[int] = ...,
    wake: Optional[str] = ...,
    write_blade: Optional[PathLike] = ...,
    force: bool = ...,
) -> Optimum: ...
def design(
    propeller: Union[Propeller, PathLike],
    *,
    rpm: float,
    design_cl: str,
    advance_ratio: Optional[float] = ...,
    speed: Optional[Quantity] = ...,
    altitude: Optional[Quantity] = ...,
    max_efficiency: bool = ...,
    power: Optional[Quantity] = ...,
    power_coefficient: Optional[float] = ...,
    thrust: Optional[Quantity] = ...,
    thrust_coefficient: Optional[float] = ...,
    multiplier: Optional[float] = ...,
    lock_multiplier: Optional[float] = ...,
    loading: Optional[str] = ...,
    tip_loss: Optional[str] = ...,
    compressibility: Optional[str] = ...,
    stations: Optional[int] = ...,
    wake: Optional[str] = ...,
    write_blade: Optional[PathLike] = ...,
    plot: Optional[PathLike] = ...,
    force: bool = ...,
) -> Design: ...
def map(
    propeller: Union[Propeller, PathLike],
    *,
    rpm: float,
    advance_ratio: Optional[str] = ...,
    speed: Optional[str] = ...,
    altitude: Optional[Quantity] = ...,
    pitch: Union[Quantity, Sequence[Quantity], None] = ...,
    pitch_range: Optional[str] = ...,
    tip_loss: Optional[str] = ...,
    compressibility: Optional[str] = ...,
    stations: Optional[int] = ...,
    wake: Optional[str] = ...,
    out: Optional[PathLike] = ...,
) -> Result: ...
def polar(
    propeller: Union[Propeller, PathLike],
    *,
    x: float = ...,
    rpm: Optional[float] = ...,
    advance_ratio: Optional[float] = ...,
    speed: Optional[Quantity] = ...,
    altitude: Optional[Quantity] = ...,
    reynolds: Optional[float] = ...,
    mach: Optional[float] = ...,
    compressibility: Optional[str] = ...,
    alpha: Optional[Sequence[float]] = ...,
    flap_chord: Optional[float] = ...,
    flap_deflection: Optional[Quantity] = ...,
    flap_effectiveness: Optional[float] = ...,
    flap_drag_factor: Optional[float] = ...,
    out: Optional[PathLike] = ...,
) -> Result: ...
def goldstein(
    blades: int,
    *,
    inv_pitch: Optional[float] = ...,
    wake_pitch: Optional[float] = ...,
    advance_ratio: Optional[float] = ...,
    x: Optional[Sequence[float]] = ...,
) -> Result: ...

class Study:
    summary: Dict[str, Any]
    tables: Dict[str, pl.DataFrame]
    # Built by proptrade.mission / Mission.run from the native study.
    def __init__(self, native: Any) -> None: ...
    designs: pl.DataFrame
    cross: pl.DataFrame
    twist: pl.DataFrame
    @property
    def verdict(self) -> Optional[Dict[str, Any]]: ...
    @property
    def warnings(self) -> List[str]: ...
    def text(self, units: Optional[str] = ...) -> str: ...
    def write(self, out: PathLike, units: Optional[str] = ...) -> Path: ...
    def __getattr__(self, name: str) -> pl.DataFrame: ...

class Mission:
    # Built by from_toml / from_dict (the source is the native module's).
    def __init__(self, source: Tuple[str, str, str, str]) -> None: ...
    @classmethod
    def from_toml(cls, path: PathLike) -> Mission: ...
    @classmethod
    def from_dict(cls, table: Mapping[str, Any], base: PathLike = ..., name: str = ...) -> Mission: ...
    def run(
        self,
        *,
        authority: Optional[Sequence[float]] = ...,
        tip_loss: Optional[str] = ...,
        compressibility: Optional[str] = ...,
        stations: Optional[int] = ...,
        wake: Optional[str] = ...,
        maps: bool = ...,
    ) -> Study: ...
    def sweep(self, vary: Mapping[str, str], **kwargs: Any) -> pl.DataFrame: ...

def mission(
    mission: Union[Mission, PathLike],
    *,
    authority: Optional[Sequence[float]] = ...,
    tip_loss: Optional[str] = ...,
    compressibility: Optional[str] = ...,
    stations: Optional[int] = ...,
    wake: Optional[str] = ...,
    out: Optional[PathLike] = ...,
    units: Optional[str] = ...,
) -> Study: ...
def sweep(
    mission: Union[Mission, PathLike],
    vary: Mapping[str, str],
    *,
    threads: Optional[int] = ...,
    shard: Optional[str] = ...,
    out: Optional[PathLike] = ...,
    progress: bool = ...,
    tip_loss: Optional[str] = ...,
    compressibility: Optional[str] = ...,
    stations: Optional[int] = ...,
    wake: Optional[str] = ...,
) -> pl.DataFrame: ...
def paper(
    propeller: Union[Propeller, PathLike],
    *,
    data: Optional[PathLike] = ...,
    out: PathLike = ...,
    tip_loss: Optional[str] = ...,
    compressibility: Optional[str] = ...,
    stations: Optional[int] = ...,
    wake: Optional[str] = ...,
) -> Path: ...
def merge(out: PathLike, parts: Sequence[PathLike]) -> Path: ...
