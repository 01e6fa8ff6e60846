//! One corpus case: its generation parameters, drawn from a seeded
//! generator, and the scenario folder SUMO's own tools make from them
//! (`netgenerate`, `netconvert`, `randomTrips.py` with `duarouter`).

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::Command;

use anyhow::{bail, Context, Result};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

use common::model::EdgeFunction;

/// The network's shape, as `netgenerate` builds it.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Layout {
    /// `--grid`: x × y junctions, fringe edges of `attach_length` m.
    Grid {
        x: u32,
        y: u32,
        x_length: f64,
        y_length: f64,
        attach_length: f64,
    },
    /// `--spider`: arms × circles junctions around a centre.
    Spider {
        arms: u32,
        circles: u32,
        radius: f64,
        omit_center: bool,
    },
    /// `--rand`: junctions added one by one at random distances.
    Random {
        iterations: u32,
        min_distance: f64,
        max_distance: f64,
        bidi_probability: f64,
        random_lanes: bool,
    },
}

/// Which junctions get traffic lights.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Signals {
    /// `-j traffic_light`: every junction.
    All,
    /// `-j traffic_light_right_on_red`: every junction, right turns on red
    /// after a stop.
    AllRightOnRed,
    /// `--tls.guess`: netconvert's heuristic (by the speeds coming in); the
    /// others become priority or right-before-left junctions.
    Guessed,
}

/// Everything a case is generated from. Drawn by [`CaseParams::draw`]; the
/// same seed and case number give the same parameters.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CaseParams {
    /// The corpus's seed and the case's number in it.
    pub seed: u64,
    pub case: u32,
    pub layout: Layout,
    /// Lanes per direction (`--default.lanenumber`).
    pub lanes: u32,
    /// Extra turning lanes before each junction (`--turn-lanes`), 0 for none.
    pub turn_lanes: u32,
    pub turn_lane_length: f64,
    pub signals: Signals,
    /// `--tls.layout`: `opposites` or `incoming`.
    pub tls_layout: &'static str,
    pub cycle_s: u32,
    /// Speed limit (m/s) and priority of local roads and of arterials; each
    /// straight line of roads is an arterial with `arterial_share`.
    pub local_speed: f64,
    pub arterial_speed: f64,
    pub local_priority: i32,
    pub arterial_priority: i32,
    pub arterial_share: f64,
    /// randomTrips' `--insertion-density`: vehicles per hour and km of lane.
    pub insertion_density: f64,
    /// randomTrips' `--fringe-factor`: how much likelier trips start and end
    /// at the network's fringe.
    pub fringe_factor: f64,
    /// randomTrips' `--min-distance` in m.
    pub min_distance: f64,
    /// Trips depart on the best lane at the lane's maximum speed instead of
    /// SUMO's defaults.
    pub depart_best: bool,
    pub net_seed: u32,
    pub trip_seed: u32,
    /// Demand (and simulation) from 0 to this, in s.
    pub horizon_s: f64,
}

const LOCAL_SPEEDS: [f64; 3] = [8.33, 11.11, 13.89];
const ARTERIAL_SPEEDS: [f64; 3] = [13.89, 16.67, 19.44];

