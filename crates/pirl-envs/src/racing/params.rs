//! TORCS's parameter files: nested `<section name=…>`s of `<attnum name=… val=… unit=…/>` and
//! `<attstr name=… val=…/>`, the format of its tracks and cars.
//!
//! Files declare external entities in their DTD (`<!ENTITY default-surfaces SYSTEM
//! "../../../data/tracks/surfaces.xml">`) and use them (`&default-surfaces;`); those are read
//! from beside the file when present and left out when not, as they hold only shared surface
//! and object definitions. Numbers are converted to SI units (m, rad, kg, s) from the `unit`
//! TORCS wrote them in.

use std::collections::BTreeMap;
use std::path::Path;
use thiserror::Error;

/// Why a parameter file could not be read.
#[derive(Debug, Error)]
pub enum ParamsError {
    /// The file could not be read.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: String,
        /// The error.
        source: std::io::Error,
    },
    /// The file is not well-formed XML.
    #[error("{path}: {message}")]
    Xml {
        /// The file.
        path: String,
        /// What the XML parser said (with line and column).
        message: String,
    },
    /// A value is malformed or missing.
    #[error("{path}: {message}")]
    Value {
        /// The file.
        path: String,
        /// What is wrong, and where.
        message: String,
    },
}

/// One section: its numbers, strings and subsections, in file order.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Section {
    /// The section's name.
    pub name: String,
    /// `attnum`s by name, in SI units.
    pub numbers: BTreeMap<String, f64>,
    /// Each `attnum`'s range (`min` and `max`, SI units; its value where the file gives none),
    /// which bounds what a file read over this one may set it to.
    pub limits: BTreeMap<String, (f64, f64)>,
    /// `attstr`s by name.
    pub strings: BTreeMap<String, String>,
    /// Subsections, in file order.
    pub sections: Vec<Section>,
    /// The line the section starts on.
    pub line: u32,
}

impl Section {
    /// The subsection called `name` (compared without regard to case, as TORCS does).
    pub fn section(&self, name: &str) -> Option<&Section> {
        self.sections.iter().find(|s| s.name.eq_ignore_ascii_case(name))
    }

    /// The section at a `/`-separated path below this one.
    pub fn at(&self, path: &str) -> Option<&Section> {
        path.split('/')
            .filter(|p| !p.is_empty())
            .try_fold(self, |section, name| section.section(name))
    }

    /// The number called `name`.
    pub fn number(&self, name: &str) -> Option<f64> {
        self.numbers.get(&name.to_ascii_lowercase()).copied()
    }

    /// The string called `name`.
    pub fn string(&self, name: &str) -> Option<&str> {
        self.strings.get(&name.to_ascii_lowercase()).map(String::as_str)
    }

    /// This section with `setup`'s values put over its own, section by section, as TORCS
    /// reads a car's file over its category's and a robot's setup over both
    /// (`GfParmMergeHandles`): a number is held within the ranges of both files, its lower
    /// bound checked first (so where the ranges do not meet, the upper one wins).
    pub fn overlay(&mut self, setup: &Section) {
        for (name, &value) in &setup.numbers {
            let (mut low, mut high) = setup.limits.get(name).copied().unwrap_or((value, value));
            let mut value = value;
            if let Some(&(own_low, own_high)) = self.limits.get(name) {
                (low, high) = (low.max(own_low), high.min(own_high));
                if value < low {
                    value = low;
                }
                if value > high {
                    value = high;
                }
            }
            self.numbers.insert(name.clone(), value);
            self.limits.insert(name.clone(), (low, high));
        }
        self.strings
            .extend(setup.strings.iter().map(|(k, v)| (k.clone(), v.clone())));
        for sub in &setup.sections {
            match self
                .sections
                .iter_mut()
                .find(|s| s.name.eq_ignore_ascii_case(&sub.name))
            {
                Some(own) => own.overlay(sub),
                None => self.sections.push(sub.clone()),
            }
        }
    }
}

