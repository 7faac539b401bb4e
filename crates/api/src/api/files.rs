//! The policy of a file a command writes beside its output (a blade file): written once
//! here for every front end.

use crate::Result;
use crate::input::InputError;
use crate::report;
use std::path::{Path, PathBuf};

/// Refuses, before any work, a file to be written at `path` where `path` is a folder, or
/// an existing file and not `force`; `field` names the option (`--write-blade` on the
/// command line, rendered in each front end's terms).
pub fn check_new_file(path: &Path, force: bool, field: &str) -> Result<()> {
    if path.is_dir() {
        return Err(InputError::field(
            field,
            format!(
                "{} is a folder; give a file name such as blade.toml",
                path.display()
            ),
        )
        .into());
    }
    if path.exists() && !force {
        return Err(InputError::field(
            field,
            format!("{} exists; add --force to replace it", path.display()),
        )
        .into());
    }
    Ok(())
}

/// Writes `text` to `path` whole or not at all, as [`check_new_file`] allows.
pub fn write_new_file(path: &Path, text: &str, force: bool, field: &str) -> Result<PathBuf> {
    check_new_file(path, force, field)?;
    report::write_atomic(path, text)?;
    Ok(path.to_path_buf())
}