impl CaseParams {
    /// The parameters of case `case` of the corpus of seed `seed`: stream
    /// `case` of a generator seeded with `seed`, so that a case does not
    /// depend on how many come before it.
    pub fn draw(seed: u64, case: u32, horizon_s: f64) -> CaseParams {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        rng.set_stream(u64::from(case));
        let round = |v: f64| (v * 10.0).round() / 10.0;
        let layout = match rng.gen_range(0..20) {
            0..=7 => Layout::Grid {
                x: rng.gen_range(2..=5),
                y: rng.gen_range(2..=5),
                x_length: round(rng.gen_range(80.0..250.0)),
                y_length: round(rng.gen_range(80.0..250.0)),
                attach_length: round(rng.gen_range(60.0..200.0)),
            },
            8..=12 => Layout::Spider {
                arms: rng.gen_range(3..=6),
                circles: rng.gen_range(1..=3),
                radius: round(rng.gen_range(80.0..200.0)),
                omit_center: rng.gen_bool(0.3),
            },
            _ => {
                let min_distance = round(rng.gen_range(60.0..120.0));
                Layout::Random {
                    iterations: rng.gen_range(10..=40),
                    min_distance,
                    max_distance: round(min_distance + rng.gen_range(80.0..200.0)),
                    bidi_probability: f64::from(rng.gen_range(6..=10)) / 10.0,
                    random_lanes: rng.gen_bool(0.5),
                }
            }
        };
        let lanes = rng.gen_range(1..=3);
        let turn_lanes = match rng.gen_range(0..20) {
            0..=9 => 0,
            10..=16 => 1,
            _ => 2,
        };
        let turn_lane_length = round(rng.gen_range(20.0..60.0));
        let signals = match rng.gen_range(0..10) {
            0..=4 => Signals::All,
            5 => Signals::AllRightOnRed,
            _ => Signals::Guessed,
        };
        let tls_layout = if rng.gen_bool(0.7) {
            "opposites"
        } else {
            "incoming"
        };
        let cycle_s = 10 * rng.gen_range(6..=12);
        let local_speed = LOCAL_SPEEDS[rng.gen_range(0..3)];
        let arterial_speed = ARTERIAL_SPEEDS[rng.gen_range(0..3)];
        let arterial_priority = rng.gen_range(2..=4);
        let arterial_share = f64::from(rng.gen_range(0..=5)) / 10.0;
        // Log-uniform from light traffic to about saturation.
        let insertion_density = round(
            (DENSITY_RANGE.0.ln() + rng.gen::<f64>() * (DENSITY_RANGE.1 / DENSITY_RANGE.0).ln())
                .exp(),
        );
        let fringe_factor = round((rng.gen::<f64>() * 100f64.ln()).exp());
        let min_distance = round(rng.gen_range(0.0..300.0));
        let depart_best = rng.gen_bool(0.5);
        CaseParams {
            seed,
            case,
            layout,
            lanes,
            turn_lanes,
            turn_lane_length,
            signals,
            tls_layout,
            cycle_s,
            local_speed,
            arterial_speed,
            local_priority: 1,
            arterial_priority,
            arterial_share,
            insertion_density,
            fringe_factor,
            min_distance,
            depart_best,
            // SUMO's tools take a non-negative 32-bit signed seed.
            net_seed: rng.gen_range(0..i32::MAX as u32),
            trip_seed: rng.gen_range(0..i32::MAX as u32),
            horizon_s,
        }
    }

    /// A short name for progress lines and the report.
    pub fn label(&self) -> String {
        let shape = match &self.layout {
            Layout::Grid { x, y, .. } => format!("grid {x}x{y}"),
            Layout::Spider { arms, circles, .. } => format!("spider {arms}x{circles}"),
            Layout::Random { iterations, .. } => format!("random {iterations}"),
        };
        let signals = match self.signals {
            Signals::All => "all tls",
            Signals::AllRightOnRed => "all tls, right on red",
            Signals::Guessed => "guessed tls",
        };
        let turn = if self.turn_lanes > 0 {
            format!(" +{} turn", self.turn_lanes)
        } else {
            String::new()
        };
        format!(
            "{shape}, {} lane{}{turn}, {signals}, {:.0} veh/h/lane-km",
            self.lanes,
            if self.lanes == 1 { "" } else { "s" },
            self.insertion_density
        )
    }

