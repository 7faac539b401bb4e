//! `proptrade._native`: the engine's commands (`proptrade::api`) for the Python package.
//!
//! Thin by design: each function takes a request as the JSON text of the Python call's
//! keyword arguments, runs the library with the GIL released, and hands back the JSON
//! that the command line prints (`--format json`) and the tables as Parquet bytes, which
//! the package reads into polars DataFrames. Errors become `proptrade.InputError` (bad
//! input) or `proptrade.Error` (anything else), with the library's messages.

use proptrade::api::{self, HasUnknown, Source};
use proptrade::report::table::{Frame, parquet_bytes};
use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;
use pyo3::types::PyBytes;
use serde::de::DeserializeOwned;
use std::path::{Path, PathBuf};

create_exception!(
    _native,
    Error,
    PyException,
    "An error of proptrade: an infeasible target, a case the model cannot fly, a file that cannot be written."
);

/// The exception classes under `Error`, one per kind of error (`proptrade::ErrorKind`),
/// defined in Python at the module's start so that `InputError` is also a `ValueError`.
static KINDS: pyo3::sync::PyOnceLock<[Py<pyo3::types::PyType>; 3]> = pyo3::sync::PyOnceLock::new();

/// The Python source of the kinds' classes (`Error` given).
const KIND_CLASSES: &std::ffi::CStr = c"
class InputError(Error, ValueError):
    'Bad input: a missing or malformed field, a value out of range; the message names the field (as the keyword it is given by).'

class InfeasibleError(Error):
    'A well-formed case the model or the aircraft cannot fly: a supersonic section, a target no blade reaches, more power than the engine gives.'

class ConvergenceError(Error):
    'An iteration that did not settle (a displaced wake), refused rather than reported.'
";

/// Defines the kinds' classes (once) and returns them: input, infeasible, convergence.
fn kinds(py: Python<'_>) -> PyResult<&[Py<pyo3::types::PyType>; 3]> {
    KINDS.get_or_try_init(py, || {
        let ns = pyo3::types::PyDict::new(py);
        ns.set_item("Error", py.get_type::<Error>())?;
        ns.set_item("__name__", "proptrade._native")?;
        py.run(KIND_CLASSES, Some(&ns), Some(&ns))?;
        let class = |name: &str| -> PyResult<Py<pyo3::types::PyType>> {
            Ok(ns
                .get_item(name)?
                .ok_or_else(|| PyException::new_err(format!("{name} not defined")))?
                .cast_into::<pyo3::types::PyType>()?
                .unbind())
        };
        Ok([
            class("InputError")?,
            class("InfeasibleError")?,
            class("ConvergenceError")?,
        ])
    })
}

/// The library's messages name a request's options as the command line spells them; in
/// Python, as the keywords: `--some-flag` becomes `some_flag` (the field of an input
/// error, `rpm: -5 must be positive`, and an option a hint names, `(wake light)`).
fn as_keywords(message: &str) -> String {
    let mut out = String::with_capacity(message.len());
    let mut rest = message;
    while let Some(at) = rest.find("--") {
        let (before, flag) = rest.split_at(at);
        out.push_str(before);
        let name_len = flag[2..]
            .find(|c: char| !(c.is_ascii_alphanumeric() || c == '-'))
            .unwrap_or(flag.len() - 2);
        let name = &flag[2..2 + name_len];
        if name.is_empty() || !name.starts_with(|c: char| c.is_ascii_lowercase()) {
            out.push_str("--");
            rest = &flag[2..];
            continue;
        }
        out.push_str(&name.replace('-', "_"));
        rest = &flag[2 + name_len..];
    }
    out.push_str(rest);
    out
}

/// A library error as a Python exception of its kind, its message in Python's terms.
fn raise(e: proptrade::Error) -> PyErr {
    use proptrade::ErrorKind;
    let message = as_keywords(&e.to_string());
    let kind = e.kind();
    Python::attach(|py| {
        let Ok([input, infeasible, convergence]) = kinds(py) else {
            return Error::new_err(message);
        };
        let class = match kind {
            ErrorKind::BadInput => input,
            ErrorKind::Infeasible => infeasible,
            ErrorKind::NotConverged => convergence,
            ErrorKind::Io | ErrorKind::Internal => return Error::new_err(message),
        };
        PyErr::from_type(class.bind(py).clone(), message)
    })
}

fn input(e: proptrade::InputError) -> PyErr {
    raise(e.into())
}

