//! A vehicle's own state and its random stream: what a vehicle carries from
//! insertion to arrival, independent of the lane it is on.

use super::krauss::Krauss;
use super::MicroSim;

/// One vehicle on the network.
#[derive(Debug, Clone)]
pub(super) struct Vehicle {
    /// Front position along the current lane, in m.
    pub(super) pos: f64,
    /// Speed in m/s.
    pub(super) speed: f64,
    /// Current lane (index into `Network::lanes`).
    pub(super) lane: u32,
    /// Link the vehicle will take out of its current normal lane, or through
    /// which it is driving while on internal lanes; `NONE` on a lane without
    /// a link to the next route edge (it must change lanes).
    pub(super) link: u32,
    /// On internal lanes: position in the link's lane chain.
    pub(super) chain: u8,
    /// Lane the vehicle's front left last; its back may still cover a
    /// detector near that lane's end.
    pub(super) prev_lane: u32,
    /// The route: `routes[route_start..route_start + route_len]`.
    pub(super) route_start: u32,
    pub(super) route_len: u32,
    /// Index of the current edge in the route.
    pub(super) route_idx: u32,
    pub(super) cf: Krauss,
    pub(super) length: f64,
    pub(super) min_gap: f64,
    /// The type's top speed.
    pub(super) type_max: f64,
    /// Multiplier of lane speed limits, drawn once.
    pub(super) speed_factor: f64,
    /// The vehicle's own random stream (SplitMix64 state).
    pub(super) rng: u64,
    /// Index into the engine's departures.
    pub(super) departure: u32,
    /// Actual insertion time, in s.
    pub(super) depart: f64,
    /// SUMO's `timeLoss`: time lost driving below the vehicle's ideal speed.
    pub(super) time_loss: f64,
    /// `route_reach` of the current (normal) lane, kept from when the vehicle
    /// came onto it: lane choice asks for it every step.
    pub(super) reach: f64,
    /// The same for the lanes to the right and to the left of it (negative
    /// infinity where there is none), and the most over all other lanes of
    /// its edge: they stay fixed while the vehicle is on this lane.
    pub(super) reach_side: [f64; 2],
    pub(super) reach_other: f64,
    /// SUMO's `waitingTime`: how long the vehicle has stood without a break
    /// (speed at most `HALTING_SPEED`), in ms; what teleporting counts.
    pub(super) waiting_ms: i64,
    /// Accumulated wish to change lanes for speed: positive toward the
    /// left neighbour, negative toward the right (see `SPEED_GAIN_THRESHOLD`).
    pub(super) speed_gain: f64,
}

/// SUMO's `SUMO_const_haltingSpeed`: a vehicle at most this fast (m/s) stands.
pub(super) const HALTING_SPEED: f64 = 0.1;

/// SUMO's `POSITION_EPS`, in m: the least a driver keeps to a stop line, and
/// the margin a teleported vehicle returns with.
pub(super) const POSITION_EPS: f64 = 0.1;

impl Vehicle {
    #[inline]
    pub(super) fn brutto(&self) -> f64 {
        self.length + self.min_gap
    }
}

pub(super) fn splitmix(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

#[inline]
pub(super) fn uniform(state: &mut u64) -> f64 {
    (splitmix(state) >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
}

/// A standard normal draw (Box–Muller) from a vehicle's stream.
pub(super) fn normal(state: &mut u64) -> f64 {
    let u1 = uniform(state).max(f64::MIN_POSITIVE);
    let u2 = uniform(state);
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

impl MicroSim {
    /// The vehicle's speed limit on a lane (SUMO's `getVehicleMaxSpeed`).
    #[inline]
    pub(super) fn lane_max(&self, v: &Vehicle, lane: u32) -> f64 {
        (self.net.lanes[lane as usize].speed * v.speed_factor).min(v.type_max)
    }
}
