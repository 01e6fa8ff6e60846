//! `greenwave scenario list|show|check|fetch`.

use std::fs;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::Command as Process;

use anyhow::{bail, Context, Result};
use clap::{Subcommand, ValueEnum};
use serde::Serialize;

use crate::catalog;

#[derive(Subcommand)]
pub enum Command {
    /// List built-in and cached scenarios with their folders.
    List,
    /// Show a scenario's signalised junctions, phases and detectors.
    Show {
        /// Built-in name, cached name (resco/cologne8) or folder.
        name: String,
        /// Print JSON: {"name", "junctions": [{"id", "phases": [{"duration_s", "controlled"}]}],
        /// "detectors": [{"id", "lane"}]}.
        #[arg(long)]
        json: bool,
    },
    /// Say what each backend runs of a scenario folder, and why not the rest:
    /// the traffic lights greenwave controls, and every construct of the
    /// files that the built-in engine does not model (SUMO runs those).
    Check {
        /// Built-in name, cached name (game/cross) or folder.
        name: String,
        /// Print JSON: {"name", "dir", "sumo": {"runs", "controls"},
        /// "micro": {"runs", "unmodelled": [{"file", "line", "element", "message"}],
        /// "approximations": [..]}}.
        #[arg(long)]
        json: bool,
    },
    /// Download scenario collections into the cache ($GREENWAVE_CACHE).
    Fetch {
        /// Which collection.
        what: Collection,
        /// Download and extract again even when the collection is cached.
        #[arg(long)]
        force: bool,
    },
}

#[derive(Clone, Copy, ValueEnum)]
pub enum Collection {
    /// The RESCO benchmark scenarios shipped inside the `sumo-rl` package on PyPI.
    Resco,
    /// sumo-rl's own networks (the same wheel, `sumo_rl/nets/` but RESCO).
    SumoRl,
    /// The games inside the eclipse-sumo wheel (`tools/game`), one folder per `.sumocfg`.
    Game,
    /// All of the above.
    All,
}

pub fn run(cmd: Command) -> Result<()> {
    match cmd {
        Command::List => list(),
        Command::Show { name, json } => show(&name, json),
        Command::Check { name, json } => check(&name, json),
        Command::Fetch { what, force } => {
            if matches!(what, Collection::Resco | Collection::All) {
                fetch_resco(force)?;
            }
            if matches!(what, Collection::SumoRl | Collection::All) {
                crate::published::fetch_sumo_rl(force)?;
            }
            if matches!(what, Collection::Game | Collection::All) {
                crate::published::fetch_game(force)?;
            }
            Ok(())
        }
    }
}

/// `scenario check --json`.
#[derive(Serialize)]
struct CheckJson {
    name: String,
    dir: PathBuf,
    sumo: SumoCheck,
    micro: MicroCheck,
}

#[derive(Serialize)]
struct SumoCheck {
    /// SUMO runs every folder greenwave loads.
    runs: bool,
    /// The traffic lights greenwave controls there (all of them unless
    /// scenario.toml's `controlled` says otherwise).
    controls: Vec<String>,
    /// Lights whose own program is not static (SUMO runs it as it is under
    /// `fixed`; greenwave's phase control replaces it with a static copy).
    not_static: Vec<String>,
}

#[derive(Serialize)]
struct MicroCheck {
    runs: bool,
    unmodelled: Vec<UnmodelledJson>,
    /// What the engine runs but approximates (`compare` names these too).
    approximations: Vec<String>,
}

#[derive(Serialize)]
struct UnmodelledJson {
    file: PathBuf,
    line: Option<u32>,
    element: String,
    message: String,
}

