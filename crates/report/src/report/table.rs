//! Tables as polars DataFrames, and their text forms: an aligned console table,
//! Markdown, CSV and Parquet. The only module that formats cells.

use polars::prelude::{AnyValue, Column, DataFrame, PolarsResult};
use polars_io::SerWriter;
use polars_io::csv::write::CsvWriter;
use polars_io::parquet::write::ParquetWriter;
use std::path::Path;

/// A column of floats.
pub fn float_column(name: &str, values: impl IntoIterator<Item = f64>) -> Column {
    Column::new(name.into(), values.into_iter().collect::<Vec<f64>>())
}

/// A column of strings.
/// A column of numbers that may be absent (written as empty/null, never NaN).
pub fn opt_column(name: &str, values: impl IntoIterator<Item = Option<f64>>) -> Column {
    Column::new(
        name.into(),
        values.into_iter().collect::<Vec<Option<f64>>>(),
    )
}

pub fn text_column<S: AsRef<str>>(name: &str, values: impl IntoIterator<Item = S>) -> Column {
    Column::new(
        name.into(),
        values
            .into_iter()
            .map(|s| s.as_ref().to_string())
            .collect::<Vec<String>>(),
    )
}

/// A frame from columns of equal length.
pub fn frame(columns: Vec<Column>) -> crate::report::ReportResult<DataFrame> {
    DataFrame::new_infer_height(columns)
        .map_err(|e| crate::report::ReportError::output("building a table", e))
}

/// A number for people: 6 significant digits, no exponent for everyday magnitudes.
pub fn format_number(v: f64) -> String {
    if v == 0.0 {
        return "0".to_string();
    }
    if !v.is_finite() {
        return v.to_string();
    }
    let magnitude = v.abs().log10().floor() as i32;
    if !(-4..=7).contains(&magnitude) {
        return format!("{v:.5e}");
    }
    let decimals = (5 - magnitude).clamp(0, 10) as usize;
    format!("{v:.decimals$}")
}

