//! Which sensors a verified program's histories hold: those the program and the property read,
//! in their environment's channel order when the environment is known.

use crate::property::{Property, Term};
use pirl_lang::ast::Node;
use pirl_lang::{Program, SensorRef, Seq};
use thiserror::Error;

/// Why the sensors cannot be told.
#[derive(Debug, Error, PartialEq)]
pub enum SensorsError {
    /// The program or the property reads a sensor by its position (`h0`), which only an
    /// environment's channel list can name.
    #[error("`h{0}` names a sensor by position; say which environment")]
    ByPosition(usize),
}

/// The sensors `program` and `property` read. With `channels`, the environment's observation
/// names: all of them if a sensor is read by position, else those read, in channel order.
/// Without: the names read, in the order they are first read.
pub fn sensors_read(
    program: &Program,
    property: &Property,
    channels: Option<&[String]>,
) -> Result<Vec<String>, SensorsError> {
    let mut named: Vec<String> = Vec::new();
    let mut by_position = None;
    let mut note = |sensor: &SensorRef| match sensor {
        SensorRef::Name(n) if !named.iter().any(|m| m.eq_ignore_ascii_case(n)) => named.push(n.clone()),
        SensorRef::Name(_) => {}
        SensorRef::Index(i) => by_position = by_position.or(Some(*i)),
    };
    for output in &program.outputs {
        output.body.visit(&mut |node| {
            if let Node::Seq(Seq::Sensor(sensor)) = node {
                note(sensor);
            }
        });
    }
    for statement in property.assumptions.iter().chain(&property.goals) {
        statement.formula.visit_terms(&mut |term| {
            if let Term::Reading { sensor, .. } = term {
                note(sensor);
            }
        });
    }
    match (channels, by_position) {
        (Some(all), Some(_)) => Ok(all.to_vec()),
        (Some(all), None) => Ok(all
            .iter()
            .filter(|s| named.iter().any(|n| n.eq_ignore_ascii_case(s)))
            .cloned()
            .collect()),
        (None, Some(i)) => Err(SensorsError::ByPosition(i)),
        (None, None) => Ok(named),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use pirl_lang::parse_program;

    fn names(list: &[&str]) -> Vec<String> {
        list.iter().map(|s| s.to_string()).collect()
    }

    #[test]
    fn the_sensors_read_come_in_the_environments_order_or_as_first_read() {
        let program = parse_program("peek(h_RPM, -1) + peek(h_TrackPos, -1)").unwrap();
        let property = Property::parse("assume h_speedX[0] >= 0\nprove out <= 1").unwrap();
        assert_eq!(
            sensors_read(&program, &property, None).unwrap(),
            names(&["RPM", "TrackPos", "speedX"])
        );
        let channels = names(&["speedX", "TrackPos", "angle", "RPM"]);
        assert_eq!(
            sensors_read(&program, &property, Some(&channels)).unwrap(),
            names(&["speedX", "TrackPos", "RPM"])
        );
    }

    #[test]
    fn a_sensor_read_by_position_needs_the_environment() {
        let program = parse_program("peek(h2, -1)").unwrap();
        let property = Property::parse("prove out <= 1").unwrap();
        assert_eq!(
            sensors_read(&program, &property, None),
            Err(SensorsError::ByPosition(2))
        );
        let channels = names(&["x", "y", "z"]);
        assert_eq!(
            sensors_read(&program, &property, Some(&channels)).unwrap(),
            channels
        );
    }
}