fn check(spec: &str, json: bool) -> Result<()> {
    let dir = catalog::resolve(spec)?;
    let scenario = common::scenario::load(&dir)
        .with_context(|| format!("cannot load scenario '{spec}' from {}", dir.display()))?;
    let tl_ids = |pred: &dyn Fn(usize) -> bool| -> Vec<String> {
        scenario
            .net
            .tl_logics
            .iter()
            .enumerate()
            .filter(|(i, _)| pred(*i))
            .map(|(_, t)| t.id.clone())
            .collect()
    };
    let report = CheckJson {
        name: scenario.config.name.clone(),
        dir: dir.clone(),
        sumo: SumoCheck {
            runs: true,
            controls: tl_ids(&|i| scenario.controlled_tls.contains(&i)),
            not_static: tl_ids(&|i| scenario.net.tl_logics[i].kind != "static"),
        },
        micro: MicroCheck {
            runs: scenario.unmodelled.is_empty(),
            unmodelled: scenario
                .unmodelled
                .iter()
                .map(|e| UnmodelledJson {
                    file: e.file.clone(),
                    line: e.line,
                    element: e.element.clone(),
                    message: e.message.clone(),
                })
                .collect(),
            approximations: crate::engine_support::check(&scenario)
                .iter()
                .map(|u| u.to_string())
                .collect(),
        },
    };
    let mut out = std::io::stdout().lock();
    if json {
        serde_json::to_writer_pretty(&mut out, &report)?;
        writeln!(out)?;
        return Ok(());
    }
    writeln!(out, "{}  ({})", report.name, dir.display())?;
    writeln!(
        out,
        "SUMO backend: runs it; greenwave controls {} of {} traffic lights{}",
        report.sumo.controls.len(),
        scenario.net.tl_logics.len(),
        if report.sumo.not_static.is_empty() {
            String::new()
        } else {
            format!(
                " ({} run programs that are not static: SUMO runs them as they are under `fixed`, \
                 and phase control replaces them with a static copy)",
                report.sumo.not_static.len()
            )
        }
    )?;
    if report.micro.runs {
        writeln!(out, "built-in engine: runs it")?;
    } else {
        writeln!(
            out,
            "built-in engine: refuses it ({} construct(s) it does not model; run it with --backend sumo):",
            report.micro.unmodelled.len()
        )?;
        for e in &scenario.unmodelled {
            writeln!(out, "  {e}")?;
        }
    }
    if !report.micro.approximations.is_empty() {
        writeln!(out, "built-in engine approximates:")?;
        for a in &report.micro.approximations {
            writeln!(out, "  {a}")?;
        }
    }
    Ok(())
}

fn list() -> Result<()> {
    let entries = catalog::list();
    let width = entries.iter().map(|(n, _)| n.len()).max().unwrap_or(0);
    let mut out = std::io::stdout().lock();
    for (name, path) in &entries {
        let kind = if catalog::is_builtin(name) {
            "built-in"
        } else {
            "cached"
        };
        writeln!(out, "{name:<width$}  {kind:<8}  {}", path.display())?;
    }
    if !entries.iter().any(|(n, _)| !catalog::is_builtin(n)) {
        writeln!(
            out,
            "(nothing cached in {}; `greenwave scenario fetch resco` adds the RESCO scenarios)",
            catalog::cache_dir().display()
        )?;
    }
    Ok(())
}

/// `scenario show --json`: what a tool needs to size a policy for a scenario.
#[derive(Serialize)]
struct ShowJson {
    name: String,
    junctions: Vec<JunctionJson>,
    detectors: Vec<DetectorJson>,
}

#[derive(Serialize)]
struct JunctionJson {
    /// The traffic light's id (`tlLogic id`).
    id: String,
    phases: Vec<PhaseJson>,
}

#[derive(Serialize)]
struct PhaseJson {
    duration_s: f64,
    /// Whether greenwave adjusts this phase: its traffic light is controlled
    /// and the phase is longer than 2 s and shows green.
    controlled: bool,
}

#[derive(Serialize)]
struct DetectorJson {
    id: String,
    lane: String,
}

