//! An output directory that appears complete or not at all: files are written into a
//! temporary directory beside the destination, which is renamed into place at the end.
//! An existing destination is replaced only if it is empty or was written by proptrade
//! (it holds the marker file [`MARKER`]); any other folder is left alone and the run fails
//! with an error, so that `--out` can never delete a user's folder.

use polars::prelude::DataFrame;
use std::path::{Path, PathBuf};

/// The file that marks a folder as proptrade's output.
pub const MARKER: &str = ".proptrade-output";

/// Whether `dir` may be replaced: empty, or marked as proptrade's output.
fn replaceable(dir: &Path) -> bool {
    dir.join(MARKER).is_file() || std::fs::read_dir(dir).is_ok_and(|mut d| d.next().is_none())
}

/// A directory being written.
pub struct OutputDir {
    destination: PathBuf,
    staging: tempfile::TempDir,
}

fn failed(context: &Path, e: impl ToString) -> crate::report::ReportError {
    crate::report::ReportError::output(format!("writing {}", context.display()), e)
}

/// Checks, before any work, that `destination` may be written: absent, empty, or
/// proptrade's own output.
pub fn check(destination: &Path) -> crate::report::ReportResult<()> {
    if destination.exists() && !(destination.is_dir() && replaceable(destination)) {
        return Err(crate::input::InputError::field(
            "--out",
            format!(
                "{} exists and was not written by proptrade; choose a new folder (proptrade replaces only its own output folders)",
                destination.display()
            ),
        )
        .into());
    }
    Ok(())
}

/// Cleans up after a run of the same destination that was killed: a replaced output
/// (`.NAME.old-PID`) is put back if the new one never arrived, or removed if it did; an
/// unfinished staging folder (`.NAME.partial-*`) older than `started` is removed.
fn recover(parent: &Path, name: &str, destination: &Path, started: std::time::SystemTime) {
    let Ok(entries) = std::fs::read_dir(parent) else {
        return;
    };
    for entry in entries.flatten() {
        let file = entry.file_name().to_string_lossy().to_string();
        let path = entry.path();
        let ours = path.join(MARKER).is_file();
        if file.starts_with(&format!(".{name}.old-")) && ours {
            if destination.exists() {
                let _ = std::fs::remove_dir_all(&path);
            } else {
                let _ = std::fs::rename(&path, destination);
            }
        } else if file.starts_with(&format!(".{name}.partial-"))
            && entry
                .metadata()
                .and_then(|m| m.modified())
                .is_ok_and(|t| t < started)
        {
            let _ = std::fs::remove_dir_all(&path);
        }
    }
}

impl OutputDir {
    /// Starts writing the directory `destination` (created with its parents if needed).
    pub fn create(destination: &Path) -> crate::report::ReportResult<Self> {
        let started = std::time::SystemTime::now();
        check(destination)?;
        let parent = match destination.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        std::fs::create_dir_all(&parent).map_err(|e| failed(&parent, e))?;
        let name = destination
            .file_name()
            .map(|n| n.to_string_lossy().to_string())
            .unwrap_or_else(|| "out".into());
        recover(&parent, &name, destination, started);
        check(destination)?;
        let staging = tempfile::Builder::new()
            .prefix(&format!(".{name}.partial-"))
            .tempdir_in(&parent)
            .map_err(|e| failed(destination, e))?;
        std::fs::write(
            staging.path().join(MARKER),
            "This folder was written by proptrade; a new run with the same --out replaces it.\n",
        )
        .map_err(|e| failed(destination, e))?;
        Ok(Self {
            destination: destination.to_path_buf(),
            staging,
        })
    }

    /// Where files go until [`commit`](Self::commit).
    pub fn staging(&self) -> &Path {
        self.staging.path()
    }

    /// Writes a text file `name` into the directory.
    pub fn write(&self, name: &str, contents: &str) -> crate::report::ReportResult<()> {
        let path = self.staging.path().join(name);
        if let Some(parent) = path.parent() {
            std::fs::create_dir_all(parent).map_err(|e| failed(&self.destination.join(name), e))?;
        }
        std::fs::write(&path, contents).map_err(|e| failed(&self.destination.join(name), e))
    }

    /// Writes a table as `stem.csv`, `stem.parquet` and `stem.md`.
    pub fn write_table(
        &self,
        stem: &str,
        title: &str,
        df: &DataFrame,
    ) -> crate::report::ReportResult<()> {
        self.write(&format!("{stem}.csv"), &super::table::to_csv(df)?)?;
        self.write(
            &format!("{stem}.md"),
            &format!("# {title}\n\n{}", super::table::to_markdown(df)),
        )?;
        super::table::write_parquet(df, &self.staging.path().join(format!("{stem}.parquet")))
    }

    /// Moves the finished directory into place, replacing an older one.
    pub fn commit(self) -> crate::report::ReportResult<PathBuf> {
        let dest = self.destination.clone();
        if dest.exists() {
            let old = dest.with_file_name(format!(
                ".{}.old-{}",
                dest.file_name()
                    .map(|n| n.to_string_lossy().to_string())
                    .unwrap_or_default(),
                std::process::id()
            ));
            std::fs::rename(&dest, &old).map_err(|e| failed(&dest, e))?;
            if let Err(e) = std::fs::rename(self.staging.path(), &dest) {
                // Put the old output back; the staging folder is removed on drop.
                let _ = std::fs::rename(&old, &dest);
                return Err(failed(&dest, e));
            }
            let _ = self.staging.keep();
            std::fs::remove_dir_all(&old).map_err(|e| failed(&old, e))?;
        } else {
            std::fs::rename(self.staging.path(), &dest).map_err(|e| failed(&dest, e))?;
            let _ = self.staging.keep();
        }
        Ok(dest)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn appears_only_when_committed() {
        let root = tempfile::tempdir().unwrap();
        let dest = root.path().join("out");
        let out = OutputDir::create(&dest).unwrap();
        out.write("a.txt", "one").unwrap();
        assert!(!dest.exists());
        out.commit().unwrap();
        assert_eq!(std::fs::read_to_string(dest.join("a.txt")).unwrap(), "one");
        // A second run replaces the first; an abandoned run leaves nothing behind.
        let out = OutputDir::create(&dest).unwrap();
        out.write("b.txt", "two").unwrap();
        out.commit().unwrap();
        assert!(!dest.join("a.txt").exists() && dest.join("b.txt").exists());
        let abandoned = OutputDir::create(&dest).unwrap();
        abandoned.write("c.txt", "three").unwrap();
        drop(abandoned);
        let leftovers: Vec<_> = std::fs::read_dir(root.path()).unwrap().collect();
        assert_eq!(leftovers.len(), 1);
        // A folder that proptrade did not write is never replaced.
        let precious = root.path().join("precious");
        std::fs::create_dir(&precious).unwrap();
        std::fs::write(precious.join("thesis.tex"), "years of work").unwrap();
        assert!(OutputDir::create(&precious).is_err());
        assert!(precious.join("thesis.tex").exists());
        // A file is not a folder to replace either; an empty folder is fine.
        std::fs::write(root.path().join("file"), "x").unwrap();
        assert!(OutputDir::create(&root.path().join("file")).is_err());
        let empty = root.path().join("empty");
        std::fs::create_dir(&empty).unwrap();
        OutputDir::create(&empty).unwrap().commit().unwrap();
        assert!(empty.join(MARKER).exists());
    }
}
