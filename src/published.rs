//! Published SUMO scenarios, fetched into the cache as they are: the games
//! that ship inside the eclipse-sumo wheel (`tools/game`, one folder per
//! `.sumocfg`) and sumo-rl's own networks (`sumo_rl/nets/*` but RESCO).
//! greenwave writes nothing into them: the loader generates what they lack.

use std::fs;
use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};

use crate::catalog;

/// Cache group of the eclipse-sumo wheel's games (`game/<name>`).
pub const GAME_GROUP: &str = "game";

/// Cache group of sumo-rl's networks (`sumo-rl/<name>`).
pub const SUMO_RL_GROUP: &str = "sumo-rl";

/// Where sumo-rl's networks sit inside its wheel.
const SUMO_RL_NETS: &str = "sumo_rl/nets/";

/// Written last by a complete fetch, so an interrupted one is redone.
const FETCHED_MARKER: &str = ".fetched";

/// The SUMO installation's `tools/game` folder: under `$SUMO_HOME`, else
/// beside the `sumo` that greenwave runs (the wheel's `.venv` layout).
fn game_source() -> Result<PathBuf> {
    let mut tried = Vec::new();
    if let Some(home) = std::env::var_os("SUMO_HOME").filter(|h| !h.is_empty()) {
        let g = PathBuf::from(home).join("tools/game");
        if g.is_dir() {
            return Ok(g);
        }
        tried.push(g.display().to_string());
    }
    let sumo = worker::sumo::find_sumo().map_err(|e| anyhow::anyhow!("{e}"))?;
    // .venv/bin/sumo → .venv/lib/python3.X/site-packages/sumo/tools/game
    if let Some(venv) = sumo.parent().and_then(Path::parent) {
        if let Ok(libs) = fs::read_dir(venv.join("lib")) {
            for lib in libs.filter_map(|e| e.ok()) {
                let g = lib.path().join("site-packages/sumo/tools/game");
                if g.is_dir() {
                    return Ok(g);
                }
                tried.push(g.display().to_string());
            }
        }
    }
    bail!(
        "cannot find SUMO's tools/game folder (tried {}); run scripts/setup-sumo or set SUMO_HOME",
        if tried.is_empty() {
            format!("beside {}", sumo.display())
        } else {
            tried.join(", ")
        }
    )
}

/// Copies every enabled `<name>.sumocfg` of SUMO's `tools/game` with the
/// files it names (network, routes, additional files; relative paths kept)
/// into `$GREENWAVE_CACHE/game/<name>/`. Returns the folders.
pub fn fetch_game(force: bool) -> Result<Vec<PathBuf>> {
    let group = catalog::cache_dir().join(GAME_GROUP);
    if !force && group.join(FETCHED_MARKER).is_file() {
        return Ok(already(&group, "the eclipse-sumo games"));
    }
    let source = game_source()?;
    eprintln!("copying the games of {}", source.display());
    fs::create_dir_all(&group)
        .with_context(|| format!("cannot create the cache folder {}", group.display()))?;
    let mut cfgs: Vec<PathBuf> = fs::read_dir(&source)
        .with_context(|| format!("cannot list {}", source.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "sumocfg"))
        .collect();
    cfgs.sort();
    let mut dirs = Vec::new();
    for cfg_path in cfgs {
        let name = cfg_path
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_default();
        let cfg = common::sumo::sumocfg::read_sumocfg(&cfg_path)?;
        let staging = tempfile::Builder::new()
            .prefix(".game.")
            .tempdir_in(&group)
            .with_context(|| format!("cannot create a folder in {}", group.display()))?;
        let files: Vec<&String> = cfg
            .net_file
            .iter()
            .chain(&cfg.route_files)
            .chain(&cfg.additional_files)
            .collect();
        for f in &files {
            let rel = Path::new(f.as_str());
            if rel.is_absolute() || rel.components().any(|c| c.as_os_str() == "..") {
                bail!(
                    "{}: file {f} is outside the games folder",
                    cfg_path.display()
                );
            }
            let to = staging.path().join(rel);
            if let Some(parent) = to.parent() {
                fs::create_dir_all(parent)?;
            }
            fs::copy(source.join(rel), &to).with_context(|| {
                format!(
                    "{}: cannot copy {} (named in it)",
                    cfg_path.display(),
                    source.join(rel).display()
                )
            })?;
        }
        fs::copy(&cfg_path, staging.path().join(format!("{name}.sumocfg")))?;
        let to = group.join(&name);
        if to.exists() {
            fs::remove_dir_all(&to).with_context(|| format!("cannot replace {}", to.display()))?;
        }
        fs::rename(staging.keep(), &to)
            .with_context(|| format!("cannot move the scenario into {}", to.display()))?;
        eprintln!("  game/{name}: {} files", files.len() + 1);
        dirs.push(to);
    }
    fs::write(
        group.join(FETCHED_MARKER),
        format!("{}\n", source.display()),
    )?;
    print_cached(GAME_GROUP, &dirs);
    Ok(dirs)
}