    /// netgenerate's options for this case, writing `out`.
    fn netgenerate_args(&self, out: &Path) -> Vec<String> {
        let mut a: Vec<String> = Vec::new();
        let mut opt = |k: &str, v: String| {
            a.push(format!("--{k}"));
            a.push(v);
        };
        match &self.layout {
            Layout::Grid {
                x,
                y,
                x_length,
                y_length,
                attach_length,
            } => {
                opt("grid", "true".into());
                opt("grid.x-number", x.to_string());
                opt("grid.y-number", y.to_string());
                opt("grid.x-length", x_length.to_string());
                opt("grid.y-length", y_length.to_string());
                opt("grid.attach-length", attach_length.to_string());
            }
            Layout::Spider {
                arms,
                circles,
                radius,
                omit_center,
            } => {
                opt("spider", "true".into());
                opt("spider.arm-number", arms.to_string());
                opt("spider.circle-number", circles.to_string());
                opt("spider.space-radius", radius.to_string());
                opt("spider.omit-center", omit_center.to_string());
            }
            Layout::Random {
                iterations,
                min_distance,
                max_distance,
                bidi_probability,
                random_lanes,
            } => {
                opt("rand", "true".into());
                opt("rand.iterations", iterations.to_string());
                opt("rand.min-distance", min_distance.to_string());
                opt("rand.max-distance", max_distance.to_string());
                opt("rand.bidi-probability", bidi_probability.to_string());
                opt("rand.random-lanenumber", random_lanes.to_string());
            }
        }
        opt("default.lanenumber", self.lanes.to_string());
        opt("default.speed", self.local_speed.to_string());
        opt("default.priority", self.local_priority.to_string());
        if self.turn_lanes > 0 {
            opt("turn-lanes", self.turn_lanes.to_string());
            opt("turn-lanes.length", self.turn_lane_length.to_string());
        }
        match self.signals {
            Signals::All => opt("default-junction-type", "traffic_light".into()),
            Signals::AllRightOnRed => {
                opt("default-junction-type", "traffic_light_right_on_red".into())
            }
            Signals::Guessed => opt("tls.guess", "true".into()),
        }
        opt("tls.layout", self.tls_layout.into());
        opt("tls.cycle.time", self.cycle_s.to_string());
        opt("seed", self.net_seed.to_string());
        opt("output-file", out.display().to_string());
        a
    }

    /// randomTrips' options for this case on `net`, writing routes to `routes`.
    fn random_trips_args(
        &self,
        net: &Path,
        trips: &Path,
        routes: &Path,
        min_distance: f64,
    ) -> Vec<String> {
        let mut a: Vec<String> = [
            "-n",
            &net.display().to_string(),
            "-o",
            &trips.display().to_string(),
            "-r",
            &routes.display().to_string(),
            "--begin",
            "0",
            "--end",
            &self.horizon_s.to_string(),
            "--insertion-density",
            &self.insertion_density.to_string(),
            "--fringe-factor",
            &self.fringe_factor.to_string(),
            "--min-distance",
            &min_distance.to_string(),
            "--seed",
            &self.trip_seed.to_string(),
            "--prefix",
            "t",
        ]
        .map(String::from)
        .to_vec();
        if self.depart_best {
            a.push("--trip-attributes".into());
            a.push("departLane=\"best\" departSpeed=\"max\"".into());
        }
        a
    }
}

/// How often a case's minimum trip distance is halved when randomTrips
/// finds no trip that long on its network.
const MIN_DISTANCE_RETRIES: u32 = 3;

/// randomTrips' `--insertion-density` range the corpus draws from
/// (vehicles per hour and km of lane, log-uniform). At the upper end SUMO
/// itself gridlocks some random networks.
pub const DENSITY_RANGE: (f64, f64) = (30.0, 250.0);

/// Where SUMO's generators are: the binaries beside the `sumo` that
/// greenwave runs (the eclipse-sumo wheel's `sumo/bin`), its `SUMO_HOME`
/// with `tools/randomTrips.py`, and a Python that has `sumolib`.
#[derive(Debug, Clone)]
pub struct Tools {
    pub netgenerate: PathBuf,
    pub netconvert: PathBuf,
    pub python: PathBuf,
    pub random_trips: PathBuf,
    pub sumo_home: PathBuf,
    /// The first line of `sumo --version`, for the report.
    pub version: String,
}