/// Where an input comes from: `("file", path, "", "")`, `("table", json, base, name)` or
/// `("toml", text, base, name)`.
type SourceArg = (String, String, String, String);

fn source(arg: &SourceArg) -> PyResult<Source> {
    let (kind, text, base, name) = arg;
    match kind.as_str() {
        "file" => Ok(Source::File(PathBuf::from(text))),
        "table" => Source::from_json(text, Path::new(base), name).map_err(input),
        "toml" => Source::from_toml_text(text, Path::new(base), name).map_err(input),
        other => Err(Error::new_err(format!("unknown source kind '{other}'"))),
    }
}

fn request<T: DeserializeOwned + HasUnknown>(command: &str, json: &str) -> PyResult<T> {
    api::from_json(command, json).map_err(input)
}

fn json(value: &impl serde::Serialize) -> PyResult<String> {
    serde_json::to_string(value).map_err(|e| Error::new_err(format!("JSON: {e}")))
}

fn bytes<'py>(py: Python<'py>, frame: &Frame) -> PyResult<Bound<'py, PyBytes>> {
    let data = parquet_bytes(frame).map_err(|e| raise(e.into()))?;
    Ok(PyBytes::new(py, &data))
}

/// Runs `work` with the GIL released, so that Python threads run meanwhile (and the
/// engine's own threads need no lock).
fn detached<T: Send>(
    py: Python<'_>,
    work: impl FnOnce() -> proptrade::Result<T> + Send,
) -> PyResult<T> {
    // A panic of the engine is an internal fault, raised as `proptrade.Error` (never
    // pyo3's `PanicException`, which `except proptrade.Error` would not catch).
    match py.detach(|| proptrade::sweep::guarded(work)) {
        Ok(result) => result.map_err(raise),
        Err(message) => Err(Error::new_err(format!(
            "proptrade failed (an internal fault; please report it): {message}"
        ))),
    }
}

/// The propeller's name, blade count, diameter [m] and hub ratio, as JSON.
#[pyfunction]
fn propeller_info(py: Python<'_>, src: SourceArg) -> PyResult<String> {
    let src = source(&src)?;
    let p = detached(py, || Ok(src.propeller()?))?;
    json(&serde_json::json!({
        "name": p.name,
        "blades": p.blades,
        "diameter_m": p.diameter,
        "hub_ratio": p.hub_ratio,
    }))
}

/// The propeller file's text (TOML), as `proptrade` writes blades.
#[pyfunction]
fn propeller_toml(py: Python<'_>, src: SourceArg) -> PyResult<String> {
    let src = source(&src)?;
    detached(py, || Ok(src.propeller()?.to_toml()))
}

/// `analyze`: (JSON, station table).
#[pyfunction]
fn analyze<'py>(
    py: Python<'py>,
    src: SourceArg,
    kwargs: &str,
) -> PyResult<(String, Bound<'py, PyBytes>)> {
    let src = source(&src)?;
    let req: api::AnalyzeRequest = request("analyze", kwargs)?;
    let out = detached(py, || api::analyze(&src.propeller()?, &req))?;
    let frame = proptrade::report::station_frame(&out.performance).map_err(|e| raise(e.into()))?;
    Ok((json(&out)?, bytes(py, &frame)?))
}

/// `optimize`: (JSON, station table, the optimum blade's propeller file).
#[pyfunction]
fn optimize<'py>(
    py: Python<'py>,
    src: SourceArg,
    kwargs: &str,
) -> PyResult<(String, Bound<'py, PyBytes>, String)> {
    let src = source(&src)?;
    let req: api::OptimizeRequest = request("optimize", kwargs)?;
    let out = detached(py, || api::optimize(&src.propeller()?, &req))?;
    let frame = proptrade::report::station_frame(&out.performance).map_err(|e| raise(e.into()))?;
    Ok((json(&out)?, bytes(py, &frame)?, out.blade.to_toml()))
}

/// `design`: (JSON, station table, the designed blade's propeller file, its plot as SVG).
#[pyfunction]
fn design<'py>(
    py: Python<'py>,
    src: SourceArg,
    kwargs: &str,
) -> PyResult<(String, Bound<'py, PyBytes>, String, String)> {
    let src = source(&src)?;
    let req: api::DesignRequest = request("design", kwargs)?;
    let out = detached(py, || api::design(&src.propeller()?, &req))?;
    let frame = proptrade::report::design_frame(&out.stations).map_err(|e| raise(e.into()))?;
    let svg = proptrade::report::design_plot(&out.blade.name, &out.stations)
        .map_err(|e| raise(e.into()))?;
    Ok((json(&out)?, bytes(py, &frame)?, out.blade.to_toml(), svg))
}

