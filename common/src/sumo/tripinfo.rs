//! SUMO's `--tripinfo-output`: one `<tripinfo .../>` per vehicle, read into
//! trip measures.

use std::path::Path;

/// Trip measures from a SUMO tripinfo file.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TripInfos {
    /// Vehicles that departed (arrived or not).
    pub departed: u64,
    pub arrived: u64,
    /// Departed but still driving at the end (`write-unfinished`).
    pub unfinished: u64,
    /// Never inserted (`write-undeparted`).
    pub undeparted: u64,
    /// Σ duration of arrived vehicles.
    pub arrived_duration_sum: f64,
    /// Σ (timeLoss + departDelay) over every vehicle in the file.
    pub delay_sum: f64,
    /// Vehicles in the file.
    pub vehicles: u64,
    /// Σ duration of departed vehicles, arrived or not: the time vehicles
    /// spent in the network, for `vehicle_steps` when greenwave does not
    /// watch every step.
    pub driven_seconds: f64,
}

impl TripInfos {
    pub fn mean_travel_time(&self) -> f64 {
        if self.arrived == 0 {
            0.0
        } else {
            self.arrived_duration_sum / self.arrived as f64
        }
    }

    pub fn mean_delay(&self) -> f64 {
        if self.vehicles == 0 {
            0.0
        } else {
            self.delay_sum / self.vehicles as f64
        }
    }
}

/// Reads a tripinfo file, complete or still being written: SUMO writes one
/// `<tripinfo .../>` per line, so each complete line is read on its own and
/// an unfinished last line is left out.
pub fn read_tripinfo(path: &Path) -> Result<TripInfos, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("cannot read SUMO's tripinfo file {}: {e}", path.display()))?;
    let mut t = TripInfos::default();
    for (n, line) in text.lines().enumerate() {
        let line = line.trim();
        if !line.starts_with("<tripinfo ") || !line.ends_with("/>") {
            continue;
        }
        let doc = roxmltree::Document::parse(line)
            .map_err(|e| format!("{}:{}: <tripinfo>: {e}", path.display(), n + 1))?;
        let e = doc.root_element();
        let num = |a: &str| -> Result<f64, String> {
            let v = e.attribute(a).ok_or_else(|| {
                format!(
                    "{}:{}: <tripinfo id=\"{}\">: attribute {a} is missing",
                    path.display(),
                    n + 1,
                    e.attribute("id").unwrap_or("?")
                )
            })?;
            v.parse::<f64>().map_err(|_| {
                format!(
                    "{}:{}: <tripinfo>: {a}=\"{v}\" is not a number",
                    path.display(),
                    n + 1
                )
            })
        };
        let depart = num("depart")?;
        let arrival = num("arrival")?;
        t.vehicles += 1;
        t.delay_sum += num("timeLoss")? + num("departDelay")?;
        if depart < 0.0 {
            t.undeparted += 1;
        } else {
            t.departed += 1;
            t.driven_seconds += num("duration")?.max(0.0);
            if arrival < 0.0 {
                t.unfinished += 1;
            } else {
                t.arrived += 1;
                t.arrived_duration_sum += num("duration")?;
            }
        }
    }
    Ok(t)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_partial_and_complete_tripinfo() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("t.xml");
        std::fs::write(
            &p,
            r#"<tripinfos>
    <tripinfo id="a" depart="1.00" departDelay="1.00" arrival="11.00" duration="10.00" timeLoss="2.00"/>
    <tripinfo id="b" depart="2.00" departDelay="0.00" arrival="-1.00" duration="5.00" timeLoss="3.00" vaporized="end"/>
    <tripinfo id="c" depart="-1.00" departDelay="6.00" arrival="-1.00" duration="-1.00" timeLoss="0.00"/>
    <tripinfo id="d" depart="3.00" depa"#,
        )
        .unwrap();
        let t = read_tripinfo(&p).unwrap();
        assert_eq!(
            (t.departed, t.arrived, t.unfinished, t.undeparted),
            (2, 1, 1, 1)
        );
        assert_eq!(t.mean_travel_time(), 10.0);
        assert_eq!(t.mean_delay(), (3.0 + 3.0 + 6.0) / 3.0);
    }

    #[test]
    fn a_bad_number_names_the_file_line_and_value() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("t.xml");
        std::fs::write(
            &p,
            "<tripinfos>\n<tripinfo id=\"a\" depart=\"x\" departDelay=\"0\" arrival=\"1\" duration=\"1\" timeLoss=\"0\"/>\n",
        )
        .unwrap();
        let e = read_tripinfo(&p).unwrap_err();
        assert!(
            e.contains("t.xml:2") && e.contains("depart=\"x\" is not a number"),
            "{e}"
        );
    }
}