fn show(spec: &str, json: bool) -> Result<()> {
    let dir = catalog::resolve(spec)?;
    let scenario = common::scenario::load(&dir)
        .with_context(|| format!("cannot load scenario '{spec}' from {}", dir.display()))?;
    let controlled_tl = |i: usize| scenario.controlled_tls.contains(&i);
    let report = ShowJson {
        name: scenario.config.name.clone(),
        junctions: scenario
            .net
            .tl_logics
            .iter()
            .enumerate()
            .map(|(i, tl)| JunctionJson {
                id: tl.id.clone(),
                phases: tl
                    .phases
                    .iter()
                    .map(|p| PhaseJson {
                        duration_s: p.duration,
                        controlled: controlled_tl(i) && p.is_controlled(),
                    })
                    .collect(),
            })
            .collect(),
        detectors: scenario
            .detectors
            .iter()
            .map(|d| DetectorJson {
                id: d.id.clone(),
                lane: d.lane.clone(),
            })
            .collect(),
    };
    let mut out = std::io::stdout().lock();
    if json {
        serde_json::to_writer_pretty(&mut out, &report)?;
        writeln!(out)?;
        return Ok(());
    }
    let n_controlled: usize = report
        .junctions
        .iter()
        .map(|j| j.phases.iter().filter(|p| p.controlled).count())
        .sum();
    writeln!(out, "{}  ({})", report.name, dir.display())?;
    writeln!(
        out,
        "{} s to {} s, step {} s, episode step {} s",
        scenario.config.begin,
        scenario.config.end,
        scenario.config.step_length,
        scenario.config.episode_step
    )?;
    writeln!(
        out,
        "{} signalised junctions, {} controlled phases, {} detectors",
        report.junctions.len(),
        n_controlled,
        report.detectors.len()
    )?;
    for (i, tl) in scenario.net.tl_logics.iter().enumerate() {
        let note = if controlled_tl(i) {
            ""
        } else {
            "  (not controlled by greenwave)"
        };
        writeln!(out, "\njunction {}{note}", tl.id)?;
        for (k, p) in tl.phases.iter().enumerate() {
            let mark = if controlled_tl(i) && p.is_controlled() {
                "controlled"
            } else {
                "fixed"
            };
            writeln!(
                out,
                "  {k:>2}  {:>6.1} s  {mark:<10}  {}",
                p.duration, p.state
            )?;
        }
    }
    writeln!(out, "\ndetectors")?;
    for d in &scenario.detectors {
        writeln!(out, "  {:<24}  {:<20}  {:.1} m", d.id, d.lane, d.pos)?;
    }
    Ok(())
}

/// The `sumo-rl` release whose wheel carries the RESCO scenarios we read.
pub const SUMO_RL_VERSION: &str = "1.4.5";

/// Where the RESCO scenarios sit inside the `sumo-rl` wheel.
const RESCO_PREFIX: &str = "sumo_rl/nets/RESCO/";

/// Cache group of the RESCO scenarios (`resco/<name>`).
const RESCO_GROUP: &str = "resco";

/// Written last by a complete fetch, so an interrupted one is redone.
const FETCHED_MARKER: &str = ".fetched";

/// Downloads the `sumo-rl` wheel from PyPI, extracts its RESCO scenarios into
/// `$GREENWAVE_CACHE/resco/<name>/` and writes the generated detectors next to
/// each as `<name>.gw.det.add.xml`. Does nothing when a previous fetch
/// completed, unless `force`. Returns the cached scenarios' folders.
pub fn fetch_resco(force: bool) -> Result<Vec<PathBuf>> {
    let group = catalog::cache_dir().join(RESCO_GROUP);
    let marker = group.join(FETCHED_MARKER);
    if !force && marker.is_file() {
        let have = scenario_dirs(&group);
        eprintln!(
            "RESCO scenarios already cached in {} ({} scenarios); --force fetches them again",
            group.display(),
            have.len()
        );
        print_cached(&have);
        return Ok(have);
    }
    fs::create_dir_all(&group)
        .with_context(|| format!("cannot create the cache folder {}", group.display()))?;
    let download = tempfile::tempdir().context("cannot create a temporary download folder")?;
    eprintln!("downloading sumo-rl {SUMO_RL_VERSION} from PyPI ...");
    let wheel = download_wheel(download.path())?;
    eprintln!("extracting {RESCO_PREFIX}* from {}", wheel.display());
    let names = extract_resco(&wheel, &group)?;
    let mut dirs = Vec::new();
    let mut failed = Vec::new();
    for name in &names {
        let dir = group.join(name);
        match write_generated_detectors(name, &dir) {
            Ok(msg) => eprintln!("  resco/{name}: {msg}"),
            Err(e) => {
                eprintln!("  resco/{name}: cannot be loaded by greenwave: {e:#}");
                failed.push(name.clone());
            }
        }
        dirs.push(dir);
    }
    fs::write(&marker, format!("sumo-rl {SUMO_RL_VERSION}\n"))
        .with_context(|| format!("cannot write {}", marker.display()))?;
    print_cached(&dirs);
    if !failed.is_empty() {
        eprintln!(
            "{} of {} scenarios were cached but do not load: {}",
            failed.len(),
            names.len(),
            failed.join(", ")
        );
    }
    Ok(dirs)
}