/// A command with a table that may also write its files: (JSON, table, the folder written
/// when `out` is given; checked before the work starts).
fn with_files<'py, R: serde::Serialize + Send>(
    py: Python<'py>,
    out: Option<PathBuf>,
    run: impl FnOnce() -> proptrade::Result<R> + Send,
    frame: fn(&R) -> proptrade::Result<Frame>,
    write: fn(&R, &Path) -> proptrade::Result<PathBuf>,
) -> PyResult<(String, Bound<'py, PyBytes>, Option<PathBuf>)> {
    let (result, table, written) = detached(py, || {
        if let Some(dir) = &out {
            proptrade::report::output::check(dir)?;
        }
        let result = run()?;
        let written = out.as_deref().map(|dir| write(&result, dir)).transpose()?;
        let table = frame(&result)?;
        Ok((result, table, written))
    })?;
    Ok((json(&result)?, bytes(py, &table)?, written))
}

/// `map`: (JSON, table, the folder written when `out` is given).
#[pyfunction]
#[pyo3(signature = (src, kwargs, out=None))]
fn map<'py>(
    py: Python<'py>,
    src: SourceArg,
    kwargs: &str,
    out: Option<PathBuf>,
) -> PyResult<(String, Bound<'py, PyBytes>, Option<PathBuf>)> {
    let src = source(&src)?;
    let req: api::MapRequest = request("map", kwargs)?;
    with_files(
        py,
        out,
        || api::map(&src.propeller()?, &req),
        api::MapRun::frame,
        api::MapRun::write,
    )
}

/// `polar`: (JSON, table, the folder written when `out` is given).
#[pyfunction]
#[pyo3(signature = (src, kwargs, out=None))]
fn polar<'py>(
    py: Python<'py>,
    src: SourceArg,
    kwargs: &str,
    out: Option<PathBuf>,
) -> PyResult<(String, Bound<'py, PyBytes>, Option<PathBuf>)> {
    let src = source(&src)?;
    let req: api::PolarRequest = request("polar", kwargs)?;
    with_files(
        py,
        out,
        || api::polar(&src.propeller()?, &req),
        api::PolarRun::frame,
        api::PolarRun::write,
    )
}

/// A propeller or blade file written whole or not at all (`api::write_new_file`):
/// refused where `path` is a folder, or exists and not `force`.
#[pyfunction]
fn write_new_file(py: Python<'_>, path: PathBuf, text: String, force: bool) -> PyResult<PathBuf> {
    detached(py, || api::write_new_file(&path, &text, force, "--path"))
}

/// Refuses a file `write_new_file` would refuse, before any work (`api::check_new_file`).
#[pyfunction]
fn check_new_file(py: Python<'_>, path: PathBuf, force: bool) -> PyResult<()> {
    detached(py, || api::check_new_file(&path, force, "--write-blade"))
}

/// `paper`: (the summary, the path of the report's paper.md).
#[pyfunction]
fn paper(py: Python<'_>, src: SourceArg, kwargs: &str) -> PyResult<(String, PathBuf)> {
    let src = source(&src)?;
    let req: api::PaperRequest = request("paper", kwargs)?;
    let run = detached(py, || api::paper(&src.propeller()?, &req))?;
    Ok((run.summary, run.report))
}

/// `goldstein`: (JSON, table).
#[pyfunction]
fn goldstein<'py>(py: Python<'py>, kwargs: &str) -> PyResult<(String, Bound<'py, PyBytes>)> {
    let req: api::GoldsteinRequest = request("goldstein", kwargs)?;
    let (run, frame) = detached(py, || {
        let run = api::goldstein(&req)?;
        let frame = run.frame()?;
        Ok((run, frame))
    })?;
    Ok((json(&run)?, bytes(py, &frame)?))
}

/// A mission study, kept so that its tables and files come from the one run.
#[pyclass(frozen, module = "proptrade._native")]
struct Study {
    run: api::MissionRun,
}

#[pymethods]
impl Study {
    /// The study as `mission --format json` prints it.
    fn json(&self) -> PyResult<String> {
        json(&self.run.json())
    }

