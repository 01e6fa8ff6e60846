//! SUMO vehicle types (`<vType>`) in route files: attributes, vehicle-class
//! defaults and the speed factor.

use roxmltree::Node;

use super::routes::DEFAULT_VTYPE_ID;
use super::XmlFile;
use crate::error::ScenarioError;
use crate::model::{Demand, VType};

pub(super) fn add_vtype(
    f: &XmlFile,
    node: Node,
    demand: &mut Demand,
    vt: VType,
) -> Result<(), ScenarioError> {
    match demand.vtypes.iter().position(|v| v.id == vt.id) {
        // SUMO lets a file redefine its built-in default type once.
        Some(i) if vt.id == DEFAULT_VTYPE_ID && demand.vtypes[i] == VType::default() => {
            demand.vtypes[i] = vt;
            Ok(())
        }
        Some(_) => Err(f.error(node, format!("duplicate vType id \"{}\"", vt.id))),
        None => {
            demand.vtypes.push(vt);
            Ok(())
        }
    }
}

/// SUMO's defaults for a vehicle class: the Krauss parameters and sizes a
/// `<vType vClass=...>` gets for every attribute it does not set.
pub(super) fn class_defaults(vclass: &str) -> Option<VType> {
    let d = VType::default();
    let v = |length: f64, max_speed: f64, accel: f64, decel: f64, speed_dev: f64| VType {
        length,
        max_speed,
        accel,
        decel,
        speed_dev,
        ..VType::default()
    };
    Some(match vclass {
        "passenger" | "private" | "vip" | "hov" | "custom1" | "custom2" | "evehicle"
        | "ignoring" => d,
        "taxi" => VType {
            speed_dev: 0.05,
            ..d
        },
        "emergency" => v(6.5, d.max_speed, d.accel, d.decel, 0.1),
        "delivery" => v(6.5, d.max_speed, d.accel, d.decel, 0.05),
        "truck" => v(7.1, 130.0 / 3.6, 1.3, 4.0, 0.05),
        "trailer" => v(16.5, 130.0 / 3.6, 1.1, 4.0, 0.05),
        "bus" => v(12.0, 100.0 / 3.6, 1.2, 4.0, 0.1),
        "coach" => v(14.0, 100.0 / 3.6, 2.0, 4.0, 0.05),
        "motorcycle" => v(2.2, d.max_speed, 6.0, 10.0, 0.1),
        "moped" => v(2.1, 60.0 / 3.6, 1.1, 7.0, 0.1),
        "bicycle" => VType {
            min_gap: 0.5,
            ..v(1.6, 50.0 / 3.6, 1.2, 3.0, 0.1)
        },
        _ => return None,
    })
}

pub(super) fn read_vtype(f: &XmlFile, node: Node) -> Result<VType, ScenarioError> {
    let id = f.req(node, "id")?.to_string();
    let vclass = node.attribute("vClass").unwrap_or("passenger");
    let mut vt = class_defaults(vclass).ok_or_else(|| {
        f.unmodelled_value(
            node,
            "vClass",
            vclass,
            "the engine simulates the road vehicle classes (passenger, taxi, bus, coach, truck, trailer, delivery, emergency, motorcycle, moped, bicycle)",
        )
    })?;
    vt.id = id;
    match node.attribute("carFollowModel") {
        None | Some("Krauss") => {}
        Some(other) => {
            return Err(f.unmodelled_value(
                node,
                "carFollowModel",
                other,
                "the engine follows SUMO's default, Krauss",
            ))
        }
    }
    let positive = |attr: &str, slot: &mut f64| -> Result<(), ScenarioError> {
        if let Some(v) = f.opt_num::<f64>(node, attr)? {
            *slot = f.checked(node, attr, v, v > 0.0, "positive")?;
        }
        Ok(())
    };
    positive("accel", &mut vt.accel)?;
    positive("decel", &mut vt.decel)?;
    positive("tau", &mut vt.tau)?;
    positive("length", &mut vt.length)?;
    positive("maxSpeed", &mut vt.max_speed)?;
    if let Some(v) = f.opt_num::<f64>(node, "sigma")? {
        vt.sigma = f.checked(node, "sigma", v, (0.0..=1.0).contains(&v), "in [0, 1]")?;
    }
    if let Some(v) = f.opt_num::<f64>(node, "minGap")? {
        vt.min_gap = f.checked(node, "minGap", v, v >= 0.0, "non-negative")?;
    }
    if let Some(raw) = node.attribute("speedFactor") {
        let (mean, dev) = parse_speed_factor(raw).ok_or_else(|| {
            f.error(
                node,
                format!("attribute `speedFactor`=\"{raw}\" is not a number, norm(mean,dev) or normc(mean,dev,min,max)"),
            )
        })?;
        vt.speed_factor = f.checked(node, "speedFactor", mean, mean > 0.0, "positive")?;
        if let Some(dev) = dev {
            vt.speed_dev = dev;
        }
    }
    if let Some(v) = f.opt_num::<f64>(node, "speedDev")? {
        vt.speed_dev = f.checked(node, "speedDev", v, v >= 0.0, "non-negative")?;
    }
    for child in node.children().filter(Node::is_element) {
        if !child.has_tag_name("param") {
            return Err(f.unsupported(child, "only <param> may appear inside <vType>"));
        }
    }
    Ok(vt)
}

/// `1.1`, `norm(1,0.1)` or `normc(1,0.1,0.2,2)` → (mean, deviation if given).
pub(super) fn parse_speed_factor(raw: &str) -> Option<(f64, Option<f64>)> {
    let raw = raw.trim();
    if let Ok(v) = raw.parse::<f64>() {
        return v.is_finite().then_some((v, None));
    }
    let inner = raw
        .strip_prefix("normc(")
        .or_else(|| raw.strip_prefix("norm("))?
        .strip_suffix(')')?;
    let nums: Vec<f64> = inner
        .split(',')
        .map(|s| s.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .ok()?;
    match nums.as_slice() {
        [mean, dev, ..] if mean.is_finite() && dev.is_finite() && *dev >= 0.0 => {
            Some((*mean, Some(*dev)))
        }
        _ => None,
    }
}