impl Tools {
    pub fn find() -> Result<Tools> {
        let launcher = worker::sumo::find_sumo()
            .map_err(|e| anyhow::anyhow!("{e}"))
            .context(
                "the corpus needs Eclipse SUMO's tools; install them with scripts/setup-sumo",
            )?;
        let real = worker::sumo::SumoBinary::at(&launcher).path().to_path_buf();
        let bin = real.parent().map(Path::to_path_buf).unwrap_or_default();
        let sumo_home = match std::env::var_os("SUMO_HOME").filter(|h| !h.is_empty()) {
            Some(h) => PathBuf::from(h),
            None => bin.parent().map(Path::to_path_buf).unwrap_or_default(),
        };
        let binary = |name: &str| -> Result<PathBuf> {
            let p = bin.join(name);
            if p.is_file() {
                Ok(p)
            } else {
                bail!(
                    "{} does not exist: SUMO's `{name}` should sit beside {}; install SUMO with scripts/setup-sumo",
                    p.display(),
                    real.display()
                )
            }
        };
        let random_trips = sumo_home.join("tools/randomTrips.py");
        if !random_trips.is_file() {
            bail!(
                "{} does not exist: expected SUMO_HOME ({}) to hold SUMO's tools; set SUMO_HOME or install SUMO with scripts/setup-sumo",
                random_trips.display(),
                sumo_home.display()
            );
        }
        let venv_python = launcher.parent().map(|d| d.join("python"));
        let python = match venv_python {
            Some(p) if p.is_file() => p,
            _ => PathBuf::from("python3"),
        };
        let version = Command::new(&real)
            .arg("--version")
            .env("SUMO_HOME", &sumo_home)
            .output()
            .map(|o| {
                String::from_utf8_lossy(&o.stdout)
                    .lines()
                    .next()
                    .unwrap_or_default()
                    .trim()
                    .to_string()
            })
            .unwrap_or_default();
        Ok(Tools {
            version,
            netgenerate: binary("netgenerate")?,
            netconvert: binary("netconvert")?,
            python,
            random_trips,
            sumo_home,
        })
    }

    /// Runs one tool; on failure the error names the tool, its command line
    /// and the end of what it printed.
    fn run(&self, program: &Path, args: &[String], log: &Path) -> Result<()> {
        let out = Command::new(program)
            .args(args)
            .env("SUMO_HOME", &self.sumo_home)
            .output()
            .with_context(|| format!("cannot start {}", program.display()))?;
        let mut text = String::from_utf8_lossy(&out.stdout).into_owned();
        text.push_str(&String::from_utf8_lossy(&out.stderr));
        std::fs::write(log, &text).with_context(|| format!("writing {}", log.display()))?;
        if !out.status.success() {
            let lines: Vec<&str> = text.lines().collect();
            let tail = &lines[lines.len().saturating_sub(6)..];
            bail!(
                "{} failed ({}): {}\n  command: {} {}",
                program.file_name().unwrap_or_default().to_string_lossy(),
                out.status,
                tail.join(" | "),
                program.display(),
                args.join(" ")
            );
        }
        Ok(())
    }
}

/// The files of a generated case, relative to its folder.
pub const NET_FILE: &str = "case.net.xml";
pub const ROUTE_FILE: &str = "case.rou.xml";

/// Which step of generating a case failed, for the report's error kinds.
#[derive(Debug)]
pub struct GenerationError {
    pub step: &'static str,
    pub error: anyhow::Error,
}

