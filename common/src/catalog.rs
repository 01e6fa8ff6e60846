//! Where scenarios come from: a built-in name (`network-a`, `network-b`), a
//! cached name (`resco/cologne8`), or a folder.
//!
//! The built-in scenarios are compiled into the binary, so a `greenwave`
//! copied anywhere (a container, a worker machine) has them. Readers open
//! files, not embedded bytes, so a built-in is written out once into the
//! cache under a name that carries a hash of its content: a newer binary with
//! changed files extracts beside the old copy instead of reading stale ones.
//!
//! The cache (`$GREENWAVE_CACHE`, default the user's cache folder plus
//! `greenwave`) also holds what `greenwave scenario fetch` downloads, one
//! folder per scenario under a group (`resco/<name>`).

use std::fs;
use std::io::Write;
use std::path::{Component, Path, PathBuf};

use anyhow::{bail, Context, Result};
use include_dir::{include_dir, Dir};

static NETWORK_A: Dir<'static> = include_dir!("$CARGO_MANIFEST_DIR/../scenarios/network-a");
static NETWORK_B: Dir<'static> = include_dir!("$CARGO_MANIFEST_DIR/../scenarios/network-b");

/// The scenarios compiled into the binary, by name.
static BUILTINS: &[(&str, &Dir<'static>)] = &[("network-a", &NETWORK_A), ("network-b", &NETWORK_B)];

/// Cache folder of the built-in scenarios' extracted copies.
const BUILTIN_GROUP: &str = "builtin";

/// Environment variable that moves the cache (tests, containers, shared disks).
pub const CACHE_ENV: &str = "GREENWAVE_CACHE";

/// Whether `name` is a built-in scenario.
pub fn is_builtin(name: &str) -> bool {
    BUILTINS.iter().any(|(n, _)| *n == name)
}

/// The cache folder: `$GREENWAVE_CACHE`, else the platform's cache folder
/// plus `greenwave` (`~/.cache/greenwave` on Linux), else one under the
/// system's temporary folder.
pub fn cache_dir() -> PathBuf {
    match std::env::var_os(CACHE_ENV) {
        Some(v) if !v.is_empty() => PathBuf::from(v),
        _ => dirs::cache_dir()
            .unwrap_or_else(std::env::temp_dir)
            .join("greenwave"),
    }
}

/// Resolves a `--scenario` value to a folder of SUMO files: a built-in name
/// (extracted on first use), a cached name such as `resco/cologne8`, or a
/// folder path, in that order.
pub fn resolve(spec: &str) -> Result<PathBuf> {
    if let Some((name, dir)) = BUILTINS.iter().find(|(n, _)| *n == spec) {
        return extract_builtin(name, dir);
    }
    if let Some(path) = cached_path(spec) {
        if path.is_dir() {
            return Ok(path);
        }
    }
    let path = PathBuf::from(spec);
    if path.is_dir() {
        return Ok(path);
    }
    let known = list()
        .into_iter()
        .map(|(name, _)| name)
        .collect::<Vec<_>>()
        .join(", ");
    bail!(
        "scenario '{spec}' is not a built-in name, a cached name under {} or a folder; \
         known scenarios: {known}. The RESCO scenarios (resco/cologne8, resco/grid4x4, ...) \
         are cached by `greenwave scenario fetch resco`",
        cache_dir().display()
    )
}

/// Every scenario that `resolve` knows by name: the built-ins (extracted, so
/// the path can be opened) and everything cached under a group folder, in
/// name order within each.
pub fn list() -> Vec<(String, PathBuf)> {
    let mut out = Vec::new();
    for (name, dir) in BUILTINS {
        // An extraction that fails (read-only cache) still lists the name;
        // `resolve` reports the error when the scenario is used.
        let path = extract_builtin(name, dir)
            .unwrap_or_else(|_| cache_dir().join(BUILTIN_GROUP).join(name));
        out.push((name.to_string(), path));
    }
    out.extend(cached());
    out
}

/// Scenarios in the cache, as `group/name`, without the built-ins' copies.
pub fn cached() -> Vec<(String, PathBuf)> {
    let root = cache_dir();
    let mut out = Vec::new();
    for group in sorted_subdirs(&root) {
        let Some(group_name) = group.file_name().and_then(|n| n.to_str()) else {
            continue;
        };
        if group_name == BUILTIN_GROUP || group_name.starts_with('.') {
            continue;
        }
        for scenario in sorted_subdirs(&group) {
            if let Some(name) = scenario.file_name().and_then(|n| n.to_str()) {
                if !name.starts_with('.') {
                    out.push((format!("{group_name}/{name}"), scenario));
                }
            }
        }
    }
    out
}

fn sorted_subdirs(dir: &Path) -> Vec<PathBuf> {
    let Ok(entries) = fs::read_dir(dir) else {
        return Vec::new();
    };
    let mut dirs: Vec<PathBuf> = entries
        .filter_map(|e| e.ok())
        .map(|e| e.path())
        .filter(|p| p.is_dir())
        .collect();
    dirs.sort();
    dirs
}

/// `group/name` inside the cache, when `spec` has that shape. Anything that
/// could leave the cache folder (`..`, absolute paths) is not a cached name.
fn cached_path(spec: &str) -> Option<PathBuf> {
    let rel = Path::new(spec);
    let parts: Vec<Component> = rel.components().collect();
    let plain = parts.len() == 2 && parts.iter().all(|c| matches!(c, Component::Normal(_)));
    plain.then(|| cache_dir().join(rel))
}

/// Writes a built-in scenario into `$GREENWAVE_CACHE/builtin/<name>-<hash>/`
/// unless it is there already, and returns that folder.
fn extract_builtin(name: &str, dir: &Dir<'static>) -> Result<PathBuf> {
    let group = cache_dir().join(BUILTIN_GROUP);
    let target = group.join(format!("{name}-{:016x}", content_hash(dir)));
    if target.is_dir() {
        return Ok(target);
    }
    fs::create_dir_all(&group)
        .with_context(|| format!("cannot create the cache folder {}", group.display()))?;
    // Several workers may start at once: each writes into its own temporary
    // folder and renames it into place, so no reader sees a half-written copy.
    let staging = tempfile::Builder::new()
        .prefix(&format!(".{name}."))
        .tempdir_in(&group)
        .with_context(|| format!("cannot create a folder in {}", group.display()))?;
    write_dir(dir, staging.path())
        .with_context(|| format!("cannot extract built-in scenario '{name}'"))?;
    let staged = staging.keep();
    if let Err(e) = fs::rename(&staged, &target) {
        let _ = fs::remove_dir_all(&staged);
        if !target.is_dir() {
            return Err(e).with_context(|| {
                format!(
                    "cannot move the extracted scenario '{name}' to {}",
                    target.display()
                )
            });
        }
    }
    Ok(target)
}

fn write_dir(dir: &Dir<'static>, to: &Path) -> Result<()> {
    for file in dir.files() {
        let path = to.join(file_name(file.path())?);
        let mut f =
            fs::File::create(&path).with_context(|| format!("cannot create {}", path.display()))?;
        f.write_all(file.contents())
            .with_context(|| format!("cannot write {}", path.display()))?;
    }
    for sub in dir.dirs() {
        let path = to.join(file_name(sub.path())?);
        fs::create_dir(&path).with_context(|| format!("cannot create {}", path.display()))?;
        write_dir(sub, &path)?;
    }
    Ok(())
}

fn file_name(path: &Path) -> Result<&std::ffi::OsStr> {
    path.file_name()
        .with_context(|| format!("embedded path '{}' has no file name", path.display()))
}

/// FNV-1a over every embedded file's relative path and content, in a fixed
/// order: stable across builds and platforms, so equal content means one copy.
fn content_hash(dir: &Dir<'static>) -> u64 {
    let mut files = Vec::new();
    collect_files(dir, &mut files);
    files.sort_by(|a, b| a.0.cmp(b.0));
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut feed = |bytes: &[u8]| {
        for b in bytes {
            h ^= u64::from(*b);
            h = h.wrapping_mul(0x0000_0100_0000_01b3);
        }
    };
    for (path, contents) in files {
        feed(path.to_string_lossy().as_bytes());
        feed(&[0]);
        feed(&(contents.len() as u64).to_le_bytes());
        feed(contents);
    }
    h
}

fn collect_files(dir: &Dir<'static>, out: &mut Vec<(&'static Path, &'static [u8])>) {
    for f in dir.files() {
        out.push((f.path(), f.contents()));
    }
    for d in dir.dirs() {
        collect_files(d, out);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn builtins_embed_the_sumo_files() {
        for (name, dir) in BUILTINS {
            for ext in [".net.xml", ".rou.xml", ".det.add.xml", ".sumocfg"] {
                let file = format!("{name}{ext}");
                assert!(dir.get_file(&file).is_some(), "{file} not embedded");
            }
            assert!(dir.get_file("scenario.toml").is_some());
        }
    }

    #[test]
    fn built_ins_hash_differently() {
        assert_ne!(content_hash(&NETWORK_A), content_hash(&NETWORK_B));
    }

    #[test]
    fn cached_names_stay_inside_the_cache() {
        assert!(cached_path("resco/cologne8").is_some());
        assert!(cached_path("../etc").is_none());
        assert!(cached_path("resco/../../etc").is_none());
        assert!(cached_path("/tmp/x").is_none());
        assert!(cached_path("network-a").is_none());
    }
}