    /// Every table: `[(name, parquet bytes)]`, as `mission --out` writes `name.csv`.
    fn tables<'py>(&self, py: Python<'py>) -> PyResult<Vec<(String, Bound<'py, PyBytes>)>> {
        self.run
            .tables
            .named()
            .into_iter()
            .map(|(stem, _, df)| Ok((stem.to_string(), bytes(py, df)?)))
            .collect()
    }

    /// The readable summary, in `units` (si, us or both; default: the mission file's).
    #[pyo3(signature = (units=None))]
    fn text(&self, py: Python<'_>, units: Option<&str>) -> PyResult<String> {
        let units = self.units(units)?;
        detached(py, || self.run.text(units))
    }

    /// Writes the tables, plots and report.md into `out`, as `mission --out` does.
    #[pyo3(signature = (out, units=None))]
    fn write(&self, py: Python<'_>, out: PathBuf, units: Option<&str>) -> PyResult<PathBuf> {
        let units = self.units(units)?;
        detached(py, || {
            proptrade::report::output::check(&out)?;
            self.run.write(&out, units)
        })
    }
}

impl Study {
    fn units(&self, name: Option<&str>) -> PyResult<proptrade::units::UnitSystem> {
        match name {
            None => Ok(self.run.units),
            Some(text) => text
                .parse()
                .map_err(|m: String| input(proptrade::InputError::field("units", m))),
        }
    }
}

/// `mission`: the study.
#[pyfunction]
fn mission(py: Python<'_>, src: SourceArg, kwargs: &str) -> PyResult<Study> {
    let src = source(&src)?;
    let req: api::MissionRequest = request("mission", kwargs)?;
    let run = detached(py, || api::mission(&src, &req))?;
    Ok(Study { run })
}

/// `sweep`: (JSON records, table, the folder written when `out` is given); with
/// `progress`, a progress bar on stderr.
#[pyfunction]
#[pyo3(signature = (src, kwargs, out=None, progress=false))]
fn sweep<'py>(
    py: Python<'py>,
    src: SourceArg,
    kwargs: &str,
    out: Option<PathBuf>,
    progress: bool,
) -> PyResult<(String, Bound<'py, PyBytes>, Option<PathBuf>)> {
    let src = source(&src)?;
    let req: api::SweepRequest = request("sweep", kwargs)?;
    with_files(
        py,
        out,
        || api::sweep(&src, &req, progress),
        api::SweepRun::frame,
        api::SweepRun::write,
    )
}

/// `merge`: the parts of a sharded sweep joined into `out`; the path of its sweep.csv.
#[pyfunction]
fn merge(py: Python<'_>, out: PathBuf, parts: Vec<PathBuf>) -> PyResult<PathBuf> {
    detached(py, || api::merge(&parts, &out))
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("Error", m.py().get_type::<Error>())?;
    let [input, infeasible, convergence] = kinds(m.py())?;
    m.add("InputError", input.bind(m.py()))?;
    m.add("InfeasibleError", infeasible.bind(m.py()))?;
    m.add("ConvergenceError", convergence.bind(m.py()))?;
    m.add_class::<Study>()?;
    for f in [
        wrap_pyfunction!(propeller_info, m)?,
        wrap_pyfunction!(propeller_toml, m)?,
        wrap_pyfunction!(analyze, m)?,
        wrap_pyfunction!(optimize, m)?,
        wrap_pyfunction!(design, m)?,
        wrap_pyfunction!(map, m)?,
        wrap_pyfunction!(polar, m)?,
        wrap_pyfunction!(goldstein, m)?,
        wrap_pyfunction!(paper, m)?,
        wrap_pyfunction!(write_new_file, m)?,
        wrap_pyfunction!(check_new_file, m)?,
        wrap_pyfunction!(mission, m)?,
        wrap_pyfunction!(sweep, m)?,
        wrap_pyfunction!(merge, m)?,
    ] {
        m.add_function(f)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::as_keywords;

    #[test]
    fn flags_become_keywords() {
        assert_eq!(
            as_keywords("--rpm: -5 must be positive"),
            "rpm: -5 must be positive"
        );
        assert_eq!(
            as_keywords("try wake = \"light\" (--wake light)"),
            "try wake = \"light\" (wake light)"
        );
        assert_eq!(
            as_keywords("ask for (--power, --power-coefficient)"),
            "ask for (power, power_coefficient)"
        );
        assert_eq!(
            as_keywords("add --force to replace it"),
            "add force to replace it"
        );
        assert_eq!(
            as_keywords("a range -- not a flag"),
            "a range -- not a flag"
        );
    }
}