/// Extracts sumo-rl's networks but RESCO (`sumo_rl/nets/<name>/...`, nested
/// folders kept) from the wheel into `$GREENWAVE_CACHE/sumo-rl/<name>/`.
pub fn fetch_sumo_rl(force: bool) -> Result<Vec<PathBuf>> {
    let group = catalog::cache_dir().join(SUMO_RL_GROUP);
    if !force && group.join(FETCHED_MARKER).is_file() {
        return Ok(already(&group, "sumo-rl's networks"));
    }
    fs::create_dir_all(&group)
        .with_context(|| format!("cannot create the cache folder {}", group.display()))?;
    let download = tempfile::tempdir().context("cannot create a temporary download folder")?;
    let wheel = crate::scenario_cmd::download_wheel(download.path())?;
    let names = extract_nets(&wheel, &group)?;
    let dirs: Vec<PathBuf> = names.iter().map(|n| group.join(n)).collect();
    for d in &dirs {
        if let Some(note) = choose_missing_routes(d)? {
            eprintln!("  {}: {note}", d.display());
        }
    }
    fs::write(
        group.join(FETCHED_MARKER),
        format!("sumo-rl {}\n", crate::scenario_cmd::SUMO_RL_VERSION),
    )?;
    print_cached(SUMO_RL_GROUP, &dirs);
    Ok(dirs)
}

/// sumo-rl's networks but RESCO, nested folders kept.
fn extract_nets(wheel: &Path, group: &Path) -> Result<Vec<String>> {
    let names = crate::scenario_cmd::extract_wheel_folders(wheel, group, SUMO_RL_NETS, &|parts| {
        parts.len() >= 2 && parts[0] != "RESCO"
    })?;
    if names.is_empty() {
        bail!("{} holds no networks under {SUMO_RL_NETS}", wheel.display());
    }
    for name in &names {
        eprintln!("  sumo-rl/{name}");
    }
    Ok(names)
}

/// A folder whose `.sumocfg` names route files the folder does not hold
/// (sumo-rl's 2way-single-intersection: its scripts pass one of several
/// route files instead) gets a `scenario.toml` naming the route file
/// sumo-rl's experiments run there (else the first it holds), and says so;
/// SUMO could not run the folder as it is.
fn choose_missing_routes(dir: &Path) -> Result<Option<String>> {
    let mut cfgs: Vec<PathBuf> = fs::read_dir(dir)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "sumocfg"))
        .collect();
    cfgs.sort();
    let [cfg_path] = cfgs.as_slice() else {
        return Ok(None);
    };
    let cfg = common::sumo::sumocfg::read_sumocfg(cfg_path)?;
    let missing: Vec<&String> = cfg
        .route_files
        .iter()
        .filter(|r| !cfg.resolve(r).is_file())
        .collect();
    if missing.is_empty() {
        return Ok(None);
    }
    let mut routes: Vec<String> = fs::read_dir(dir)?
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".rou.xml"))
        .collect();
    routes.sort();
    // sumo-rl's own experiments run this one on that folder.
    let preferred = (dir
        .file_name()
        .is_some_and(|n| n == "2way-single-intersection"))
    .then_some("single-intersection-vhvh.rou.xml")
    .filter(|p| routes.iter().any(|r| r == p))
    .map(str::to_string);
    let Some(first) = preferred.as_ref().or(routes.first()) else {
        return Ok(None);
    };
    let missing: Vec<&str> = missing.iter().map(|m| m.as_str()).collect();
    let toml = format!(
        "# Written by `greenwave scenario fetch sumo-rl`: {} names {}, which the\n\
         # package does not ship; this runs {first} instead.\n\
         route_files = [\"{first}\"]\n",
        cfg_path.file_name().unwrap_or_default().to_string_lossy(),
        missing.join(", "),
    );
    fs::write(dir.join(common::scenario::SCENARIO_TOML), toml)?;
    Ok(Some(format!(
        "its .sumocfg names {} (not shipped): scenario.toml runs {first}",
        missing.join(", ")
    )))
}

fn already(group: &Path, what: &str) -> Vec<PathBuf> {
    let mut dirs: Vec<PathBuf> = fs::read_dir(group)
        .map(|rd| {
            rd.filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| {
                    p.is_dir()
                        && !p
                            .file_name()
                            .is_some_and(|n| n.to_string_lossy().starts_with('.'))
                })
                .collect()
        })
        .unwrap_or_default();
    dirs.sort();
    eprintln!(
        "{what} already cached in {} ({} scenarios); --force fetches them again",
        group.display(),
        dirs.len()
    );
    let name = group
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    print_cached(&name, &dirs);
    dirs
}

fn print_cached(group: &str, dirs: &[PathBuf]) {
    for d in dirs {
        if let Some(name) = d.file_name() {
            println!("{group}/{}  {}", name.to_string_lossy(), d.display());
        }
    }
}
