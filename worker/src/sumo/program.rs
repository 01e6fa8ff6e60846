//! Traffic-light programs as TraCI carries them (`TL_COMPLETE_DEFINITION_RYG`
//! and `TL_COMPLETE_PROGRAM_RYG` logic compounds): finding the running one,
//! reading its phase durations, and giving it new ones.

use super::codec::Value;

/// The logic compound of `program_id` among a traffic light's programs
/// (`TL_COMPLETE_DEFINITION_RYG`: a compound of logics, each a compound of
/// program id, type, phase index, phases and parameters).
pub(super) fn find_program(all: &Value, program_id: &str) -> Result<Value, String> {
    let Value::Compound(logics) = all else {
        return Err(format!(
            "the programs are a {}, expected a compound",
            all.type_name()
        ));
    };
    logics
        .iter()
        .find(|l| matches!(l, Value::Compound(items) if items.first().and_then(Value::as_str) == Some(program_id)))
        .cloned()
        .ok_or_else(|| format!("not among SUMO's {} programs", logics.len()))
}

/// The phases of a logic compound: each a compound of duration, state,
/// minDur, maxDur, next phases and name.
fn program_phases(logic: &Value) -> Result<&[Value], String> {
    match logic {
        Value::Compound(items) if items.len() == 5 => match &items[3] {
            Value::Compound(phases) => Ok(phases),
            other => Err(format!(
                "phases are a {}, expected a compound",
                other.type_name()
            )),
        },
        other => Err(format!("the logic {other:?} is not a compound of 5 items")),
    }
}

pub(super) fn program_durations(logic: &Value) -> Result<Vec<f64>, String> {
    program_phases(logic)?
        .iter()
        .map(|p| match p {
            Value::Compound(f) if f.len() == 6 => f[0]
                .as_f64()
                .ok_or_else(|| format!("phase duration {:?} is not a number", f[0])),
            other => Err(format!("phase {other:?} is not a compound of 6 items")),
        })
        .collect()
}

/// `logic` with new phase durations and `phase` as the current phase, as
/// `TL_COMPLETE_PROGRAM_RYG` takes it. SUMO keeps the running phase's
/// scheduled end when the program it replaces has the same id.
pub(super) fn with_durations(
    logic: &Value,
    durations: &[f64],
    phase: i32,
) -> Result<Value, String> {
    let n = program_phases(logic)?.len();
    if durations.len() != n {
        return Err(format!(
            "{} durations for a program of {n} phases",
            durations.len()
        ));
    }
    let Value::Compound(items) = logic else {
        unreachable!("program_phases checked the compound");
    };
    let mut items = items.clone();
    items[2] = Value::Int(phase.max(0));
    if let Value::Compound(phases) = &mut items[3] {
        for (p, d) in phases.iter_mut().zip(durations) {
            if let Value::Compound(f) = p {
                f[0] = Value::Double(*d);
            }
        }
    }
    Ok(Value::Compound(items))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn logic(id: &str, durations: &[f64]) -> Value {
        let phase = |d: f64| {
            Value::Compound(vec![
                Value::Double(d),
                Value::String("Gr".into()),
                Value::Double(d),
                Value::Double(d),
                Value::Compound(vec![]),
                Value::String(String::new()),
            ])
        };
        Value::Compound(vec![
            Value::String(id.into()),
            Value::Int(0),
            Value::Int(0),
            Value::Compound(durations.iter().map(|d| phase(*d)).collect()),
            Value::Compound(vec![]),
        ])
    }

    #[test]
    fn programs_are_found_and_given_new_durations() {
        let all = Value::Compound(vec![logic("off", &[1.0]), logic("0", &[30.0, 3.0])]);
        let p = find_program(&all, "0").unwrap();
        assert_eq!(program_durations(&p).unwrap(), vec![30.0, 3.0]);
        assert!(find_program(&all, "missing").is_err());

        let q = with_durations(&p, &[20.0, 3.0], 1).unwrap();
        assert_eq!(program_durations(&q).unwrap(), vec![20.0, 3.0]);
        let Value::Compound(items) = &q else {
            unreachable!()
        };
        assert_eq!(items[2], Value::Int(1), "the running phase is kept");
        assert_eq!(items[0], Value::String("0".into()), "the same program id");
        assert!(with_durations(&p, &[20.0], 0).is_err());
    }
}