/// Reads the parameter file at `path`, its external entities included (read from beside it).
pub fn read(path: &Path) -> Result<Section, ParamsError> {
    let shown = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|source| ParamsError::Io {
        path: shown.clone(),
        source,
    })?;
    let dir = path.parent().unwrap_or(Path::new("."));
    read_text(&text, &shown, |file| std::fs::read_to_string(dir.join(file)).ok())
}

/// Reads parameter-file text, named `shown` in messages; `entity` gives the contents of each
/// external entity's file (its `SYSTEM` path as written), or `None` to leave it out.
pub fn read_text(
    text: &str,
    shown: &str,
    entity: impl Fn(&str) -> Option<String>,
) -> Result<Section, ParamsError> {
    let text = expand_entities(text, entity);
    parse(&text).map_err(|e| match e {
        Malformed::Xml(message) => ParamsError::Xml {
            path: shown.to_string(),
            message,
        },
        Malformed::Value(message) => ParamsError::Value {
            path: shown.to_string(),
            message,
        },
    })
}

enum Malformed {
    Xml(String),
    Value(String),
}

/// Parses parameter-file text (without a DTD that needs files).
fn parse(text: &str) -> Result<Section, Malformed> {
    let options = roxmltree::ParsingOptions {
        allow_dtd: true,
        ..Default::default()
    };
    let document =
        roxmltree::Document::parse_with_options(text, options).map_err(|e| Malformed::Xml(e.to_string()))?;
    let root = document.root_element();
    let mut top = Section {
        name: root.attribute("name").unwrap_or_default().to_string(),
        line: document.text_pos_at(root.range().start).row,
        ..Section::default()
    };
    fill(&document, root, &mut top)?;
    Ok(top)
}

fn fill(
    document: &roxmltree::Document,
    node: roxmltree::Node,
    section: &mut Section,
) -> Result<(), Malformed> {
    for child in node.children().filter(|c| c.is_element()) {
        let at = document.text_pos_at(child.range().start);
        let name = child.attribute("name").unwrap_or_default();
        match child.tag_name().name() {
            "section" => {
                let mut sub = Section {
                    name: name.to_string(),
                    line: at.row,
                    ..Section::default()
                };
                fill(document, child, &mut sub)?;
                section.sections.push(sub);
            }
            "attnum" => {
                let value = child.attribute("val").unwrap_or_default();
                let number = number(value).ok_or_else(|| {
                    Malformed::Value(format!(
                        "{at}: `{name}` has the value `{value}`, which is not a number"
                    ))
                })?;
                let unit = child.attribute("unit").unwrap_or("");
                let factor = si_factor(unit).ok_or_else(|| {
                    Malformed::Value(format!("{at}: `{name}` has the unknown unit `{unit}`"))
                })?;
                let bound = |key: &str| -> Result<f64, Malformed> {
                    match child.attribute(key) {
                        None => Ok(number),
                        Some(text) => self::number(text).ok_or_else(|| {
                            Malformed::Value(format!(
                                "{at}: `{name}` has the {key} `{text}`, which is not a number"
                            ))
                        }),
                    }
                };
                // As TORCS: a missing bound is the value, and the range always holds it.
                let (low, high) = (bound("min")?.min(number), bound("max")?.max(number));
                // As TORCS: a name given twice in a section keeps its first value (TORCS's
                // table of parameters answers with the first it was given).
                let key = name.to_ascii_lowercase();
                if !section.numbers.contains_key(&key) {
                    section.numbers.insert(key.clone(), number * factor);
                    section.limits.insert(key, (low * factor, high * factor));
                }
            }
            "attstr" => {
                let value = child.attribute("val").unwrap_or_default();
                section
                    .strings
                    .entry(name.to_ascii_lowercase())
                    .or_insert_with(|| value.to_string());
            }
            _ => {}
        }
    }
    Ok(())
}

/// A number as TORCS writes one: decimal, or hexadecimal for colours (`0xA04111`).
fn number(text: &str) -> Option<f64> {
    let text = text.trim();
    match text.strip_prefix("0x").or_else(|| text.strip_prefix("0X")) {
        Some(hex) => u64::from_str_radix(hex, 16).ok().map(|v| v as f64),
        None => text.parse().ok(),
    }
}

