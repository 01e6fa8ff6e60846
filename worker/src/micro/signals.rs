//! Traffic-light programs (SUMO's `MSTrafficLightLogic`): phase switching
//! and what a link's signal lets a vehicle do.

use super::krauss::Krauss;
use super::network::{Link, NONE};
use super::vehicle::Vehicle;
use super::MicroSim;

/// A vehicle whose front is this close to the stop line (m) has stopped
/// there: at an `s` link it may now go.
const STOP_LINE_REACHED: f64 = 1.0;

/// One traffic light's running program.
#[derive(Debug, Clone)]
pub(super) struct TlState {
    /// Phase states as bytes, in program order.
    pub(super) states: Vec<Vec<u8>>,
    /// The phases' own durations, in ms.
    pub(super) own_ms: Vec<i64>,
    /// Durations in force, in ms.
    pub(super) durations_ms: Vec<i64>,
    pub(super) current: usize,
    /// When the current phase began, in ms of simulated time.
    pub(super) phase_start_ms: i64,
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