/// Makes the scenario folder `dir` for `params`: network, routes,
/// `scenario.toml` and `params.json` (the parameters and the commands
/// that made the files); the tools' own output goes to `dir/build/`.
pub fn generate(tools: &Tools, params: &CaseParams, dir: &Path) -> Result<(), GenerationError> {
    let fail = |step: &'static str| move |error: anyhow::Error| GenerationError { step, error };
    let build = dir.join("build");
    std::fs::create_dir_all(&build)
        .with_context(|| format!("creating {}", build.display()))
        .map_err(fail("folder"))?;
    let raw = build.join("netgenerate.net.xml");
    let gen_args = params.netgenerate_args(&raw);
    tools
        .run(
            &tools.netgenerate,
            &gen_args,
            &build.join("netgenerate.log"),
        )
        .map_err(fail("netgenerate"))?;

    // Speeds and priorities by road class: netgenerate gives every road the
    // same, so the arterials are set afterwards and netconvert recomputes
    // right of way with them.
    let patch = build.join("classes.edg.xml");
    write_road_classes(params, &raw, &patch).map_err(fail("road classes"))?;
    let net = dir.join(NET_FILE);
    let convert_args: Vec<String> = [
        "--sumo-net-file",
        &raw.display().to_string(),
        "--edge-files",
        &patch.display().to_string(),
        "--output-file",
        &net.display().to_string(),
    ]
    .map(String::from)
    .to_vec();
    tools
        .run(
            &tools.netconvert,
            &convert_args,
            &build.join("netconvert.log"),
        )
        .map_err(fail("netconvert"))?;

    let trips = build.join("trips.xml");
    let routes = build.join("routes.rou.xml");
    // A small network may have no pair of edges as far apart as the drawn
    // minimum trip distance: then that distance is halved (at most
    // `MIN_DISTANCE_RETRIES` times, the value used is in params.json).
    let mut min_distance = params.min_distance;
    let mut attempt = 0;
    let (trip_args, text) = loop {
        let mut trip_args = vec![tools.random_trips.display().to_string()];
        trip_args.extend(params.random_trips_args(&net, &trips, &routes, min_distance));
        tools
            .run(&tools.python, &trip_args, &build.join("randomTrips.log"))
            .map_err(fail("randomTrips"))?;
        let text = std::fs::read_to_string(&routes)
            .with_context(|| format!("randomTrips wrote no route file {}", routes.display()))
            .map_err(fail("randomTrips"))?;
        if text.contains("<vehicle") {
            break (trip_args, text);
        }
        if attempt == MIN_DISTANCE_RETRIES {
            return Err(fail("randomTrips")(anyhow::anyhow!(
                "{}: no vehicle could be routed on the network (randomTrips/duarouter kept none, \
                 minimum trip distance down to {min_distance} m)",
                routes.display()
            )));
        }
        attempt += 1;
        min_distance = (min_distance / 2.0).floor();
    };
    std::fs::write(dir.join(ROUTE_FILE), text)
        .with_context(|| format!("writing {}", dir.join(ROUTE_FILE).display()))
        .map_err(fail("folder"))?;

    let toml = format!(
        "# Generated by `greenwave compare --corpus`: case {}, {}\n\
         name = \"corpus-{}-case-{:02}\"\n\
         begin = 0.0\n\
         end = {:.1}\n\
         net_file = \"{NET_FILE}\"\n\
         route_files = [\"{ROUTE_FILE}\"]\n",
        params.case,
        params.label(),
        params.seed,
        params.case,
        params.horizon_s
    );
    let record = serde_json::json!({
        "params": params,
        "min_distance_used": min_distance,
        "commands": {
            "netgenerate": command_line(&tools.netgenerate, &gen_args),
            "netconvert": command_line(&tools.netconvert, &convert_args),
            "randomTrips": command_line(&tools.python, &trip_args),
        },
    });
    std::fs::write(dir.join(common::scenario::SCENARIO_TOML), toml)
        .and_then(|()| {
            std::fs::write(
                dir.join("params.json"),
                serde_json::to_string_pretty(&record).unwrap_or_default(),
            )
        })
        .with_context(|| format!("writing {}", dir.display()))
        .map_err(fail("folder"))?;
    Ok(())
}