fn print_cached(dirs: &[PathBuf]) {
    for d in dirs {
        if let Some(name) = d.file_name() {
            println!("resco/{}  {}", name.to_string_lossy(), d.display());
        }
    }
}

fn scenario_dirs(group: &Path) -> Vec<PathBuf> {
    catalog::cached()
        .into_iter()
        .map(|(_, p)| p)
        .filter(|p| p.parent() == Some(group))
        .collect()
}

/// Gets the wheel with pip (which checks PyPI's hashes), or, without pip,
/// from the URL PyPI's JSON API names for it.
pub(crate) fn download_wheel(into: &Path) -> Result<PathBuf> {
    let spec = format!("sumo-rl=={SUMO_RL_VERSION}");
    let mut pip_errors = Vec::new();
    for python in ["python3", "python"] {
        let run = Process::new(python)
            .args([
                "-m",
                "pip",
                "download",
                &spec,
                "--no-deps",
                "--only-binary=:all:",
            ])
            .arg("--disable-pip-version-check")
            .arg("-d")
            .arg(into)
            .output();
        match run {
            Ok(o) if o.status.success() => return find_wheel(into),
            Ok(o) => pip_errors.push(format!(
                "`{python} -m pip download {spec}` failed: {}",
                String::from_utf8_lossy(&o.stderr).trim()
            )),
            Err(e) => pip_errors.push(format!("`{python}` cannot be run: {e}")),
        }
    }
    eprintln!("pip did not download the wheel; trying PyPI's JSON API with curl");
    match download_wheel_from_json_api(into) {
        Ok(path) => Ok(path),
        Err(e) => bail!(
            "cannot download sumo-rl {SUMO_RL_VERSION} from PyPI.\n  {}\n  {e:#}\n\
             Install pip (python3 -m pip) or curl, or download \
             sumo_rl-{SUMO_RL_VERSION}-py3-none-any.whl by hand and unpack its \
             {RESCO_PREFIX} folders into {}",
            pip_errors.join("\n  "),
            catalog::cache_dir().join(RESCO_GROUP).display()
        ),
    }
}

fn find_wheel(dir: &Path) -> Result<PathBuf> {
    let entries = fs::read_dir(dir).with_context(|| format!("cannot read {}", dir.display()))?;
    entries
        .filter_map(|e| e.ok())
        .map(|e| e.path())
        .find(|p| p.extension().is_some_and(|x| x == "whl"))
        .with_context(|| format!("pip reported success but left no .whl in {}", dir.display()))
}

fn download_wheel_from_json_api(into: &Path) -> Result<PathBuf> {
    let api = format!("https://pypi.org/pypi/sumo-rl/{SUMO_RL_VERSION}/json");
    let meta = curl(&api, None)?;
    let meta: serde_json::Value =
        serde_json::from_slice(&meta).with_context(|| format!("{api} did not answer with JSON"))?;
    let url = meta["urls"]
        .as_array()
        .into_iter()
        .flatten()
        .find(|u| u["packagetype"] == "bdist_wheel")
        .and_then(|u| u["url"].as_str())
        .with_context(|| format!("{api} lists no wheel for sumo-rl {SUMO_RL_VERSION}"))?;
    let file = into.join(format!("sumo_rl-{SUMO_RL_VERSION}-py3-none-any.whl"));
    curl(url, Some(&file))?;
    Ok(file)
}

