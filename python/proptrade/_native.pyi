"""The native module (Rust, PyO3) under the proptrade package. Use the package's API;
these are its building blocks: each takes a request as JSON and returns the command
line's JSON and its tables as Parquet bytes."""

from typing import List, Optional, Tuple, final

__all__ = [
    "Error",
    "InputError",
    "InfeasibleError",
    "ConvergenceError",
    "Study",
    "propeller_info",
    "propeller_toml",
    "analyze",
    "optimize",
    "design",
    "map",
    "polar",
    "goldstein",
    "paper",
    "write_new_file",
    "check_new_file",
    "mission",
    "sweep",
    "merge",
]

# ("file", path, "", ""), ("table", json, base, name) or ("toml", text, base, name)
_Source = Tuple[str, str, str, str]

class Error(Exception):
    """An error of proptrade: an infeasible target, a case the model cannot fly, a file
    that cannot be written."""

class InputError(Error, ValueError):
    """Bad input: a missing or malformed field, a value out of range; the message names
    the field (as the keyword it is given by)."""

class InfeasibleError(Error):
    """A well-formed case the model or the aircraft cannot fly."""

class ConvergenceError(Error):
    """An iteration that did not settle (a displaced wake), refused rather than reported."""

@final
class Study:
    def json(self) -> str: ...
    def tables(self) -> List[Tuple[str, bytes]]: ...
    def text(self, units: Optional[str] = None) -> str: ...
    def write(self, out: str, units: Optional[str] = None) -> str: ...

def propeller_info(src: _Source) -> str: ...
def propeller_toml(src: _Source) -> str: ...
def analyze(src: _Source, kwargs: str) -> Tuple[str, bytes]: ...
def optimize(src: _Source, kwargs: str) -> Tuple[str, bytes, str]: ...
def design(src: _Source, kwargs: str) -> Tuple[str, bytes, str, str]: ...
def map(src: _Source, kwargs: str, out: Optional[str] = None) -> Tuple[str, bytes, Optional[str]]: ...
def polar(src: _Source, kwargs: str, out: Optional[str] = None) -> Tuple[str, bytes, Optional[str]]: ...
def goldstein(kwargs: str) -> Tuple[str, bytes]: ...
def mission(src: _Source, kwargs: str) -> Study: ...
def sweep(
    src: _Source, kwargs: str, out: Optional[str] = None, progress: bool = False
) -> Tuple[str, bytes, Optional[str]]: ...
def merge(out: str, parts: List[str]) -> str: ...
def paper(src: _Source, kwargs: str) -> Tuple[str, str]: ...
def write_new_file(path: str, text: str, force: bool) -> str: ...
def check_new_file(path: str, force: bool) -> None: ...