fn command_line(program: &Path, args: &[String]) -> String {
    let quote = |a: &String| {
        if a.contains([' ', '"']) {
            format!("'{a}'")
        } else {
            a.clone()
        }
    };
    std::iter::once(program.display().to_string())
        .chain(args.iter().map(quote))
        .collect::<Vec<_>>()
        .join(" ")
}

/// Writes a netconvert edge file that makes roads arterials, by straight
/// line: every edge on a line (a grid's row or column, a spider's arm
/// through the centre, the two directions of a road) gets its line's class,
/// drawn with probability `arterial_share` from the case's network seed.
fn write_road_classes(params: &CaseParams, raw: &Path, out: &Path) -> Result<()> {
    let net = common::sumo::net::read_net(raw)?;
    let position: HashMap<&str, (f64, f64)> = net
        .junctions
        .iter()
        .map(|j| (j.id.as_str(), (j.x, j.y)))
        .collect();
    let mut keys: Vec<((i64, i64), &str)> = Vec::new();
    for e in net
        .edges
        .iter()
        .filter(|e| e.function == EdgeFunction::Normal)
    {
        let (Some(a), Some(b)) = (
            e.from.as_deref().and_then(|j| position.get(j)),
            e.to.as_deref().and_then(|j| position.get(j)),
        ) else {
            continue;
        };
        keys.push((line_key(*a, *b), &e.id));
    }
    // Drawn in a fixed order, so that the classes depend on the seed only.
    let mut lines: Vec<(i64, i64)> = keys.iter().map(|(k, _)| *k).collect();
    lines.sort_unstable();
    lines.dedup();
    let mut rng = ChaCha8Rng::seed_from_u64(u64::from(params.net_seed));
    let class: HashMap<(i64, i64), bool> = lines
        .into_iter()
        .map(|line| (line, rng.gen_bool(params.arterial_share)))
        .collect();
    let mut xml = String::from("<edges>\n");
    for (key, id) in keys {
        let (speed, priority) = if class[&key] {
            (params.arterial_speed, params.arterial_priority)
        } else {
            (params.local_speed, params.local_priority)
        };
        xml.push_str(&format!(
            "    <edge id=\"{id}\" speed=\"{speed}\" priority=\"{priority}\"/>\n"
        ));
    }
    xml.push_str("</edges>\n");
    std::fs::write(out, xml).with_context(|| format!("writing {}", out.display()))
}

