//! Starting SUMO: finding the binary, running the real one behind the
//! `eclipse-sumo` wheel's Python launcher with the `SUMO_HOME` it needs, the
//! options of a scenario run, and the [`SumoProcess`] that never outlives
//! its owner. [`SumoSim`](super::SumoSim), the tests and the examples all
//! start SUMO through here.

use std::fs::File;
use std::io;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, ExitStatus, Stdio};
use std::sync::mpsc;
use std::sync::{Mutex, OnceLock};
use std::thread;
use std::time::{Duration, Instant};

use common::model::Scenario;

use super::client::TraciError;
use crate::backend::BackendError;

/// SUMO's binary, ready to run: the real binary (not the Python launcher in
/// front of it) and the `SUMO_HOME` it needs, if the environment has none.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SumoBinary {
    path: PathBuf,
    home: Option<PathBuf>,
}

impl SumoBinary {
    /// The SUMO [`find_sumo`] finds.
    pub fn find() -> Result<SumoBinary, BackendError> {
        Ok(SumoBinary::at(&find_sumo()?))
    }

    /// The given `sumo` binary (or the Python launcher of one).
    pub fn at(binary: &Path) -> SumoBinary {
        let path = unwrap_python_launcher(binary);
        let home = sumo_home_for(&path);
        SumoBinary { path, home }
    }

    /// [`SumoBinary::at`] the given binary, else [`SumoBinary::find`].
    pub fn given_or_found(binary: Option<&Path>) -> Result<SumoBinary, BackendError> {
        match binary {
            Some(b) => Ok(SumoBinary::at(b)),
            None => SumoBinary::find(),
        }
    }

    /// The binary that runs.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// A command running SUMO, with `SUMO_HOME` set when needed; the caller
    /// adds the options.
    pub fn command(&self) -> Command {
        let mut cmd = Command::new(&self.path);
        if let Some(home) = &self.home {
            cmd.env("SUMO_HOME", home);
        }
        cmd
    }

    /// Starts SUMO with `args`, its output to `log`, tied to this process.
    pub fn spawn(&self, args: &[String], log: &Path) -> Result<SumoProcess, TraciError> {
        let command_line = std::iter::once(self.path.display().to_string())
            .chain(args.iter().cloned())
            .collect::<Vec<_>>()
            .join(" ");
        let out = File::create(log).map_err(|e| {
            TraciError::Start(format!("cannot create SUMO's log {}: {e}", log.display()))
        })?;
        let err = out.try_clone().map_err(|e| {
            TraciError::Start(format!("cannot share SUMO's log {}: {e}", log.display()))
        })?;
        let mut cmd = self.command();
        cmd.args(args)
            .stdin(Stdio::null())
            .stdout(Stdio::from(out))
            .stderr(Stdio::from(err));
        let child = spawn_tied(cmd).map_err(|e| {
            TraciError::Start(format!(
                "cannot run {} ({e}); set SUMO_BINARY or run scripts/setup-sumo",
                self.path.display()
            ))
        })?;
        Ok(SumoProcess {
            child: Some(child),
            log: log.to_path_buf(),
            command_line,
        })
    }
}

/// The options that make a SUMO run the scenario's: its begin, end and step
/// length, and `seed`. The files come from
/// [`scenario_files`](super::files::scenario_files).
pub fn run_args(scenario: &Scenario, seed: u64) -> Vec<String> {
    let cfg = &scenario.config;
    [
        "--begin",
        &fmt_num(cfg.begin),
        "--end",
        &fmt_num(cfg.end),
        "--step-length",
        &fmt_num(cfg.step_length),
        "--seed",
        // SUMO takes a 32-bit seed.
        &(seed % (1 << 31)).to_string(),
    ]
    .map(String::from)
    .to_vec()
}

/// The options writing every vehicle's trip to `path`, unfinished and
/// undeparted ones included, as
/// [`read_tripinfo`](common::sumo::tripinfo::read_tripinfo) reads it.
pub fn tripinfo_args(path: &Path) -> Vec<String> {
    [
        "--tripinfo-output",
        &path.display().to_string(),
        "--tripinfo-output.write-unfinished",
        "true",
        "--tripinfo-output.write-undeparted",
        "true",
    ]
    .map(String::from)
    .to_vec()
}

/// The option writing SUMO's end-of-run statistics (vehicles, teleports)
/// to `path`, as [`read_teleports`] reads it.
pub fn statistic_args(path: &Path) -> Vec<String> {
    vec!["--statistic-output".into(), path.display().to_string()]
}