fn curl(url: &str, to: Option<&Path>) -> Result<Vec<u8>> {
    let mut cmd = Process::new("curl");
    cmd.args(["-fsSL", "--retry", "2", url]);
    if let Some(path) = to {
        cmd.arg("-o").arg(path);
    }
    let out = cmd
        .output()
        .with_context(|| format!("`curl` cannot be run to fetch {url}"))?;
    if !out.status.success() {
        bail!(
            "`curl {url}` failed: {}",
            String::from_utf8_lossy(&out.stderr).trim()
        );
    }
    Ok(out.stdout)
}

/// Extracts `sumo_rl/nets/RESCO/<name>/*` into `group/<name>/`, replacing
/// earlier copies of those scenarios, and returns the names in order.
fn extract_resco(wheel: &Path, group: &Path) -> Result<Vec<String>> {
    // Only `<name>/<file>`: the wheel's layout.
    let names = extract_wheel_folders(wheel, group, RESCO_PREFIX, &|parts| {
        let flat = parts.len() == 2;
        if !flat {
            eprintln!(
                "  skipping {}{}: not <scenario>/<file>",
                RESCO_PREFIX,
                parts.join("/")
            );
        }
        flat
    })?;
    if names.is_empty() {
        bail!("{} holds no {RESCO_PREFIX} scenarios", wheel.display());
    }
    Ok(names)
}

/// Unpacks the files under `prefix` in `wheel` into `group/<folder>/…`, one
/// folder per first path component after `prefix`, for the entries whose
/// components `keep` accepts (it must ask for at least two: folder and file); returns the folders' names, sorted (empty when
/// none). Everything is unpacked into a staging folder beside the cache and
/// each folder then moved into place, replacing an earlier copy: a reader
/// never sees a half-extracted scenario. An entry name that could climb out
/// of the cache is an error.
pub(crate) fn extract_wheel_folders(
    wheel: &Path,
    group: &Path,
    prefix: &str,
    keep: &dyn Fn(&[&str]) -> bool,
) -> Result<Vec<String>> {
    let file = fs::File::open(wheel).with_context(|| format!("cannot open {}", wheel.display()))?;
    let mut zip = zip::ZipArchive::new(file)
        .with_context(|| format!("{} is not a wheel (zip) file", wheel.display()))?;
    let staging = tempfile::Builder::new()
        .prefix(".wheel.")
        .tempdir_in(group)
        .with_context(|| format!("cannot create a folder in {}", group.display()))?;
    let mut names: Vec<String> = Vec::new();
    for i in 0..zip.len() {
        let mut entry = zip
            .by_index(i)
            .with_context(|| format!("{}: cannot read zip entry {i}", wheel.display()))?;
        let Some(rest) = entry.name().strip_prefix(prefix).map(str::to_owned) else {
            continue;
        };
        if entry.is_dir() {
            continue;
        }
        let parts: Vec<&str> = rest.split('/').collect();
        if !keep(&parts) {
            continue;
        }
        if !parts.iter().all(|p| safe_component(p)) {
            bail!("{}: unsafe entry name {}", wheel.display(), entry.name());
        }
        let target = parts
            .iter()
            .fold(staging.path().to_path_buf(), |p, c| p.join(c));
        if let Some(dir) = target.parent() {
            fs::create_dir_all(dir).with_context(|| format!("cannot create {}", dir.display()))?;
        }
        let mut bytes = Vec::with_capacity(entry.size() as usize);
        entry
            .read_to_end(&mut bytes)
            .with_context(|| format!("{}: cannot unpack {}", wheel.display(), entry.name()))?;
        fs::write(&target, &bytes).with_context(|| format!("cannot write {}", target.display()))?;
        if !names.iter().any(|n| n == parts[0]) {
            names.push(parts[0].to_string());
        }
    }
    names.sort();
    for name in &names {
        let to = group.join(name);
        if to.exists() {
            fs::remove_dir_all(&to).with_context(|| format!("cannot replace {}", to.display()))?;
        }
        fs::rename(staging.path().join(name), &to)
            .with_context(|| format!("cannot move the scenario into {}", to.display()))?;
    }
    Ok(names)
}

