//! The `.tir` reader (model.md section 12): an MSC ADAMS tyre property file turned into
//! SI numbers once, with the section 12 defaults and required keys. Pure: it reads a
//! `&str`, never a file.

use std::collections::HashMap;

use thiserror::Error;

/// Why a `.tir` text could not be read. Every variant names the line (1-based) or, for
/// a missing required key, the key.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum TirError {
    /// A line that is neither a section header, a `KEY = value` line nor a comment.
    #[error("line {line}: not a section, a key or a comment: {text:?}")]
    Unreadable {
        /// Line of the file (1-based).
        line: usize,
        /// The line as written.
        text: String,
    },
    /// A quoted string that is not closed on its line.
    #[error("line {line}: unterminated quoted string")]
    UnterminatedQuote {
        /// Line of the file (1-based).
        line: usize,
    },
    /// A value that should be a number and is not.
    #[error("line {line}: {key} is not a number: {value:?}")]
    NotANumber {
        /// Line of the file (1-based).
        line: usize,
        /// The key, upper-case as written in the file.
        key: String,
        /// The value as written.
        value: String,
    },
    /// The same key twice in one file (outside `[UNITS]`, whose keys are apart).
    #[error("line {line}: {key} is given again (first at line {first_line})")]
    DuplicateKey {
        /// Line of the file (1-based).
        line: usize,
        /// The key, upper-case as written in the file.
        key: String,
        /// Line of its first occurrence (1-based).
        first_line: usize,
    },
    /// A `[UNITS]` entry this reader does not know.
    #[error("line {line}: unknown {quantity} unit {unit:?}")]
    UnknownUnit {
        /// Line of the file (1-based).
        line: usize,
        /// The `[UNITS]` key (LENGTH, FORCE, ANGLE, MASS, TIME or PRESSURE).
        quantity: String,
        /// The unit as written.
        unit: String,
    },
    /// FITTYP other than 61 or 62.
    #[error("line {line}: FITTYP {value} is not supported (61 and 62 are)")]
    UnsupportedFittyp {
        /// Line of the file (1-based).
        line: usize,
        /// The value as written.
        value: String,
    },
    /// TYRESIDE other than LEFT, RIGHT or SYMMETRIC.
    #[error("line {line}: TYRESIDE {value:?} is not LEFT, RIGHT or SYMMETRIC")]
    UnknownSide {
        /// Line of the file (1-based).
        line: usize,
        /// The value as written.
        value: String,
    },
    /// A required key is missing (or empty).
    #[error("{key} is required")]
    Missing {
        /// The key, upper-case as written in the file.
        key: &'static str,
    },
    /// A key that must be strictly positive is not.
    #[error("line {line}: {key} must be > 0, got {value}")]
    NotPositive {
        /// Line of the file (1-based).
        line: usize,
        /// The key, upper-case as written in the file.
        key: &'static str,
        /// The value read, in SI units.
        value: f64,
    },
}

/// The side on which a tyre was measured (`TYRESIDE`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TyreSide {
    /// Measured as a left wheel (j = 1).
    Left,
    /// Measured as a right wheel (j = 2).
    Right,
    /// No side (no `TYRESIDE`, or `SYMMETRIC`): never mirrored.
    Symmetric,
}

/// A `.tir` file read into SI units (N, m, Pa, rad, kg, s).
#[derive(Clone, Debug, PartialEq)]
pub struct TirFile {
    /// FITTYP (61 or 62).
    pub fittyp: u32,
    /// TYRESIDE.
    pub side: TyreSide,
    /// FNOMIN, N (> 0).
    pub fnomin: f64,
    /// NOMPRES, Pa (`None` when absent and no PP… coefficient needs it).
    pub nompres: Option<f64>,
    /// INFLPRES, Pa (defaults to NOMPRES).
    pub inflpres: Option<f64>,
    /// Every numeric key outside `[UNITS]`, upper case, converted to SI.
    values: HashMap<String, f64>,
}

/// How a dimensional key converts to SI.
#[derive(Clone, Copy)]
enum Dimension {
    Length,
    Force,
    Pressure,
    Speed,
    Angle,
    Mass,
}

