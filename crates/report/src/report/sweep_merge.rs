//! `proptrade merge`: joins the parts of a sharded sweep (each written by `sweep --shard
//! I/N --out PART`) into the full sweep, with the same files an unsharded run writes.

use super::output::OutputDir;
use super::sweep::write_tables;
use super::{ReportError, ReportResult};
use crate::input::InputError;
use crate::sweep::PartManifest;
use polars::prelude::*;
use polars_io::SerReader;
use polars_io::prelude::ParquetReader;
use std::path::{Path, PathBuf};

fn refused(field: &str, message: String) -> ReportError {
    ReportError::Refused(InputError::field(field, message))
}

/// Reads one part: its manifest and its table.
fn read_part(dir: &Path) -> ReportResult<(PartManifest, DataFrame)> {
    let shown = dir.display();
    let text = std::fs::read_to_string(dir.join("part.json")).map_err(|e| {
        refused(
            "merge",
            format!("{shown} is not a part of a sharded sweep (part.json: {e})"),
        )
    })?;
    let manifest: PartManifest = serde_json::from_str(&text)
        .map_err(|e| refused("merge", format!("{shown}/part.json cannot be read: {e}")))?;
    let file = std::fs::File::open(dir.join("sweep.parquet"))
        .map_err(|e| refused("merge", format!("{shown}/sweep.parquet: {e}")))?;
    let df = ParquetReader::new(file).finish().map_err(|e| {
        refused(
            "merge",
            format!("{shown}/sweep.parquet cannot be read: {e}"),
        )
    })?;
    Ok((manifest, df))
}

/// Checks that the parts belong to one sweep and cover its grid exactly once.
fn check(parts: &[(PathBuf, PartManifest)]) -> ReportResult<()> {
    let (first_dir, first) = &parts[0];
    for (dir, m) in &parts[1..] {
        let differs = if m.mission_checksum != first.mission_checksum {
            Some("mission (its checksum differs: another mission file or model options)")
        } else if m.varies != first.varies || m.axes != first.axes {
            Some("grid (other --vary arguments)")
        } else if m.shard.1 != first.shard.1 || m.grid_size != first.grid_size {
            Some("number of shards")
        } else {
            None
        };
        if let Some(what) = differs {
            return Err(refused(
                "merge",
                format!(
                    "{} and {} are parts of different sweeps: another {what}",
                    first_dir.display(),
                    dir.display()
                ),
            ));
        }
    }
    let mut owner: Vec<Option<&Path>> = vec![None; first.grid_size];
    for (dir, m) in parts {
        for &p in &m.points {
            let slot = owner.get_mut(p).ok_or_else(|| {
                refused(
                    "merge",
                    format!("{} holds point {p}, outside the grid", dir.display()),
                )
            })?;
            if let Some(other) = slot {
                return Err(refused(
                    "merge",
                    format!(
                        "point {p} is in both {} and {} (the same shard twice?)",
                        other.display(),
                        dir.display()
                    ),
                ));
            }
            *slot = Some(dir);
        }
    }
    let missing: Vec<usize> = (0..first.grid_size)
        .filter(|&p| owner[p].is_none())
        .collect();
    if !missing.is_empty() {
        let n = first.shard.1;
        let mut shards: Vec<usize> = missing.iter().map(|p| p % n + 1).collect();
        shards.dedup();
        shards.sort_unstable();
        shards.dedup();
        let list: Vec<String> = shards.iter().map(|i| format!("{i}/{n}")).collect();
        return Err(refused(
            "merge",
            format!(
                "{} of {} points are missing: the parts of shards {} are not given",
                missing.len(),
                first.grid_size,
                list.join(", ")
            ),
        ));
    }
    Ok(())
}

/// Merges the parts in `dirs` into `out`: `sweep.csv`, `sweep.parquet`, `sweep.md` and
/// `saving.svg`, the rows in grid order, as one unsharded run writes them.
pub fn merge(dirs: &[PathBuf], out: &Path) -> ReportResult<PathBuf> {
    if dirs.is_empty() {
        return Err(refused("merge", "give the part folders to join".into()));
    }
    // The output must not be one of the parts: writing it would replace a part being read.
    let same = |a: &Path, b: &Path| match (a.canonicalize(), b.canonicalize()) {
        (Ok(a), Ok(b)) => a == b,
        _ => a == b,
    };
    if let Some(d) = dirs.iter().find(|d| same(d, out)) {
        return Err(refused(
            "merge",
            format!(
                "the output {} is also one of the parts; give the merged sweep a folder of its own",
                d.display()
            ),
        ));
    }
    super::output::check(out)?;
    let mut manifests = Vec::new();
    let mut frames = Vec::new();
    for dir in dirs {
        let (m, df) = read_part(dir)?;
        manifests.push((dir.clone(), m));
        frames.push(df);
    }
    check(&manifests)?;
    let mut all = frames[0].clone();
    for df in &frames[1..] {
        all.vstack_mut(df)
            .map_err(|e| refused("merge", format!("the parts' tables differ: {e}")))?;
    }
    let all = all
        .sort(["point"], SortMultipleOptions::default())
        .map_err(|e| ReportError::output("sorting the merged sweep", e))?;
    let axes = &manifests[0].1.axes;
    let column = |name: &str| -> ReportResult<Vec<f64>> {
        let c = all
            .column(name)
            .and_then(|c| c.f64().cloned())
            .map_err(|e| refused("merge", format!("column {name}: {e}")))?;
        Ok(c.iter().map(|v| v.unwrap_or(f64::NAN)).collect())
    };
    let by_axis: Vec<Vec<f64>> = axes
        .iter()
        .map(|a| column(&a.label))
        .collect::<ReportResult<_>>()?;
    let coords: Vec<Vec<f64>> = (0..all.height())
        .map(|k| by_axis.iter().map(|c| c[k]).collect())
        .collect();
    let lost = column("lost_energy_saving_percent")?;
    let headline = match super::sweep::headline_of(&all) {
        Some(what @ super::sweep::SavingPlot::Fuel) => Some((what, column("fuel_saving_kg")?)),
        Some(what @ super::sweep::SavingPlot::ShaftEnergy) => {
            Some((what, column("shaft_energy_saving_percent")?))
        }
        _ => None,
    };
    let dir = OutputDir::create(out)?;
    write_tables(&dir, &all, axes, &coords, &lost, headline)?;
    dir.commit()
}
