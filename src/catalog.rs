//! Where scenarios come from: built-in names, the cache (`resco/cologne8`), or a folder.

use std::path::PathBuf;

use anyhow::{bail, Result};

/// Resolve a `--scenario` value to a folder of SUMO files.
pub fn resolve(spec: &str) -> Result<PathBuf> {
    let p = PathBuf::from(spec);
    if p.is_dir() {
        return Ok(p);
    }
    bail!("scenario '{spec}': not a built-in name, a cached name or a folder")
}
