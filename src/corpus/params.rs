//! What a corpus case is drawn as: its network layout, signals, lanes,
//! speeds and demand, from a seeded generator, and the arguments SUMO's
//! tools take for them.

use std::path::Path;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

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
    pub(super) fn netgenerate_args(&self, out: &Path) -> Vec<String> {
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
    pub(super) fn random_trips_args(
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

/// randomTrips' `--insertion-density` range the corpus draws from
/// (vehicles per hour and km of lane, log-uniform). At the upper end SUMO
/// itself gridlocks some random networks.
pub const DENSITY_RANGE: (f64, f64) = (30.0, 250.0);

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
}