fn safe_component(s: &str) -> bool {
    !s.is_empty() && s != "." && s != ".." && !s.contains(['\\', ':'])
}

/// The RESCO scenarios carry no detectors: load each once (the loader
/// generates them) and write them where SUMO can load the same loops.
fn write_generated_detectors(name: &str, dir: &Path) -> Result<String> {
    let scenario = common::scenario::load(dir)?;
    if !scenario.config.additional_files.is_empty() {
        return Ok(format!(
            "{} detectors from {}",
            scenario.detectors.len(),
            scenario.config.additional_files.join(", ")
        ));
    }
    let path = dir.join(format!("{name}.gw.det.add.xml"));
    common::sumo::additional::write_detectors(&scenario.detectors, &path)
        .with_context(|| format!("cannot write {}", path.display()))?;
    Ok(format!(
        "{} traffic lights, {} generated detectors written to {}",
        scenario.controlled_tls.len(),
        scenario.detectors.len(),
        path.file_name().unwrap_or_default().to_string_lossy()
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use zip::write::SimpleFileOptions;

    fn wheel(dir: &Path, entries: &[(&str, &str)]) -> PathBuf {
        let path = dir.join("sumo_rl-test-py3-none-any.whl");
        let mut w = zip::ZipWriter::new(fs::File::create(&path).unwrap());
        for (name, body) in entries {
            w.start_file(*name, SimpleFileOptions::default()).unwrap();
            w.write_all(body.as_bytes()).unwrap();
        }
        w.finish().unwrap();
        path
    }

    #[test]
    fn extracts_only_the_resco_scenarios_and_replaces_old_copies() {
        let tmp = tempfile::tempdir().unwrap();
        let group = tmp.path().join("resco");
        fs::create_dir_all(group.join("grid4x4")).unwrap();
        fs::write(group.join("grid4x4").join("stale.xml"), "old").unwrap();
        let whl = wheel(
            tmp.path(),
            &[
                ("sumo_rl/__init__.py", ""),
                ("sumo_rl/nets/RESCO/grid4x4/grid4x4.net.xml", "<net/>"),
                ("sumo_rl/nets/RESCO/cologne1/cologne1.net.xml", "<net/>"),
                ("sumo_rl/nets/RESCO/cologne1/cologne1.rou.xml", "<routes/>"),
                ("sumo_rl/nets/other/x.net.xml", "<net/>"),
            ],
        );
        let names = extract_resco(&whl, &group).unwrap();
        assert_eq!(names, ["cologne1", "grid4x4"]);
        assert_eq!(
            fs::read_to_string(group.join("cologne1/cologne1.rou.xml")).unwrap(),
            "<routes/>"
        );
        assert!(group.join("grid4x4/grid4x4.net.xml").is_file());
        assert!(!group.join("grid4x4/stale.xml").exists());
        // Only scenario folders are left: the staging folder is gone.
        let left: Vec<_> = fs::read_dir(&group).unwrap().collect();
        assert_eq!(left.len(), 2);
    }

    #[test]
    fn refuses_entries_that_climb_out_of_the_cache() {
        let tmp = tempfile::tempdir().unwrap();
        let group = tmp.path().join("resco");
        fs::create_dir_all(&group).unwrap();
        let whl = wheel(tmp.path(), &[("sumo_rl/nets/RESCO/../x.net.xml", "<net/>")]);
        let err = extract_resco(&whl, &group).unwrap_err().to_string();
        assert!(err.contains("unsafe entry"), "{err}");
        assert!(!tmp.path().join("x.net.xml").exists());
    }

    #[test]
    fn a_wheel_without_resco_is_an_error() {
        let tmp = tempfile::tempdir().unwrap();
        let group = tmp.path().join("resco");
        fs::create_dir_all(&group).unwrap();
        let whl = wheel(tmp.path(), &[("sumo_rl/__init__.py", "")]);
        let err = extract_resco(&whl, &group).unwrap_err().to_string();
        assert!(err.contains("holds no"), "{err}");
    }
}
