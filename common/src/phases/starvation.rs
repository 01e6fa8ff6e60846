//! The starvation bound of the `phases` mode (`--max-red`), as real
//! controllers bound a movement's red (a "max-out" the other way round): a
//! link with a vehicle on its lane's detector that has had no green for
//! `max_red` seconds is served next. At a decision where some link is
//! overdue, only the greens giving the longest-waiting one green stay
//! allowed (when min green lets the junction switch at all); a controller
//! or a learner picks among them as among any allowed greens, and a choice
//! outside them falls to the first of them after the current green
//! ([`pick_allowed`]).
//!
//! Only links that some selectable green serves are tracked: a link no
//! green gives green cannot be served by a decision. A link counts as
//! served while a green showing it is shown, read at each decision, so the
//! bound holds to within one decision interval plus the inter-phases of
//! the switch that serves it. The scenario's own program is never bounded:
//! a junction that no decision has taken over runs its program as it is.

use super::pressure::JunctionReadings;
use super::program::ProgramPhases;

/// When each link of one junction last had green.
#[derive(Debug, Clone, PartialEq)]
pub struct RedClock {
    /// By link index: the time it was last seen green, `NAN` for a link
    /// that no selectable green serves.
    served: Vec<f64>,
}

/// Slack for comparing times that are sums of simulation steps.
const TIME_EPS: f64 = 1e-9;

impl RedClock {
    /// Every link the program's greens serve, as served at `now` (the
    /// episode's start: nothing is overdue before `max_red` has passed).
    pub fn new(program: &ProgramPhases, now: f64) -> RedClock {
        let n = program
            .greens
            .iter()
            .flat_map(|g| g.movements.iter().map(|m| m.link_index as usize + 1))
            .max()
            .unwrap_or(0);
        let mut served = vec![f64::NAN; n];
        for m in program.greens.iter().flat_map(|g| &g.movements) {
            served[m.link_index as usize] = now;
        }
        RedClock { served }
    }

    /// Records that green `green` of `program` is shown at `now`.
    pub fn shown(&mut self, program: &ProgramPhases, green: usize, now: f64) {
        if let Some(g) = program.greens.get(green) {
            for m in &g.movements {
                self.served[m.link_index as usize] = now;
            }
        }
    }

    /// The link that has waited longest at `now` among those red for at
    /// least `max_red` s with a vehicle on their lane's detector (halting
    /// or approaching), with the time it was last served; `None` when no
    /// link is overdue. Ties go to the lowest link index.
    pub fn overdue(
        &self,
        program: &ProgramPhases,
        readings: &JunctionReadings,
        now: f64,
        max_red: f64,
    ) -> Option<(u32, f64)> {
        let mut worst: Option<(u32, f64)> = None;
        for m in program.greens.iter().flat_map(|g| &g.movements) {
            let since = self.served[m.link_index as usize];
            if now - since + TIME_EPS < max_red {
                continue;
            }
            let demand = readings
                .incoming
                .get(&m.from_lane)
                .is_some_and(|r| r.halting + r.approaching > 0);
            if demand && worst.is_none_or(|(l, s)| since < s || (since == s && m.link_index < l)) {
                worst = Some((m.link_index, since));
            }
        }
        worst
    }

    /// Narrows `allowed` (one flag per green, from the min/max-green
    /// guards) to the greens serving the overdue link, if there is one and
    /// any of those is allowed; returns the link it narrowed for.
    pub fn restrict(
        &self,
        program: &ProgramPhases,
        readings: &JunctionReadings,
        now: f64,
        max_red: f64,
        allowed: &mut [bool],
    ) -> Option<u32> {
        let (link, _) = self.overdue(program, readings, now, max_red)?;
        let serves: Vec<bool> = program
            .greens
            .iter()
            .map(|g| g.movements.iter().any(|m| m.link_index == link))
            .collect();
        let narrowed: Vec<bool> = allowed.iter().zip(&serves).map(|(a, s)| *a && *s).collect();
        if !narrowed.iter().any(|&a| a) {
            return None;
        }
        allowed.copy_from_slice(&narrowed);
        Some(link)
    }
}

/// The green a decision for `wanted` results in, given the greens the
/// guards allow now: `wanted` if allowed, else the first allowed green from
/// `current` on in program order (so `current` itself while min green
/// holds it, the next one when max green ends it), else `current`.
pub fn pick_allowed(allowed: &[bool], current: usize, wanted: usize) -> usize {
    if allowed.get(wanted).copied().unwrap_or(false) {
        return wanted;
    }
    let n = allowed.len();
    (0..n)
        .map(|k| (current + k) % n)
        .find(|&g| allowed[g])
        .unwrap_or(current)
}