/// SUMO's teleport count ("Teleports: N") from its `--statistic-output`
/// file: `<teleports total="N" .../>`.
pub fn read_teleports(path: &Path) -> Result<u64, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("{}: cannot read SUMO's statistics: {e}", path.display()))?;
    let doc = roxmltree::Document::parse(&text)
        .map_err(|e| format!("{}: SUMO's statistics are not XML: {e}", path.display()))?;
    let node = doc
        .descendants()
        .find(|n| n.has_tag_name("teleports"))
        .ok_or_else(|| format!("{}: no <teleports> element", path.display()))?;
    let total = node
        .attribute("total")
        .ok_or_else(|| format!("{}: <teleports> has no 'total'", path.display()))?;
    total.parse().map_err(|_| {
        format!(
            "{}: <teleports total=\"{total}\">, expected a count",
            path.display()
        )
    })
}

/// The options silencing SUMO's progress and timing output.
pub const QUIET_ARGS: [&str; 4] = ["--no-step-log", "true", "--duration-log.disable", "true"];

/// A number as SUMO's option parser reads it: Rust's `Display` for `f64`
/// writes plain decimals (never an exponent) and drops a trailing `.0`.
pub(crate) fn fmt_num(v: f64) -> String {
    format!("{v}")
}

/// Finds SUMO: `$SUMO_BINARY`, else `.venv/bin/sumo` in the repository
/// (searched upwards from the current folder and from this crate's source
/// folder), else `sumo` on `PATH`.
pub fn find_sumo() -> Result<PathBuf, BackendError> {
    let mut tried = Vec::new();
    if let Some(b) = std::env::var_os("SUMO_BINARY").filter(|b| !b.is_empty()) {
        let p = PathBuf::from(b);
        if p.is_file() {
            return Ok(p);
        }
        return Err(BackendError::Sumo(format!(
            "SUMO_BINARY={} is not a file",
            p.display()
        )));
    }
    let starts = [
        std::env::current_dir().ok(),
        Some(PathBuf::from(env!("CARGO_MANIFEST_DIR"))),
    ];
    for start in starts.into_iter().flatten() {
        for dir in start.ancestors() {
            let p = dir.join(".venv/bin/sumo");
            if p.is_file() {
                return Ok(p);
            }
            tried.push(p.display().to_string());
            if dir.join(".git").exists() {
                break;
            }
        }
    }
    if let Some(path) = std::env::var_os("PATH") {
        for dir in std::env::split_paths(&path) {
            let p = dir.join("sumo");
            if p.is_file() {
                return Ok(p);
            }
        }
    }
    tried.push("sumo on PATH".into());
    Err(BackendError::Sumo(format!(
        "SUMO not found (set SUMO_BINARY or run scripts/setup-sumo); tried {}",
        tried.join(", ")
    )))
}

/// The `eclipse-sumo` wheel installs `bin/sumo` as a Python script that runs
/// the real binary as its child. Killing that script would leave SUMO
/// running, so greenwave runs the real binary, found next to the package.
fn unwrap_python_launcher(binary: &Path) -> PathBuf {
    let head = std::fs::read(binary)
        .map(|b| b[..b.len().min(512)].to_vec())
        .unwrap_or_default();
    let text = String::from_utf8_lossy(&head);
    if !(text.starts_with("#!") && text.contains("from sumo import")) {
        return binary.to_path_buf();
    }
    let name = binary
        .file_name()
        .map(|n| n.to_os_string())
        .unwrap_or_else(|| "sumo".into());
    let venv = binary.parent().and_then(Path::parent);
    if let Some(lib) = venv.map(|v| v.join("lib")) {
        if let Ok(entries) = std::fs::read_dir(&lib) {
            for e in entries.flatten() {
                let real = e.path().join("site-packages/sumo/bin").join(&name);
                if real.is_file() {
                    return real;
                }
            }
        }
    }
    binary.to_path_buf()
}

/// The SUMO_HOME of a binary inside a SUMO tree (`<home>/bin/sumo` next to
/// `<home>/data`), unless the environment already sets one. SUMO reads its
/// XML schemas from there.
fn sumo_home_for(binary: &Path) -> Option<PathBuf> {
    if std::env::var_os("SUMO_HOME").is_some_and(|h| !h.is_empty()) {
        return None;
    }
    let home = binary.parent()?.parent()?;
    home.join("data").is_dir().then(|| home.to_path_buf())
}