/// A number for labels: at most `significant` significant digits, trailing zeros dropped
/// (`25`, `0.25`, `1.5e-6`).
pub fn short_number(v: f64, significant: usize) -> String {
    if v == 0.0 || !v.is_finite() {
        return if v == 0.0 { "0".into() } else { v.to_string() };
    }
    let magnitude = v.abs().log10().floor() as i32;
    if !(-4..=7).contains(&magnitude) {
        let s = format!("{:.*e}", significant.saturating_sub(1), v);
        let (mantissa, exponent) = s.split_once('e').unwrap_or((&s, "0"));
        let mantissa = if mantissa.contains('.') {
            mantissa.trim_end_matches('0').trim_end_matches('.')
        } else {
            mantissa
        };
        return format!("{mantissa}e{exponent}");
    }
    let decimals = (significant as i32 - 1 - magnitude).clamp(0, 12) as usize;
    let s = format!("{v:.decimals$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

fn cell(v: AnyValue<'_>) -> String {
    match v {
        AnyValue::Float64(x) => format_number(x),
        AnyValue::Float32(x) => format_number(f64::from(x)),
        AnyValue::String(s) => s.to_string(),
        AnyValue::StringOwned(s) => s.to_string(),
        AnyValue::Null => String::new(),
        other => other.to_string(),
    }
}

fn cells(df: &DataFrame) -> (Vec<String>, Vec<Vec<String>>) {
    let header: Vec<String> = df
        .get_column_names()
        .iter()
        .map(|s| s.to_string())
        .collect();
    let rows = (0..df.height())
        .map(|i| {
            df.columns()
                .iter()
                .map(|c| c.get(i).map(cell).unwrap_or_default())
                .collect()
        })
        .collect();
    (header, rows)
}

/// The rows of `df` as JSON objects (column name to value; nulls as `null`).
pub fn to_json_records(df: &DataFrame) -> serde_json::Value {
    let names = df.get_column_names();
    let rows = (0..df.height())
        .map(|i| {
            let mut row = serde_json::Map::new();
            for (name, c) in names.iter().zip(df.columns()) {
                let v = match c.get(i) {
                    Ok(AnyValue::Float64(x)) if x.is_finite() => serde_json::json!(x),
                    Ok(AnyValue::UInt64(x)) => serde_json::json!(x),
                    Ok(AnyValue::Int64(x)) => serde_json::json!(x),
                    Ok(AnyValue::String(s)) => serde_json::json!(s),
                    Ok(AnyValue::StringOwned(s)) => serde_json::json!(s.as_str()),
                    _ => serde_json::Value::Null,
                };
                row.insert(name.to_string(), v);
            }
            serde_json::Value::Object(row)
        })
        .collect();
    serde_json::Value::Array(rows)
}

/// An aligned plain-text table (numbers right-aligned).
pub fn to_text(df: &DataFrame) -> String {
    let (header, rows) = cells(df);
    let units = vec![String::new(); header.len()];
    text_table(&header, &units, &rows)
}

/// A table as the report layer holds it (what `to_text` and `to_csv` render), for the
/// command line to pass on without depending on polars.
pub type Frame = DataFrame;

/// A number in a column: `digits` significant digits of `largest` (the column's largest
/// magnitude) decide one number of decimals for the whole column.
pub fn column_decimals(largest: f64, digits: usize) -> usize {
    let magnitude = if largest > 0.0 && largest.is_finite() {
        largest.log10().floor() as i32
    } else {
        0
    };
    (digits as i32 - 1 - magnitude).clamp(0, 8) as usize
}

/// A text table for the terminal: a line of short column names, a line of their units
/// (left out when no column has one), then the rows; columns right-aligned.
pub fn text_table(header: &[String], units: &[String], rows: &[Vec<String>]) -> String {
    let widths: Vec<usize> = (0..header.len())
        .map(|j| {
            rows.iter()
                .map(|r| r[j].chars().count())
                .chain([header[j].chars().count(), units[j].chars().count()])
                .max()
                .unwrap_or(0)
        })
        .collect();
    let line = |r: &[String]| {
        r.iter()
            .zip(&widths)
            .map(|(c, w)| format!("{c:>w$}"))
            .collect::<Vec<_>>()
            .join("  ")
            .trim_end()
            .to_string()
    };
    let mut out = line(header) + "\n";
    if units.iter().any(|u| !u.is_empty()) {
        out.push_str(&(line(units) + "\n"));
    }
    for r in rows {
        out.push_str(&(line(r) + "\n"));
    }
    out
}

/// A terminal table built column by column, numbers with one precision per column.
#[derive(Debug, Clone, Default)]
pub struct TextTable {
    header: Vec<String>,
    units: Vec<String>,
    columns: Vec<Vec<String>>,
}

impl TextTable {
    /// A column of words.
    pub fn text<S: AsRef<str>>(mut self, name: &str, values: impl IntoIterator<Item = S>) -> Self {
        self.header.push(name.into());
        self.units.push(String::new());
        self.columns
            .push(values.into_iter().map(|v| v.as_ref().to_string()).collect());
        self
    }

    /// A column of numbers in `unit`, `digits` significant digits of its largest value
    /// (`None`: an empty cell).
    pub fn number(
        mut self,
        name: &str,
        unit: &str,
        values: impl IntoIterator<Item = Option<f64>>,
        digits: usize,
    ) -> Self {
        let values: Vec<Option<f64>> = values.into_iter().collect();
        let largest = values
            .iter()
            .flatten()
            .filter(|v| v.is_finite())
            .fold(0.0f64, |m, v| m.max(v.abs()));
        // A column of zeros or round-off only (below 1e-9) reads as plain zeros.
        let d = if largest < 1e-9 {
            0
        } else {
            column_decimals(largest, digits)
        };
        let half_step = 0.5 * 10f64.powi(-(d as i32));
        self.header.push(name.into());
        self.units.push(unit.into());
        self.columns.push(
            values
                .iter()
                .map(|v| match v {
                    // Values that print as zero print without a sign.
                    Some(x) if x.is_finite() && x.abs() < half_step => format!("{:.d$}", 0.0),
                    Some(x) if x.is_finite() => format!("{x:.d$}"),
                    _ => String::new(),
                })
                .collect(),
        );
        self
    }

    /// The table as Markdown, each unit in brackets after its column's name.
    pub fn markdown(&self) -> String {
        let header: Vec<String> = self
            .header
            .iter()
            .zip(&self.units)
            .map(|(h, u)| {
                if u.is_empty() {
                    h.clone()
                } else {
                    format!("{h} [{u}]")
                }
            })
            .collect();
        let mut out = format!("| {} |\n", header.join(" | "));
        out.push_str(&format!(
            "|{}\n",
            header.iter().map(|_| "---:|").collect::<String>()
        ));
        let n = self.columns.first().map_or(0, Vec::len);
        for i in 0..n {
            let row: Vec<&str> = self.columns.iter().map(|c| c[i].as_str()).collect();
            out.push_str(&format!("| {} |\n", row.join(" | ")));
        }
        out
    }

    /// The table as text.
    pub fn render(&self) -> String {
        let n = self.columns.first().map_or(0, Vec::len);
        let rows: Vec<Vec<String>> = (0..n)
            .map(|i| self.columns.iter().map(|c| c[i].clone()).collect())
            .collect();
        text_table(&self.header, &self.units, &rows)
    }
}

/// A GitHub-flavoured Markdown table.
pub fn to_markdown(df: &DataFrame) -> String {
    let (header, rows) = cells(df);
    let mut out = format!("| {} |\n", header.join(" | "));
    out.push_str(&format!(
        "|{}\n",
        header.iter().map(|_| "---:|").collect::<String>()
    ));
    for r in rows {
        out.push_str(&format!("| {} |\n", r.join(" | ")));
    }
    out
}

/// CSV with a header line, full precision.
pub fn to_csv(df: &DataFrame) -> crate::report::ReportResult<String> {
    let mut buf = Vec::new();
    let mut df = df.clone();
    CsvWriter::new(&mut buf)
        .finish(&mut df)
        .map_err(|e| crate::report::ReportError::output("writing CSV", e))?;
    String::from_utf8(buf).map_err(|e| crate::report::ReportError::output("writing CSV", e))
}

/// Writes `df` as Parquet to `path`.
///
/// The file's Arrow schema (the `ARROW:schema` metadata readers use to restore types) is
/// the oldest-compatible one: strings as plain UTF-8 (large_string), not polars' newer
/// string views, which older readers (pyarrow before 16, Spark, DuckDB before 1.1) reject.
/// The Parquet columns themselves are the same UTF-8 byte arrays either way.
///
/// The file is written in one piece from memory: polars' writer makes a system call for
/// every page header and column chunk it emits (about 1,700 for a 200-row table, 20,000
/// for the TBM mission's files, half of that command's time), and the tables here are
/// small.
pub fn write_parquet(df: &DataFrame, path: &Path) -> crate::report::ReportResult<()> {
    let context = || format!("writing {}", path.display());
    let bytes = encoded(df).map_err(|e| crate::report::ReportError::output(context(), e))?;
    std::fs::write(path, bytes).map_err(|e| crate::report::ReportError::output(context(), e))
}

/// `df` as the bytes of a Parquet file, written as [`write_parquet`] writes it (for the
/// Python package, whose DataFrames are read from them).
pub fn parquet_bytes(df: &DataFrame) -> crate::report::ReportResult<Vec<u8>> {
    encoded(df).map_err(|e| crate::report::ReportError::output("writing Parquet", e))
}

/// `df` encoded as a Parquet file in memory (see [`write_parquet`]).
fn encoded(df: &DataFrame) -> PolarsResult<Vec<u8>> {
    let mut bytes = Vec::new();
    parquet_to(df, &mut bytes)?;
    Ok(bytes)
}

fn parquet_to(df: &DataFrame, sink: impl std::io::Write) -> PolarsResult<()> {
    use polars::prelude::{CompatLevel, SchemaExt};
    use polars_io::parquet::write::KeyValueMetadata;
    let mut df = df.clone();
    let schema = df.schema().to_arrow(CompatLevel::oldest());
    let arrow_schema = polars_parquet::write::schema_to_metadata_key(&schema);
    ParquetWriter::new(sink)
        .with_key_value_metadata(Some(KeyValueMetadata::Static(vec![arrow_schema])))
        .finish(&mut df)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The Parquet files older readers take: the Arrow schema in the file says large_string
    /// (not string view) for text, integers stay integers, and the values read back.
    #[test]
    fn parquet_strings_are_plain_utf8() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("t.parquet");
        let df = frame(vec![
            text_column("name", ["a", "bb"]),
            float_column("x", [1.5, 2.5]),
            Column::new("n".into(), [1u64, 2]),
        ])
        .unwrap();
        write_parquet(&df, &path).unwrap();
        use polars::prelude::{CompatLevel, SchemaExt};
        let mut file = std::fs::File::open(&path).unwrap();
        let meta = polars_parquet::read::read_metadata(&mut file).unwrap();
        let stored = meta
            .key_value_metadata()
            .as_ref()
            .and_then(|kv| kv.iter().find(|k| k.key == "ARROW:schema"))
            .and_then(|k| k.value.clone())
            .unwrap();
        // The schema stored is the oldest-compatible one, whose text column is large_string.
        let oldest = df.schema().to_arrow(CompatLevel::oldest());
        let key = |s| {
            polars_parquet::write::schema_to_metadata_key(s)
                .value
                .unwrap()
        };
        assert_eq!(stored, key(&oldest));
        assert_ne!(stored, key(&df.schema().to_arrow(CompatLevel::newest())));
        let dtypes: Vec<String> = oldest
            .iter_values()
            .map(|f| format!("{:?}", f.dtype))
            .collect();
        assert_eq!(dtypes, ["LargeUtf8", "Float64", "UInt64"]);
        use polars_io::SerReader;
        let back = polars_io::prelude::ParquetReader::new(std::fs::File::open(&path).unwrap())
            .finish()
            .unwrap();
        assert!(back.equals(&df));
    }

    #[test]
    fn formats_tables() {
        let df = frame(vec![
            text_column("name", ["a", "bb"]),
            float_column("v", [1.5, 1234.5678]),
        ])
        .unwrap();
        let text = to_text(&df);
        assert!(text.contains("1.50000"));
        assert!(text.contains("1234.57"));
        let md = to_markdown(&df);
        assert!(md.starts_with("| name | v |"));
        let csv = to_csv(&df).unwrap();
        assert!(csv.starts_with("name,v\n"));
        assert!(csv.contains("bb,1234.5678"));
        assert_eq!(format_number(0.000_012_345), "1.23450e-5");
    }
}