/// The straight line through two points, the same for both directions:
/// its direction in degrees modulo 180 and its distance from the origin,
/// both rounded to whole units.
fn line_key(a: (f64, f64), b: (f64, f64)) -> (i64, i64) {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let mut angle = dy.atan2(dx).to_degrees();
    if angle < 0.0 {
        angle += 180.0;
    }
    if angle >= 179.5 {
        angle -= 180.0;
    }
    let t = angle.to_radians();
    // Signed distance of the line from the origin along its normal.
    let offset = a.0 * -t.sin() + a.1 * t.cos();
    (angle.round() as i64, offset.round() as i64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_seed_same_parameters_other_seeds_differ() {
        // Without the seed itself, which differs by construction.
        let draw = |seed: u64, case: u32| CaseParams {
            seed: 0,
            ..CaseParams::draw(seed, case, 3600.0)
        };
        let a: Vec<CaseParams> = (0..12).map(|c| draw(42, c)).collect();
        let b: Vec<CaseParams> = (0..12).map(|c| draw(42, c)).collect();
        assert_eq!(a, b);
        let other: Vec<CaseParams> = (0..12).map(|c| draw(43, c)).collect();
        assert!(
            a.iter().zip(&other).all(|(x, y)| x != y),
            "{a:?}\n{other:?}"
        );
        // Cases of one corpus differ from each other too.
        assert!(a.windows(2).all(|w| w[0] != w[1]));
        // A case does not depend on how many cases come before it.
        assert_eq!(draw(42, 7), a[7]);
        assert_eq!(CaseParams::draw(42, 7, 3600.0).seed, 42);
    }

    #[test]
    fn parameters_stay_in_their_ranges_and_cover_the_kinds() {
        let all: Vec<CaseParams> = (0..200)
            .map(|c| CaseParams::draw(c as u64 * 7919, c, 1800.0))
            .collect();
        for p in &all {
            assert!((1..=3).contains(&p.lanes), "{p:?}");
            assert!(p.turn_lanes <= 2);
            assert!((60..=120).contains(&p.cycle_s));
            assert!(p.insertion_density >= DENSITY_RANGE.0 - 0.1);
            assert!(p.insertion_density <= DENSITY_RANGE.1 + 0.1);
            assert!((1.0..=100.0).contains(&p.fringe_factor));
            assert!(p.arterial_speed >= p.local_speed);
            assert_eq!(p.horizon_s, 1800.0);
        }
        let has = |f: &dyn Fn(&CaseParams) -> bool| all.iter().any(f);
        assert!(has(&|p| matches!(p.layout, Layout::Grid { .. })));
        assert!(has(&|p| matches!(p.layout, Layout::Spider { .. })));
        assert!(has(&|p| matches!(p.layout, Layout::Random { .. })));
        for s in [Signals::All, Signals::AllRightOnRed, Signals::Guessed] {
            assert!(has(&|p| p.signals == s), "{s:?}");
        }
        for lanes in 1..=3 {
            assert!(has(&|p| p.lanes == lanes));
        }
        assert!(has(&|p| p.turn_lanes > 0) && has(&|p| p.turn_lanes == 0));
    }

    #[test]
    fn a_network_smaller_than_the_drawn_trip_distance_still_gets_trips() {
        // Case 6 of seed 26618: a spider of 3 arms and one circle of radius
        // 89 m, minimum trip distance drawn 168.9 m, farther than any two
        // of its edges lie apart: randomTrips finds no trip at that value.
        let tools = match Tools::find() {
            Ok(t) => t,
            Err(e) if std::env::var("CI").is_ok_and(|v| v == "true") => {
                panic!("SUMO's tools are not installed (CI=true): {e:#}")
            }
            Err(e) => {
                eprintln!("skipping: SUMO's tools are not installed ({e:#})");
                return;
            }
        };
        let params = CaseParams::draw(26618, 6, 600.0);
        assert!(
            matches!(
                params.layout,
                Layout::Spider {
                    arms: 3,
                    circles: 1,
                    ..
                }
            ),
            "{params:?}"
        );
        assert!(params.min_distance > 160.0, "{params:?}");
        let dir = tempfile::tempdir().unwrap();
        generate(&tools, &params, dir.path()).unwrap();
        let routes = std::fs::read_to_string(dir.path().join(ROUTE_FILE)).unwrap();
        assert!(routes.matches("<vehicle").count() > 10);
        let record: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(dir.path().join("params.json")).unwrap())
                .unwrap();
        let used = record["min_distance_used"].as_f64().unwrap();
        assert!(used < params.min_distance, "{record}");
    }

    #[test]
    fn both_directions_and_collinear_pieces_share_a_line() {
        let k = line_key((0.0, 100.0), (200.0, 100.0));
        assert_eq!(k, line_key((200.0, 100.0), (0.0, 100.0)));
        assert_eq!(k, line_key((200.0, 100.0), (400.0, 100.0)));
        assert_ne!(k, line_key((0.0, 300.0), (200.0, 300.0)));
        let v = line_key((50.0, 0.0), (50.0, 200.0));
        assert_eq!(v, line_key((50.0, 400.0), (50.0, 200.0)));
        assert_ne!(v, k);
        // A spider's arm on both sides of the centre is one line.
        assert_eq!(
            line_key((-100.0, -100.0), (0.0, 0.0)),
            line_key((0.0, 0.0), (100.0, 100.0))
        );
    }
}