/// The dimensional keys of section 12 (everything else is used as written).
fn dimension_of(key: &str) -> Option<Dimension> {
    Some(match key {
        "UNLOADED_RADIUS" | "WIDTH" | "RIM_RADIUS" | "RIM_WIDTH" | "BOTTOM_OFFST" => {
            Dimension::Length
        }
        "FNOMIN" | "FZMIN" | "FZMAX" => Dimension::Force,
        "INFLPRES" | "NOMPRES" | "PRESMIN" | "PRESMAX" => Dimension::Pressure,
        "LONGVL" | "VXLOW" => Dimension::Speed,
        "ALPMIN" | "ALPMAX" | "CAMMIN" | "CAMMAX" => Dimension::Angle,
        "MASS" | "BELT_MASS" => Dimension::Mass,
        _ => return None,
    })
}

/// SI factors of the `[UNITS]` section (defaults: SI).
struct Units {
    length: f64,
    force: f64,
    angle: f64,
    mass: f64,
    time: f64,
    pressure: f64,
}

impl Units {
    fn factor(&self, d: Dimension) -> f64 {
        match d {
            Dimension::Length => self.length,
            Dimension::Force => self.force,
            Dimension::Pressure => self.pressure,
            Dimension::Speed => self.length / self.time,
            Dimension::Angle => self.angle,
            Dimension::Mass => self.mass,
        }
    }

    fn set(&mut self, line: usize, quantity: &str, unit: &str) -> Result<(), TirError> {
        let u = unit.to_ascii_lowercase();
        let factor = match (quantity, u.as_str()) {
            ("LENGTH", "meter" | "metre" | "m") => Some(1.0),
            ("LENGTH", "mm" | "millimeter") => Some(1e-3),
            ("LENGTH", "cm" | "centimeter") => Some(1e-2),
            ("LENGTH", "km" | "kilometer") => Some(1e3),
            ("LENGTH", "inch" | "in") => Some(0.0254),
            ("LENGTH", "foot" | "feet" | "ft") => Some(0.3048),
            ("FORCE", "newton" | "n") => Some(1.0),
            ("FORCE", "kn" | "kilonewton") => Some(1e3),
            ("FORCE", "lbf") => Some(4.448_221_615_260_5),
            ("ANGLE", "radian" | "radians" | "rad") => Some(1.0),
            ("ANGLE", "deg" | "degree" | "degrees") => Some(std::f64::consts::PI / 180.0),
            ("MASS", "kg" | "kilogram") => Some(1.0),
            ("MASS", "gram" | "g") => Some(1e-3),
            ("MASS", "lbm") => Some(0.453_592_37),
            ("TIME", "second" | "seconds" | "s") => Some(1.0),
            ("TIME", "milli" | "millisecond" | "ms") => Some(1e-3),
            ("PRESSURE", "pascal" | "pa") => Some(1.0),
            ("PRESSURE", "kpa") => Some(1e3),
            ("PRESSURE", "bar") => Some(1e5),
            ("PRESSURE", "psi") => Some(6_894.757_293_168),
            _ => None,
        };
        let known = ["LENGTH", "FORCE", "ANGLE", "MASS", "TIME", "PRESSURE"];
        let Some(factor) = factor else {
            if known.contains(&quantity) {
                return Err(TirError::UnknownUnit {
                    line,
                    quantity: quantity.to_owned(),
                    unit: unit.to_owned(),
                });
            }
            return Ok(()); // another [UNITS] entry (none is defined): nothing to convert
        };
        let slot = match quantity {
            "LENGTH" => &mut self.length,
            "FORCE" => &mut self.force,
            "ANGLE" => &mut self.angle,
            "MASS" => &mut self.mass,
            "TIME" => &mut self.time,
            _ => &mut self.pressure,
        };
        *slot = factor;
        Ok(())
    }
}