/// A SUMO process started for one simulation. Killed when dropped.
#[derive(Debug)]
pub struct SumoProcess {
    child: Option<Child>,
    /// Where SUMO's stdout and stderr go, so error messages can quote its
    /// last words (a pipe nobody reads would block SUMO once full).
    log: PathBuf,
    /// The command line, for error messages.
    pub command_line: String,
}

impl SumoProcess {
    pub fn id(&self) -> Option<u32> {
        self.child.as_ref().map(Child::id)
    }

    /// `Ok` while SUMO runs; its exit status and last output once it stopped.
    pub fn check_alive(&mut self) -> Result<(), TraciError> {
        match self.child.as_mut().map(Child::try_wait) {
            Some(Ok(Some(status))) => Err(TraciError::Exited(self.describe_exit(status))),
            _ => Ok(()),
        }
    }

    /// Waits up to `limit` for SUMO to exit by itself, then kills it.
    pub fn wait_or_kill(&mut self, limit: Duration) -> Option<ExitStatus> {
        let child = self.child.as_mut()?;
        let deadline = Instant::now() + limit;
        while Instant::now() < deadline {
            if let Ok(Some(status)) = child.try_wait() {
                self.child = None;
                return Some(status);
            }
            thread::sleep(Duration::from_millis(5));
        }
        self.kill();
        None
    }

    /// Kills SUMO (if still running) and reaps it.
    pub fn kill(&mut self) {
        if let Some(mut child) = self.child.take() {
            let _ = child.kill();
            let _ = child.wait();
        }
    }

    /// What SUMO's exit looked like: status and the tail of its output.
    pub fn describe_exit(&self, status: ExitStatus) -> String {
        format!(
            "SUMO exited with {status}{}",
            match self.log_tail() {
                t if t.is_empty() => String::new(),
                t => format!("; its last output:\n{t}"),
            }
        )
    }

    /// The last lines SUMO wrote.
    pub fn log_tail(&self) -> String {
        let text = std::fs::read_to_string(&self.log).unwrap_or_default();
        let lines: Vec<&str> = text.lines().filter(|l| !l.trim().is_empty()).collect();
        lines[lines.len().saturating_sub(8)..].join("\n")
    }
}

impl Drop for SumoProcess {
    fn drop(&mut self) {
        self.kill();
    }
}

/// Spawns `cmd` so that the child dies with this process.
///
/// On Linux the child asks the kernel for SIGKILL when its parent dies
/// (`PR_SET_PDEATHSIG`). The kernel means the parent *thread*, so all SUMO
/// processes are spawned from one thread that lives as long as the process:
/// a worker that creates simulations on short-lived (e.g. blocking-pool)
/// threads would otherwise see SUMO killed when such a thread retires.
fn spawn_tied(cmd: Command) -> io::Result<Child> {
    type Job = (Command, mpsc::Sender<io::Result<Child>>);
    static SPAWNER: OnceLock<Option<Mutex<mpsc::Sender<Job>>>> = OnceLock::new();
    let gone = || io::Error::other("the SUMO spawner thread could not be started or is gone");
    let spawner = SPAWNER.get_or_init(|| {
        let (tx, rx) = mpsc::channel::<Job>();
        thread::Builder::new()
            .name("sumo-spawner".into())
            .spawn(move || {
                for (mut cmd, reply) in rx {
                    tie_to_parent(&mut cmd);
                    let _ = reply.send(cmd.spawn());
                }
            })
            .ok()
            .map(|_| Mutex::new(tx))
    });
    let (tx, rx) = mpsc::channel();
    spawner
        .as_ref()
        .ok_or_else(gone)?
        .lock()
        .map_err(|_| gone())?
        .send((cmd, tx))
        .map_err(|_| gone())?;
    rx.recv().map_err(|_| gone())?
}

#[cfg(target_os = "linux")]
fn tie_to_parent(cmd: &mut Command) {
    use std::os::unix::process::CommandExt;
    let parent = std::process::id();
    // SAFETY: the closure runs in the forked child before exec and only
    // calls async-signal-safe functions (prctl, getppid, _exit).
    unsafe {
        cmd.pre_exec(move || {
            if libc::prctl(libc::PR_SET_PDEATHSIG, libc::SIGKILL, 0, 0, 0) != 0 {
                return Err(io::Error::last_os_error());
            }
            // The parent may have died between fork and prctl.
            if libc::getppid() as u32 != parent {
                libc::_exit(1);
            }
            Ok(())
        });
    }
}

#[cfg(not(target_os = "linux"))]
fn tie_to_parent(_cmd: &mut Command) {}
