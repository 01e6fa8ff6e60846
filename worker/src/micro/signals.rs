//! Traffic-light programs (SUMO's `MSTrafficLightLogic`): phase switching
//! and what a link's signal lets a vehicle do.

use common::model::TlLogic;

use super::krauss::Krauss;
use super::network::{Link, NONE};
use super::vehicle::Vehicle;
use super::{to_ms, MicroSim};

/// A vehicle whose front is this close to the stop line (m) has stopped
/// there: at an `s` link it may now go.
const STOP_LINE_REACHED: f64 = 1.0;

/// One traffic light's running program.
#[derive(Debug, Clone)]
pub(super) struct TlState {
    /// Phase states as bytes, in program order.
    pub(super) states: Vec<Vec<u8>>,
    /// The phases' own durations, in ms.
    own_ms: Vec<i64>,
    /// Durations in force, in ms.
    pub(super) durations_ms: Vec<i64>,
    current: usize,
    /// When the current phase began, in ms of simulated time.
    phase_start_ms: i64,
}

impl TlState {
    /// `logic`'s program as it runs at `begin_ms`.
    pub(super) fn start(logic: &TlLogic, begin_ms: i64) -> TlState {
        let own_ms: Vec<i64> = logic.phases.iter().map(|p| to_ms(p.duration)).collect();
        let mut tl = TlState {
            states: logic
                .phases
                .iter()
                .map(|p| p.state.as_bytes().to_vec())
                .collect(),
            durations_ms: own_ms.clone(),
            own_ms,
            current: 0,
            phase_start_ms: begin_ms,
        };
        // SUMO runs the program in advance by (begin - offset) mod cycle.
        let cycle: i64 = tl.own_ms.iter().sum();
        if cycle > 0 {
            let mut advance = (begin_ms - to_ms(logic.offset)).rem_euclid(cycle);
            while advance >= tl.own_ms[tl.current] {
                advance -= tl.own_ms[tl.current];
                tl.current = (tl.current + 1) % tl.own_ms.len();
            }
            tl.phase_start_ms = begin_ms - advance;
        }
        tl
    }
}

impl MicroSim {
    pub(super) fn update_signals(&mut self, now_ms: i64) {
        for tl in &mut self.tls {
            // A phase shortened below its elapsed time ends now; zero-length phases are skipped.
            let mut guard = tl.durations_ms.len();
            while now_ms >= tl.phase_start_ms + tl.durations_ms[tl.current] && guard > 0 {
                tl.phase_start_ms = (tl.phase_start_ms + tl.durations_ms[tl.current]).min(now_ms);
                tl.current = (tl.current + 1) % tl.durations_ms.len();
                if tl.durations_ms[tl.current] > 0 {
                    guard = tl.durations_ms.len();
                } else {
                    guard -= 1;
                }
            }
        }
    }

    /// The signal letter a link shows now.
    #[inline]
    pub(super) fn signal(&self, link: &Link) -> u8 {
        if link.tl == NONE {
            return link.state;
        }
        let tl = &self.tls[link.tl as usize];
        tl.states[tl.current][link.link_index as usize]
    }

    /// Whether `link`'s signal lets a vehicle `dist` before its stop line go
    /// (ignoring right of way): red never, yellow only when it cannot stop
    /// comfortably, SUMO's `s` (right turn on red) once stopped at the line.
    #[inline]
    pub(super) fn signal_lets_go(&self, veh: &Vehicle, link: &Link, dist: f64) -> bool {
        match self.signal(link) {
            b'r' | b'u' => false,
            b's' => dist < STOP_LINE_REACHED,
            b'y' | b'Y' => Krauss::brake_gap(veh.speed, veh.cf.decel, self.dt) > dist,
            _ => true,
        }
    }
}
