//! Traffic-light programs (SUMO's `MSTrafficLightLogic`): phase switching,
//! phase selection (the `phases` control mode) and what a link's signal
//! lets a vehicle do.

use common::model::TlLogic;

use super::actuated::Actuated;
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
    /// The program's traffic light id, for error messages.
    pub(super) id: String,
    /// Phase states as bytes, in program order.
    pub(super) states: Vec<Vec<u8>>,
    /// The phases' own durations, in ms.
    own_ms: Vec<i64>,
    /// Durations in force, in ms.
    pub(super) durations_ms: Vec<i64>,
    pub(super) current: usize,
    /// When the current phase began by its schedule, in ms of simulated
    /// time: the previous phase's scheduled end (SUMO's event times, which
    /// add durations exactly). Phases change at the step whose interval
    /// holds the scheduled time ([`TlState::due`]); the phase's elapsed
    /// time counts from here, so the `phases` guards do not depend on how
    /// a step rounds it.
    pub(super) phase_start_ms: i64,
    /// The simulation step, in ms.
    dt_ms: i64,
    /// Per program phase, whether it is a green the `phases` mode may
    /// select (`Phase::is_controlled`, as `common::phases::program::ProgramPhases`).
    pub(super) selectable: Vec<bool>,
    /// Once a green has been selected: the green phase to show (after the
    /// inter-phases now playing, if any) and hold. `None`: the program runs.
    pub(super) target: Option<usize>,
    /// Under selection, the states the inter-phases of the switch under way
    /// show instead of their own (`common::phases::program::yellowed`):
    /// (program phase, state).
    switch_states: Vec<(usize, Vec<u8>)>,
    /// An actuated program's loops and gap control; `None`: fixed-time.
    pub(super) actuated: Option<Box<Actuated>>,
}