/// What one `unit` is in SI, for every unit TORCS's own data files use, as TORCS converts it
/// (`GfParmUnit2SI`): a pound is a mass there, so the springs' `lbs/in` become N/m without
/// gravity's factor, 9.8 times softer than pounds-force per inch would be.
fn si_factor(unit: &str) -> Option<f64> {
    const POUND: f64 = 0.453_592_37;
    const INCH: f64 = 0.0254;
    Some(match unit.trim().to_ascii_lowercase().as_str() {
        "" | "m" | "kg" | "s" | "rad" | "m/s" | "n" | "n.m" | "kg.m2" | "m2" | "l" | "rad/s" => 1.0,
        "cm" => 0.01,
        "mm" => 0.001,
        "km" => 1000.0,
        "ft" | "feet" => 0.3048,
        "in" | "inch" | "inches" => INCH,
        "cm2" => 1e-4,
        "deg" => std::f64::consts::PI / 180.0,
        "deg/s" => std::f64::consts::PI / 180.0,
        "%" => 0.01,
        "lbs" => POUND,
        "lbs/in" | "lbs/in/s" => POUND / INCH,
        "h" | "hour" | "hours" => 3600.0,
        "min" => 60.0,
        "km/h" => 1.0 / 3.6,
        "mph" => 0.447_04,
        "rpm" => std::f64::consts::PI / 30.0,
        "kpa" => 1000.0,
        "pa" => 1.0,
        "psi" => 6_894.757,
        "ch" | "hp" => 735.498_75,
        _ => return None,
    })
}

/// The text with the DTD blanked out and each reference to one of its external entities replaced
/// by that file's contents (without its own XML declaration), or by nothing if it is absent.
fn expand_entities(text: &str, entity: impl Fn(&str) -> Option<String>) -> String {
    let Some(start) = text.find("<!DOCTYPE") else {
        return text.to_string();
    };
    let Some(end) = doctype_end(&text[start..]).map(|e| start + e) else {
        return text.to_string();
    };
    let doctype = &text[start..end];
    // Newlines stand in for the DTD, and included files are joined onto one line, so that
    // line numbers in messages are the file's own.
    let blank_lines = "\n".repeat(doctype.matches('\n').count());
    let mut body = format!("{}{blank_lines}{}", &text[..start], &text[end..]);
    for declaration in doctype.split("<!ENTITY").skip(1) {
        let mut parts = declaration.split_whitespace();
        let (Some(name), Some("SYSTEM")) = (parts.next(), parts.next()) else {
            continue;
        };
        let file = declaration.split('"').nth(1).unwrap_or_default();
        let contents = entity(file)
            .map(|c| strip_declaration(&c).replace(['\n', '\r'], " "))
            .unwrap_or_default();
        body = body.replace(&format!("&{name};"), &contents);
    }
    body
}

/// Where a `<!DOCTYPE … [ … ]>` ends, counting the internal subset's brackets.
fn doctype_end(text: &str) -> Option<usize> {
    let mut depth = 0usize;
    for (i, c) in text.char_indices() {
        match c {
            '[' => depth += 1,
            ']' => depth = depth.saturating_sub(1),
            '>' if depth == 0 => return Some(i + 1),
            _ => {}
        }
    }
    None
}

