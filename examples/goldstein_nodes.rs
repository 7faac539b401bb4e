//! Writes the built-in nodes of Goldstein's table (`data/goldstein/nodes.bin`, see
//! `proptrade::aero::goldstein_table`): `cargo run --release --example goldstein_nodes -- FILE`.

use proptrade::aero::goldstein_table;
use std::io::Write;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args()
        .nth(1)
        .ok_or("usage: goldstein_nodes FILE (data/goldstein/nodes.bin)")?;
    let bytes = goldstein_table::built_in_nodes()?;
    // Written beside the target and renamed: never a partial file under the final name.
    let target = std::path::Path::new(&path);
    let dir = target.parent().filter(|d| !d.as_os_str().is_empty());
    let mut file = tempfile::NamedTempFile::new_in(dir.unwrap_or(std::path::Path::new(".")))?;
    file.write_all(&bytes)?;
    file.persist(target)?;
    eprintln!("wrote {} ({} bytes)", target.display(), bytes.len());
    Ok(())
}