impl TlState {
    /// `logic`'s program as it runs at `begin_ms` with steps of `dt_ms`.
    pub(super) fn start(logic: &TlLogic, begin_ms: i64, dt_ms: i64) -> TlState {
        let own_ms: Vec<i64> = logic.phases.iter().map(|p| to_ms(p.duration)).collect();
        let mut tl = TlState {
            id: logic.id.clone(),
            states: logic
                .phases
                .iter()
                .map(|p| p.state.as_bytes().to_vec())
                .collect(),
            durations_ms: own_ms.clone(),
            own_ms,
            current: 0,
            phase_start_ms: begin_ms,
            dt_ms,
            selectable: common::phases::program::selectable_phases(logic),
            target: None,
            switch_states: Vec::new(),
            actuated: None,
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

    /// Whether a change scheduled for `at_ms` happens in the step starting
    /// at `now_ms`: SUMO runs, at the start of each step, every event
    /// scheduled before the step's end (`MSEventControl::execute`:
    /// `time < execTime + DELTA_T`), so a phase whose scheduled end falls
    /// inside a step ends at that step's start.
    #[inline]
    fn due(&self, at_ms: i64, now_ms: i64) -> bool {
        at_ms < now_ms + self.dt_ms
    }

    /// Moves to phase `next`, scheduled to begin at `at_ms`.
    #[inline]
    fn enter(&mut self, next: usize, at_ms: i64) {
        self.current = next;
        self.phase_start_ms = at_ms;
    }

    /// Seconds of the current phase's schedule past at `now_ms` (0 while
    /// it shows ahead of its scheduled start, inside the step holding it).
    pub(super) fn elapsed_s(&self, now_ms: i64) -> f64 {
        (now_ms - self.phase_start_ms).max(0) as f64 / 1000.0
    }

    /// Switches toward green `phase` from `now_ms` on and holds it: a green
    /// shown now ends at once and the program phases after it up to the
    /// next green (its own yellow and red) play first; inter-phases already
    /// playing play on and lead to `phase` instead. `phase` must be
    /// selectable (the caller checks).
    pub(super) fn select(&mut self, phase: usize, now_ms: i64) {
        self.target = Some(phase);
        // The green the inter-phases shown now or next follow.
        let n = self.states.len();
        let from = (0..n)
            .map(|k| (self.current + n - k) % n)
            .find(|&p| self.selectable[p])
            .unwrap_or(self.current);
        if from != phase {
            let chain: Vec<usize> = (1..n)
                .map(|k| (from + k) % n)
                .take_while(|&q| !self.selectable[q])
                .collect();
            let own: Vec<&[u8]> = chain.iter().map(|&q| self.states[q].as_slice()).collect();
            let states =
                common::phases::program::yellowed(&self.states[from], &own, &self.states[phase]);
            self.switch_states = chain.into_iter().zip(states).collect();
        }
        if self.selectable[self.current] && self.current != phase {
            let next = self.after(self.current, phase);
            self.enter(next, now_ms);
            self.skip_empty(now_ms);
        }
    }

    /// The state shown now.
    #[inline]
    pub(super) fn state(&self) -> &[u8] {
        if !self.switch_states.is_empty() && !self.selectable[self.current] {
            if let Some((_, s)) = self.switch_states.iter().find(|(p, _)| *p == self.current) {
                return s;
            }
        }
        &self.states[self.current]
    }

    /// The phase shown after `phase` under selection: the next program
    /// phase while that is an inter-phase, else the selected green.
    fn after(&self, phase: usize, target: usize) -> usize {
        let next = (phase + 1) % self.states.len();
        if self.selectable[next] {
            target
        } else {
            next
        }
    }

    /// Under selection, ends every inter-phase whose own duration is over
    /// in the step at `now_ms` ([`TlState::due`]; zero-length ones at
    /// once); a selected green is held.
    fn skip_empty(&mut self, now_ms: i64) {
        let Some(target) = self.target else { return };
        // One pass over the program at most: its inter-phases lead to the target.
        for _ in 0..self.states.len() {
            if self.current == target {
                return;
            }
            let end = self.phase_start_ms + self.own_ms[self.current];
            if !self.due(end, now_ms) {
                return;
            }
            let next = self.after(self.current, target);
            self.enter(next, end);
        }
        self.current = target;
    }
}

impl MicroSim {
    pub(super) fn update_signals(&mut self, now_ms: i64) {
        self.update_actuated_loops(now_ms);
        for tl in &mut self.tls {
            if tl.target.is_some() {
                tl.skip_empty(now_ms);
                continue;
            }
            if let Some(a) = tl.actuated.as_mut() {
                // SUMO's trySwitch, whenever the last one said to decide again.
                let n = tl.states.len();
                let mut guard = n;
                while now_ms >= a.next_check_ms && guard > 0 {
                    let act = now_ms - tl.phase_start_ms;
                    match a.keep(tl.current, act, now_ms) {
                        Some(next) => {
                            a.next_check_ms = now_ms + next;
                            break;
                        }
                        None => {
                            tl.current = (tl.current + 1) % n;
                            tl.phase_start_ms = now_ms;
                            a.next_check_ms = now_ms + a.min_ms(tl.current);
                            guard -= 1;
                        }
                    }
                }
                continue;
            }
            // A phase shortened below its elapsed time ends now; zero-length phases are skipped.
            let mut guard = tl.durations_ms.len();
            while tl.due(tl.phase_start_ms + tl.durations_ms[tl.current], now_ms) && guard > 0 {
                let end = tl.phase_start_ms + tl.durations_ms[tl.current];
                tl.enter((tl.current + 1) % tl.durations_ms.len(), end);
                if tl.durations_ms[tl.current] > 0 {
                    guard = tl.durations_ms.len();
                } else {
                    guard -= 1;
                }
            }
        }
    }

    /// Notes, for every actuated light's loop, whether a vehicle is over
    /// it or passed it in the last step (SUMO's time since the last
    /// detection is then about 0).
    fn update_actuated_loops(&mut self, now_ms: i64) {
        let dt = self.dt;
        for tl in &mut self.tls {
            let Some(a) = tl.actuated.as_mut() else {
                continue;
            };
            for (k, l) in a.loops.iter().enumerate() {
                let hit = self.lane_veh[l.lane as usize].iter().any(|&v| {
                    let v = self.vehicles[v as usize].as_ref().expect("live");
                    v.pos - v.length - v.speed * dt <= l.pos && l.pos <= v.pos
                });
                if hit {
                    a.last_detect_ms[k] = now_ms;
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
        self.tls[link.tl as usize].state()[link.link_index as usize]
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