fn strip_declaration(text: &str) -> &str {
    match (text.trim_start().starts_with("<?xml"), text.find("?>")) {
        (true, Some(end)) => &text[end + 2..],
        _ => text,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sections_numbers_and_units() {
        let text = r#"<?xml version="1.0"?>
<!DOCTYPE params SYSTEM "params.dtd" [
<!ENTITY default-surfaces SYSTEM "missing.xml">
]>
<params name="test">
  &default-surfaces;
  <section name="Main Track">
    <attnum name="width" val="15.0"/>
    <section name="Track Segments">
      <section name="turn 1">
        <attstr name="type" val="lft"/>
        <attnum name="arc" unit="deg" val="90"/>
        <attnum name="radius" unit="ft" val="100"/>
      </section>
    </section>
  </section>
</params>"#;
        let expanded = expand_entities(text, |_| None);
        let Ok(top) = parse(&expanded) else {
            panic!("parses")
        };
        let turn = top.at("Main Track/Track Segments/turn 1").unwrap();
        assert_eq!(turn.string("type"), Some("lft"));
        assert!((turn.number("arc").unwrap() - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
        assert!((turn.number("radius").unwrap() - 30.48).abs() < 1e-12);
        assert_eq!(top.at("main track").unwrap().number("WIDTH"), Some(15.0));
        assert_eq!(turn.line, 10);
    }

    #[test]
    fn a_name_given_twice_keeps_its_first_value() {
        // Ruudskogen's curve 5 gives its end tangent as -6% and then as 4%: TORCS, and so real
        // TORCS's car, takes the -6%.
        let Ok(top) = parse(
            r#"<params><section name="curve 5">
  <attnum name="profil end tangent" unit="%" val="-6"/><attstr name="surface" val="grass"/>
  <attnum name="profil end tangent" unit="%" val="4"/><attstr name="surface" val="sand"/>
</section></params>"#,
        ) else {
            panic!("parses")
        };
        let curve = top.section("curve 5").unwrap();
        assert_eq!(curve.number("profil end tangent"), Some(-0.06));
        assert_eq!(curve.string("surface"), Some("grass"));
    }

    #[test]
    fn bad_values_say_where() {
        let Err(Malformed::Value(message)) = parse(r#"<params><attnum name="lg" val="ten"/></params>"#)
        else {
            panic!("refused")
        };
        assert_eq!(message, "1:9: `lg` has the value `ten`, which is not a number");
        let Err(Malformed::Value(message)) =
            parse(r#"<params><attnum name="lg" unit="parsec" val="1"/></params>"#)
        else {
            panic!("refused")
        };
        assert_eq!(message, "1:9: `lg` has the unknown unit `parsec`");
        assert!(matches!(parse("<params><section>"), Err(Malformed::Xml(_))));
    }

    #[test]
    fn a_setup_is_held_within_the_ranges_of_the_files_below_it() {
        let parsed = |text: &str| match parse(text) {
            Ok(top) => top,
            Err(_) => panic!("parses"),
        };
        let mut car = parsed(
            r#"<params><section name="Susp">
              <attnum name="course" unit="m" min="0.2" max="0.3" val="0.2"/>
              <attnum name="bellcrank" min="1" max="1.5" val="1.1"/>
              <attnum name="mass" unit="kg" val="1150"/>
              <attnum name="spring" unit="lbs/in" min="0" max="10000" val="5500"/>
            </section></params>"#,
        );
        let setup = parsed(
            r#"<params><section name="Susp">
              <attnum name="course" unit="m" min="0" max="0.2" val="0.07"/>
              <attnum name="bellcrank" min="0.1" max="5" val="0.9"/>
              <attnum name="mass" unit="kg" val="900"/>
              <attnum name="spring" unit="lbs/in" min="0" max="10000" val="4000"/>
              <attnum name="packers" unit="mm" min="0" max="50" val="10"/>
            </section></params>"#,
        );
        car.overlay(&setup);
        let susp = car.section("Susp").unwrap();
        // TORCS's `GfParmMergeHandles`: each value is clamped into both files' ranges, the
        // lower bound first; a range that is a single value (no `min`/`max`) on both sides does
        // not meet the other, and the upper bound, the setup's value, wins.
        assert_eq!(susp.number("course"), Some(0.2));
        assert_eq!(susp.number("bellcrank"), Some(1.0));
        assert_eq!(susp.number("mass"), Some(900.0));
        assert!((susp.number("packers").unwrap() - 0.01).abs() < 1e-15);
        // Pounds are a mass in TORCS, so a spring's lbs/in is (0.4536 kg)/(0.0254 m) per N/m.
        assert!((susp.number("spring").unwrap() - 4000.0 * 0.453_592_37 / 0.0254).abs() < 1e-9);
    }
}
