//! An output directory that appears complete or not at all: files are written into a
//! temporary directory beside the destination, which is renamed into place at the end.

use polars::prelude::DataFrame;
use std::path::{Path, PathBuf};

/// A directory being written.
pub struct OutputDir {
    destination: PathBuf,
    staging: tempfile::TempDir,
}

fn failed(context: &Path, e: impl ToString) -> crate::Error {
    crate::Error::output(format!("writing {}", context.display()), e)
}

impl OutputDir {
    /// Starts writing the directory `destination` (created with its parents if needed).
    pub fn create(destination: &Path) -> crate::Result<Self> {
        let parent = match destination.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        std::fs::create_dir_all(&parent).map_err(|e| failed(&parent, e))?;
        let name = destination
            .file_name()
            .map(|n| n.to_string_lossy().to_string())
            .unwrap_or_else(|| "out".into());
        let staging = tempfile::Builder::new()
            .prefix(&format!(".{name}.partial-"))
            .tempdir_in(&parent)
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
    pub fn write(&self, name: &str, contents: &str) -> crate::Result<()> {
        let path = self.staging.path().join(name);
        std::fs::write(&path, contents).map_err(|e| failed(&self.destination.join(name), e))
    }

    /// Writes a table as `stem.csv`, `stem.parquet` and `stem.md`.
    pub fn write_table(&self, stem: &str, title: &str, df: &DataFrame) -> crate::Result<()> {
        self.write(&format!("{stem}.csv"), &super::table::to_csv(df)?)?;
        self.write(
            &format!("{stem}.md"),
            &format!("# {title}\n\n{}", super::table::to_markdown(df)),
        )?;
        super::table::write_parquet(df, &self.staging.path().join(format!("{stem}.parquet")))
    }

    /// Moves the finished directory into place, replacing an older one.
    pub fn commit(self) -> crate::Result<PathBuf> {
        let dest = self.destination.clone();
        let staged = self.staging.keep();
        if dest.exists() {
            let old = staged.with_file_name(format!(
                ".{}.old-{}",
                dest.file_name()
                    .map(|n| n.to_string_lossy().to_string())
                    .unwrap_or_default(),
                std::process::id()
            ));
            std::fs::rename(&dest, &old).map_err(|e| failed(&dest, e))?;
            std::fs::rename(&staged, &dest).map_err(|e| failed(&dest, e))?;
            std::fs::remove_dir_all(&old).map_err(|e| failed(&old, e))?;
        } else {
            std::fs::rename(&staged, &dest).map_err(|e| failed(&dest, e))?;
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
    }
}
