//! The SUMO options greenwave takes from a scenario, beyond the files,
//! times and seed the SUMO backend always passes, and how `compare` states
//! them.

use serde_json::{json, Value};

use common::model::Scenario;
use worker::sumo::SumoOptions;

pub use common::model::SUMO_DEFAULT_TIME_TO_TELEPORT;

/// The options SUMO runs `scenario` with, as `compare` reports them.
pub fn describe(scenario: &Scenario) -> Value {
    let cfg = &scenario.config;
    let (teleport, from) = match cfg.time_to_teleport {
        Some(t) => (t, "scenario"),
        None => (SUMO_DEFAULT_TIME_TO_TELEPORT, "SUMO's default"),
    };
    json!({
        "time_to_teleport_s": teleport,
        "time_to_teleport_from": from,
        "begin_s": cfg.begin,
        "end_s": cfg.end,
        "step_length_s": cfg.step_length,
        "extra_args": SumoOptions::for_scenario(scenario).extra_args,
    })
}

/// One line for the readable report.
pub fn summary_line(options: &Value) -> String {
    let teleport = options["time_to_teleport_s"].as_f64().unwrap_or(f64::NAN);
    format!(
        "SUMO options: time-to-teleport {} ({}), step length {} s, begin {} s, end {} s",
        if teleport <= 0.0 {
            "off".to_string()
        } else {
            format!("{} s", format_seconds(teleport))
        },
        options["time_to_teleport_from"].as_str().unwrap_or("?"),
        options["step_length_s"],
        options["begin_s"],
        options["end_s"],
    )
}

fn format_seconds(t: f64) -> String {
    if t.fract() == 0.0 {
        format!("{t:.0}")
    } else {
        t.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn teleport_time_from_the_scenario_or_sumo_default() {
        let mut scenario = Scenario {
            config: Default::default(),
            dir: "x".into(),
            net: Default::default(),
            demand: Default::default(),
            detectors: Vec::new(),
            lane_area_detectors: Vec::new(),
            controlled_tls: Vec::new(),
            unmodelled: Vec::new(),
        };
        assert!(SumoOptions::for_scenario(&scenario).extra_args.is_empty());
        let d = describe(&scenario);
        assert_eq!(d["time_to_teleport_s"], 300.0);
        assert_eq!(d["time_to_teleport_from"], "SUMO's default");

        scenario.config.time_to_teleport = Some(-1.0);
        assert_eq!(
            SumoOptions::for_scenario(&scenario).extra_args,
            ["--time-to-teleport", "-1"]
        );
        let d = describe(&scenario);
        assert_eq!(d["time_to_teleport_s"], -1.0);
        assert!(summary_line(&d).contains("time-to-teleport off (scenario)"));
    }
}