/// A value as written: a quoted string, a bare token or nothing.
enum Raw<'a> {
    Quoted(&'a str),
    Bare(&'a str),
    Empty,
}

/// Splits `value  $ comment` into the value, honouring quotes (`$` inside quotes is text).
fn split_value(line: usize, rest: &str) -> Result<Raw<'_>, TirError> {
    let rest = rest.trim_start();
    if let Some(inner) = rest.strip_prefix('\'').or_else(|| rest.strip_prefix('"')) {
        let quote = rest.as_bytes()[0] as char;
        let end = inner
            .find(quote)
            .ok_or(TirError::UnterminatedQuote { line })?;
        return Ok(Raw::Quoted(inner[..end].trim()));
    }
    let value = rest.split('$').next().unwrap_or("").trim();
    Ok(if value.is_empty() {
        Raw::Empty
    } else {
        Raw::Bare(value)
    })
}

fn is_key(s: &str) -> bool {
    !s.is_empty() && s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// A number of the file (`1.75e+005`, `-0.96`, `61`); `d` exponents as in Fortran too.
fn parse_number(text: &str) -> Option<f64> {
    let v: f64 = text.replace(['d', 'D'], "e").parse().ok()?;
    v.is_finite().then_some(v)
}

impl TirFile {
    /// Reads the text of a `.tir` file (model.md section 12).
    ///
    /// # Errors
    /// A [`TirError`] naming the line (or the missing key) of the first problem.
    pub fn parse(text: &str) -> Result<Self, TirError> {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let mut units = Units {
            length: 1.0,
            force: 1.0,
            angle: 1.0,
            mass: 1.0,
            time: 1.0,
            pressure: 1.0,
        };
        // key → (line, raw number as written); converted once all [UNITS] are known.
        let mut numbers: HashMap<String, (usize, f64)> = HashMap::new();
        let mut fittyp: Option<(usize, String)> = None;
        let mut side: Option<(usize, String)> = None;
        let mut section = String::new();

        for (index, raw_line) in text.lines().enumerate() {
            let line = index + 1;
            let trimmed = raw_line.trim();
            if trimmed.is_empty() || trimmed.starts_with('$') || trimmed.starts_with('!') {
                continue;
            }
            if let Some(after) = trimmed.strip_prefix('[') {
                let name = after
                    .split('$')
                    .next()
                    .and_then(|s| s.trim_end().strip_suffix(']'))
                    .filter(|n| is_key(n.trim()));
                match name {
                    Some(n) => section = n.trim().to_ascii_uppercase(),
                    None => {
                        return Err(TirError::Unreadable {
                            line,
                            text: trimmed.to_owned(),
                        });
                    }
                }
                continue;
            }
            if section == "SHAPE" {
                continue; // the radial/width table is not used
            }
            let Some((key, rest)) = trimmed.split_once('=').filter(|(k, _)| is_key(k.trim()))
            else {
                return Err(TirError::Unreadable {
                    line,
                    text: trimmed.to_owned(),
                });
            };
            let key = key.trim().to_ascii_uppercase();
            let value = split_value(line, rest)?;
            if section == "UNITS" {
                match value {
                    Raw::Quoted(u) | Raw::Bare(u) => units.set(line, &key, u)?,
                    Raw::Empty => {}
                }
                continue;
            }
            match (key.as_str(), value) {
                (_, Raw::Empty) => {}
                ("TYRESIDE", Raw::Quoted(v) | Raw::Bare(v)) => side = Some((line, v.to_owned())),
                ("FITTYP", Raw::Quoted(v) | Raw::Bare(v)) => fittyp = Some((line, v.to_owned())),
                (_, Raw::Quoted(_)) => {} // text fields (FILE_TYPE, …) carry no physics
                (_, Raw::Bare(v)) => {
                    let number = parse_number(v).ok_or_else(|| TirError::NotANumber {
                        line,
                        key: key.clone(),
                        value: v.to_owned(),
                    })?;
                    if let Some(&(first_line, _)) = numbers.get(&key) {
                        return Err(TirError::DuplicateKey {
                            line,
                            key,
                            first_line,
                        });
                    }
                    numbers.insert(key, (line, number));
                }
            }
        }

        let (fit_line, fit_text) = fittyp.ok_or(TirError::Missing { key: "FITTYP" })?;
        let fittyp = match parse_number(&fit_text) {
            Some(v) if v == 61.0 || v == 62.0 => v as u32,
            _ => {
                return Err(TirError::UnsupportedFittyp {
                    line: fit_line,
                    value: fit_text,
                });
            }
        };
        let side = match side {
            None => TyreSide::Symmetric,
            Some((line, v)) => match v.to_ascii_uppercase().as_str() {
                "LEFT" => TyreSide::Left,
                "RIGHT" => TyreSide::Right,
                "SYMMETRIC" => TyreSide::Symmetric,
                _ => return Err(TirError::UnknownSide { line, value: v }),
            },
        };

        let values: HashMap<String, f64> = numbers
            .iter()
            .map(|(k, &(_, v))| {
                let si = dimension_of(k).map_or(v, |d| v * units.factor(d));
                (k.clone(), si)
            })
            .collect();

        let (fnomin_line, _) = *numbers
            .get("FNOMIN")
            .ok_or(TirError::Missing { key: "FNOMIN" })?;
        let fnomin = values["FNOMIN"];
        if fnomin <= 0.0 {
            return Err(TirError::NotPositive {
                line: fnomin_line,
                key: "FNOMIN",
                value: fnomin,
            });
        }
        let nompres = values.get("NOMPRES").copied();
        if let Some(&(line, _)) = numbers.get("NOMPRES")
            && nompres.is_some_and(|p| p <= 0.0)
        {
            return Err(TirError::NotPositive {
                line,
                key: "NOMPRES",
                value: values["NOMPRES"],
            });
        }
        let needs_pressure = values.iter().any(|(k, &v)| k.starts_with("PP") && v != 0.0);
        if needs_pressure && nompres.is_none() {
            return Err(TirError::Missing { key: "NOMPRES" });
        }
        let inflpres = values.get("INFLPRES").copied().or(nompres);
        Ok(Self {
            fittyp,
            side,
            fnomin,
            nompres,
            inflpres,
            values,
        })
    }

    /// A key's value in SI, as read (`None` when missing or empty). `name` is
    /// case-insensitive.
    pub fn get(&self, name: &str) -> Option<f64> {
        self.values.get(&name.to_ascii_uppercase()).copied()
    }

    /// A Magic Formula coefficient with the section 12 defaults: a missing λ
    /// (`[SCALING_COEFFICIENTS]` name, starting with `L`) is 1, a missing Q_RE0 is 1,
    /// any other missing coefficient is 0. Dimensionless or per radian as written.
    pub fn coefficient(&self, name: &str) -> f64 {
        let upper = name.to_ascii_uppercase();
        self.values.get(&upper).copied().unwrap_or_else(|| {
            if upper.starts_with('L') || upper == "Q_RE0" {
                1.0
            } else {
                0.0
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MF61: &str = include_str!("../../../tyres/MagicFormula61_Parameters.tir");
    const MF62: &str = include_str!("../../../tyres/MagicFormula62_Parameters.tir");

    /// A minimal valid file with `body` appended.
    fn with(body: &str) -> String {
        format!("[MODEL]\nFITTYP = 61\n[VERTICAL]\nFNOMIN = 4000\n{body}")
    }

    fn parse(text: &str) -> TirFile {
        TirFile::parse(text).unwrap_or_else(|e| panic!("{e}"))
    }

    #[test]
    fn sample_files_read_with_their_values() {
        let f = parse(MF61);
        assert_eq!(f.fittyp, 61);
        assert_eq!(f.side, TyreSide::Right);
        assert_eq!(f.fnomin, 6752.0);
        assert_eq!(f.nompres, Some(260_000.0));
        assert_eq!(f.inflpres, Some(260_000.0));
        assert_eq!(f.get("unloaded_radius"), Some(0.3943));
        assert_eq!(f.get("ALPMIN"), Some(-0.96));
        // [INERTIA] MASS is the tyre's mass; [UNITS] MASS ('kg') is a unit.
        assert_eq!(f.get("MASS"), Some(17.451));
        let g = parse(MF62);
        assert_eq!(g.fittyp, 62);
        assert_eq!(g.fnomin, 6752.0);
        // Both files share the force coefficients.
        for key in ["PCX1", "PDX1", "PKY1", "PEY1", "RBX1", "PPX1", "LMUY"] {
            assert_eq!(f.get(key), g.get(key), "{key}");
            assert!(f.get(key).is_some(), "{key}");
        }
    }

    #[test]
    fn defaults_for_missing_coefficients() {
        let f = parse(&with("PCX1 = 1.6\nLMUX = 0.9\n"));
        assert_eq!(f.coefficient("PCX1"), 1.6);
        assert_eq!(f.coefficient("lmux"), 0.9);
        assert_eq!(f.coefficient("PDX1"), 0.0);
        assert_eq!(f.coefficient("LMUY"), 1.0);
        assert_eq!(f.coefficient("Q_RE0"), 1.0);
        assert_eq!(f.side, TyreSide::Symmetric);
        assert_eq!(f.nompres, None);
        assert_eq!(f.inflpres, None);
    }

    #[test]
    fn empty_value_is_missing() {
        let f = parse(&with("PDX1 =          $ nothing\nLKY =\n"));
        assert_eq!(f.get("PDX1"), None);
        assert_eq!(f.coefficient("PDX1"), 0.0);
        assert_eq!(f.coefficient("LKY"), 1.0);
    }

    #[test]
    fn crlf_and_case_insensitive_keys() {
        let text = with("pcx1 = 1.5 $ shape\nTyreSide = 'left'\n").replace('\n', "\r\n");
        let f = parse(&text);
        assert_eq!(f.get("PCX1"), Some(1.5));
        assert_eq!(f.side, TyreSide::Left);
        assert_eq!(f.fnomin, 4000.0);
    }

    #[test]
    fn the_crlf_sample_reads_as_the_lf_one() {
        assert_eq!(parse(&MF61.replace('\n', "\r\n")), parse(MF61));
    }

    #[test]
    fn units_convert_the_dimensional_keys_only() {
        let text = "[UNITS]\nLENGTH = 'mm'\nFORCE = 'kN'\nANGLE = 'deg'\nPRESSURE = 'bar'\n\
                    MASS = 'gram'\nTIME = 'milli'\n\
                    [MODEL]\nFITTYP = 62\nLONGVL = 16.6\n[DIMENSION]\nUNLOADED_RADIUS = 394.3\n\
                    [OPERATING_CONDITIONS]\nNOMPRES = 2.6\n[INERTIA]\nMASS = 17451\n\
                    [VERTICAL]\nFNOMIN = 6.752\n[VERTICAL_FORCE_RANGE]\nFZMAX = 18\n\
                    [SLIP_ANGLE_RANGE]\nALPMAX = 30\n[INCLINATION_ANGLE_RANGE]\nCAMMIN = -10\n\
                    [LATERAL_COEFFICIENTS]\nPKY1 = -15.3\nPPY1 = -0.6\n";
        let f = parse(text);
        let close = |a: Option<f64>, b: f64| (a.unwrap() - b).abs() <= 1e-12 * b.abs();
        assert!(close(f.get("UNLOADED_RADIUS"), 0.3943));
        assert!(close(Some(f.fnomin), 6752.0));
        assert!(close(f.get("FZMAX"), 18_000.0));
        assert!(close(f.nompres, 260_000.0));
        assert!(close(f.inflpres, 260_000.0));
        assert!(close(f.get("ALPMAX"), 30f64.to_radians()));
        assert!(close(f.get("CAMMIN"), -10f64.to_radians()));
        assert!(close(f.get("MASS"), 17.451));
        // 16.6 mm/ms = 16.6 m/s.
        assert!(close(f.get("LONGVL"), 16.6));
        // Coefficients are used as written.
        assert_eq!(f.get("PKY1"), Some(-15.3));
        assert_eq!(f.get("PPY1"), Some(-0.6));
    }

    #[test]
    fn units_may_come_after_the_values() {
        let f = parse(&with("[UNITS]\nFORCE = 'kN'\n"));
        assert_eq!(f.fnomin, 4_000_000.0);
    }

    #[test]
    fn dollar_inside_quotes_is_text_and_comment_lines_are_skipped() {
        let text = with(
            "! a bang comment line\n   $ an indented dollar line\n\
             [MDI_HEADER]\nFILE_TYPE = 'tir $ not a comment'  $ a comment\n\
             COMMENT = \"say = 'x' $ y\"\nPDX1 = 1.2$tight comment\n",
        );
        let f = parse(&text);
        assert_eq!(f.get("PDX1"), Some(1.2));
    }

    #[test]
    fn shape_tables_are_skipped() {
        let f = parse(&with(
            "[SHAPE]\n{radial width}\n 1.0 0.0\n 1.0 0.4\n[LONGITUDINAL_COEFFICIENTS]\nPCX1 = 1.7\n",
        ));
        assert_eq!(f.get("PCX1"), Some(1.7));
    }

    #[test]
    fn the_same_key_in_two_sections() {
        // MASS in [UNITS] (a unit) and in [INERTIA] (a mass) are different quantities.
        let f = parse(&with("[UNITS]\nMASS = 'kg'\n[INERTIA]\nMASS = 9.5\n"));
        assert_eq!(f.get("MASS"), Some(9.5));
        // A coefficient given twice is ambiguous: an error naming both lines.
        let e = TirFile::parse(&with("[A]\nPCX1 = 1\n[B]\nPCX1 = 2\n")).unwrap_err();
        assert_eq!(
            e,
            TirError::DuplicateKey {
                line: 8,
                key: "PCX1".into(),
                first_line: 6
            }
        );
    }

    #[test]
    fn numbers_in_exponent_forms() {
        let f = parse(&with("PDX1 = 1.75e+005\nPDX2 = -2.5E-3\nPDX3 = 3\n"));
        assert_eq!(f.get("PDX1"), Some(175_000.0));
        assert_eq!(f.get("PDX2"), Some(-0.0025));
        assert_eq!(f.get("PDX3"), Some(3.0));
    }

    #[test]
    fn errors_name_their_line_or_key() {
        let check = |text: &str, expected: TirError| {
            let e = TirFile::parse(text).unwrap_err();
            assert_eq!(e, expected, "{text}");
            let msg = e.to_string();
            assert!(!msg.is_empty());
        };
        check(
            &with("PKY1 = -15.x\n"),
            TirError::NotANumber {
                line: 5,
                key: "PKY1".into(),
                value: "-15.x".into(),
            },
        );
        check(
            "[MODEL]\nFITTYP = 6\n[VERTICAL]\nFNOMIN = 4000\n",
            TirError::UnsupportedFittyp {
                line: 2,
                value: "6".into(),
            },
        );
        check(
            "[MODEL]\nFITTYP = 61\n",
            TirError::Missing { key: "FNOMIN" },
        );
        check(
            "[VERTICAL]\nFNOMIN = 4000\n",
            TirError::Missing { key: "FITTYP" },
        );
        check(
            "[MODEL]\nFITTYP = 61\n[VERTICAL]\nFNOMIN = 0\n",
            TirError::NotPositive {
                line: 4,
                key: "FNOMIN",
                value: 0.0,
            },
        );
        check(
            &with("this line is nonsense\n"),
            TirError::Unreadable {
                line: 5,
                text: "this line is nonsense".into(),
            },
        );
        check(
            &with("[BROKEN\n"),
            TirError::Unreadable {
                line: 5,
                text: "[BROKEN".into(),
            },
        );
        check(
            &with("FILE_TYPE = 'tir\n"),
            TirError::UnterminatedQuote { line: 5 },
        );
        check(&with("PPX1 = 0.3\n"), TirError::Missing { key: "NOMPRES" });
        check(
            &with("[UNITS]\nLENGTH = 'furlong'\n"),
            TirError::UnknownUnit {
                line: 6,
                quantity: "LENGTH".into(),
                unit: "furlong".into(),
            },
        );
        check(
            &with("TYRESIDE = 'UP'\n"),
            TirError::UnknownSide {
                line: 5,
                value: "UP".into(),
            },
        );
        assert_eq!(
            TirError::NotANumber {
                line: 212,
                key: "PKY1".into(),
                value: "x".into()
            }
            .to_string(),
            "line 212: PKY1 is not a number: \"x\""
        );
    }

    #[test]
    fn zero_pressure_coefficients_need_no_nompres() {
        let f = parse(&with("PPX1 = 0\nINFLPRES = 2e5\n"));
        assert_eq!(f.nompres, None);
        assert_eq!(f.inflpres, Some(200_000.0));
    }
}
