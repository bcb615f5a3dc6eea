//! What the command line's subcommands do besides serving: turn their options into
//! the same typed request bodies the service deserialises, so both validate and
//! compute alike.

use crate::map::sensitivity::SensitivityAnswer;
use crate::model::tyre::curves::Curves;
use crate::request::analyze::AnalyzeBody;
use crate::request::body::{SpeedRange, Speeds, SteerRange};
use crate::request::map::MapBody;
use crate::request::sensitivity::{SensitivityBody, SensitivityPoint};
use crate::request::simulate::{InitialState, SimulateBody};
use crate::request::tyres::CurvesBody;
use crate::request::ymd::{AngleRange, YmdBody};
use crate::setup::{MagicFormulaFields, MagicFormulaTag, SetUp, TyreModel};

/// The car of a command: a preset id, or a set-up read from a file.
#[derive(Clone, Debug, PartialEq)]
pub enum Car {
    /// A preset id.
    Preset(String),
    /// A complete set-up.
    SetUp(Box<SetUp>),
}

impl Car {
    /// The body members `setup` and `preset` of this car (one of them given).
    fn members(self) -> (Option<SetUp>, Option<String>) {
        match self {
            Car::Preset(id) => (None, Some(id)),
            Car::SetUp(setup) => (Some(*setup), None),
        }
    }
}

/// A number of an option's text.
fn number(s: &str) -> Result<f64, String> {
    s.trim()
        .parse::<f64>()
        .map_err(|e| format!("`{}` is not a number: {e}", s.trim()))
}

/// A list `a,b,c` of numbers.
pub fn list(text: &str) -> Result<Vec<f64>, String> {
    text.split(',')
        .filter(|s| !s.trim().is_empty())
        .map(number)
        .collect()
}

/// A range `from:to:step`.
fn triple(text: &str) -> Result<(f64, f64, f64), String> {
    let parts: Vec<&str> = text.split(':').collect();
    let [from, to, step] = parts.as_slice() else {
        return Err(format!("`{text}`: a range is from:to:step"));
    };
    Ok((number(from)?, number(to)?, number(step)?))
}

/// Speeds, m/s: a list `a,b,c` or a range `from:to:step`.
pub fn speeds(text: &str) -> Result<Speeds, String> {
    if text.contains(':') {
        let (from, to, step) = triple(text)?;
        Ok(Speeds::Range(SpeedRange { from, to, step }))
    } else {
        list(text).map(Speeds::List)
    }
}

/// A steer grid `from:to:step`, deg.
pub fn steer_range(text: &str) -> Result<SteerRange, String> {
    let (from, to, step) = triple(text)?;
    Ok(SteerRange { from, to, step })
}

/// The grid and condition options of `gripmap map`.
#[derive(Clone, Debug, Default)]
pub struct GridOptions {
    /// `--speeds`, m/s: a list or a range.
    pub speeds: Option<String>,
    /// `--steer-deg`, a range, deg.
    pub steer_deg: Option<String>,
    /// `--steer-lines-deg`, a list, deg.
    pub steer_lines_deg: Option<String>,
    /// `--ay-levels`, a list, m/s².
    pub ay_levels: Option<String>,
    /// `--longitudinal-acceleration`, m/s².
    pub longitudinal_acceleration: Option<f64>,
    /// `--wheels`.
    pub wheels: bool,
}

/// Adds the option's name to an error about its text.
fn option<T>(
    name: &str,
    text: &Option<String>,
    read: fn(&str) -> Result<T, String>,
) -> Result<Option<T>, String> {
    text.as_deref()
        .map(read)
        .transpose()
        .map_err(|e| format!("--{name}: {e}"))
}

/// The `/v1/map` body of a car and options (only what was given).
pub fn map_body(car: Car, grid: &GridOptions) -> Result<MapBody, String> {
    let (setup, preset) = car.members();
    Ok(MapBody {
        setup,
        preset,
        saved: None,
        patch: None,
        speeds: option("speeds", &grid.speeds, speeds)?,
        steer_deg: option("steer-deg", &grid.steer_deg, steer_range)?,
        steer_lines_deg: option("steer-lines-deg", &grid.steer_lines_deg, list)?,
        ay_levels: option("ay-levels", &grid.ay_levels, list)?,
        ax_pseudo: grid.longitudinal_acceleration,
        wheels: grid.wheels.then_some(true),
        points: None,
    })
}

/// An angle grid `from:to:step` of the yaw moment diagram, deg (negative values
/// allowed).
pub fn angle_range(text: &str) -> Result<AngleRange, String> {
    let (from, to, step) = triple(text)?;
    Ok(AngleRange { from, to, step })
}

/// The `/v1/ymd` body of a car at speed `u` (m/s) with the β and δ grids
/// (`from:to:step`, deg; the body's defaults when not given) and a_x^p (m/s²).
pub fn ymd_body(
    car: Car,
    u: f64,
    beta_deg: &Option<String>,
    steer_deg: &Option<String>,
    longitudinal_acceleration: Option<f64>,
    wheels: bool,
) -> Result<YmdBody, String> {
    let (setup, preset) = car.members();
    Ok(YmdBody {
        setup,
        preset,
        saved: None,
        patch: None,
        u: Some(u),
        beta_deg: option("beta-deg", beta_deg, angle_range)?,
        steer_deg: option("steer-deg", steer_deg, angle_range)?,
        ax_pseudo: longitudinal_acceleration,
        wheels: wheels.then_some(true),
    })
}

/// The `/v1/setup/analyze` body of a car, speeds (m/s and km/h) and a lateral load.
pub fn analyze_body(
    car: Car,
    speeds: Vec<f64>,
    speeds_kmh: Vec<f64>,
    lateral_acceleration: Option<f64>,
    lateral_force: Option<f64>,
) -> AnalyzeBody {
    let (setup, preset) = car.members();
    AnalyzeBody {
        setup,
        preset,
        saved: None,
        patch: None,
        speeds: Some(speeds),
        speeds_kmh: Some(speeds_kmh),
        lateral_acceleration,
        lateral_force,
    }
}

/// What `gripmap simulate` was given besides the car.
#[derive(Clone, Debug, PartialEq)]
pub struct SimulateOptions {
    /// Initial forward speed, m/s.
    pub u: f64,
    /// Initial road-wheel steer, deg.
    pub delta_deg: Option<f64>,
    /// The manoeuvre, as JSON (`{"type": "ramp_steer", "to_deg": 2, "ramp_s": 20}`).
    pub manoeuvre: String,
    /// Simulated time, s.
    pub duration_s: f64,
    /// Output step, s.
    pub output_step_s: f64,
    /// Relative tolerance.
    pub rtol: Option<f64>,
    /// Pseudo longitudinal acceleration, m/s².
    pub longitudinal_acceleration: Option<f64>,
}

/// The `/v1/simulate` body of a car and options; the manoeuvre's JSON is read here
/// (its errors name the member).
pub fn simulate_body(car: Car, options: &SimulateOptions) -> Result<SimulateBody, String> {
    let manoeuvre = serde_json::from_str::<serde_json::Value>(&options.manoeuvre)
        .map_err(|e| format!("--manoeuvre is not JSON: {e}"))?;
    let manoeuvre = crate::request::parse_body(manoeuvre).map_err(|e| match e {
        crate::request::RequestError::Invalid(fields) => {
            let fields: Vec<String> = fields
                .iter()
                .map(|f| format!("{}: {}", f.path, f.message))
                .collect();
            format!("--manoeuvre: {}", fields.join("; "))
        }
        e => format!("--manoeuvre: {e}"),
    })?;
    let (setup, preset) = car.members();
    Ok(SimulateBody {
        setup,
        preset,
        saved: None,
        patch: None,
        initial: Some(InitialState {
            u: options.u,
            delta_deg: options.delta_deg,
        }),
        manoeuvre: Some(manoeuvre),
        duration_s: Some(options.duration_s),
        output_step_s: Some(options.output_step_s),
        rtol: options.rtol,
        ax_pseudo: options.longitudinal_acceleration,
    })
}

/// The Magic Formula tyre of a `.tir` file's text, at the file's pressure: its
/// problems each on a line, `file: line N: …` (`file` names the file).
pub fn tir_tyre(file: &str, text: String) -> Result<TyreModel, String> {
    let fields = MagicFormulaFields {
        model: MagicFormulaTag::MagicFormula,
        tir: Some(text),
        tir_id: None,
        pressure: None,
        alpha_star: false,
        scaling: std::collections::BTreeMap::new(),
        tir_sha256: None,
    };
    crate::request::tyre::read_magic_formula(fields)
        .map(|mf| TyreModel::MagicFormula(Box::new(mf)))
        .map_err(|errors| {
            let lines: Vec<String> = errors
                .iter()
                .map(|e| match e.path.as_str() {
                    "tir" | "" => format!("{file}: {}", e.message),
                    path => format!("{file}: {path}: {}", e.message),
                })
                .collect();
            lines.join("\n")
        })
}

/// Puts `tyre` on all four wheels of a MAP body's car (`gripmap map --tir`): on a
/// set-up's axles, or for a preset as the merge patch a client would send
/// (`{"front": {"tire": …}, "rear": {"tire": …}}`, the preset's pressure, λ overrides
/// and α* removed, so the file's own pressure applies).
///
/// # Errors
/// A tyre that does not serialise (not expected), or a body without a car.
pub fn put_on_all_wheels(body: &mut MapBody, tyre: TyreModel) -> Result<(), String> {
    use serde_json::{Map, Value};
    if let Some(setup) = body.setup.as_mut() {
        setup.front.tyre = tyre.clone();
        setup.rear.tyre = tyre;
        return Ok(());
    }
    if body.preset.is_none() {
        return Err("give --preset or --setup".to_owned());
    }
    let mut object = serde_json::to_value(&tyre).map_err(|e| format!("the tyre: {e}"))?;
    if let Value::Object(members) = &mut object {
        for member in ["pressure", "scaling", "alpha_star"] {
            members.entry(member).or_insert(Value::Null);
        }
    }
    let mut patch = Map::new();
    for axle in ["front", "rear"] {
        let mut members = Map::new();
        members.insert("tire".to_owned(), object.clone());
        patch.insert(axle.to_owned(), Value::Object(members));
    }
    body.patch = Some(crate::request::body::SetUpPatch(patch));
    Ok(())
}

/// The `/v1/tires/curves` body of a tyre, `--fz` loads (N) and `--pressure` (Pa).
pub fn curves_body(tyre: TyreModel, fz: Option<Vec<f64>>, pressure: Option<f64>) -> CurvesBody {
    CurvesBody {
        tire: tyre,
        fz,
        pressure,
    }
}

/// The curves as CSV: one row per point, `curve,fz,x,y` with `curve` one of
/// `fy_alpha` (x α in deg, y F_y in N), `fx_kappa` (x κ, y F_x in N), `ellipse` (x F_x,
/// y F_y in N) and `mu_y_load` (x F_z in N, y μ_y; `fz` empty); `fz` is the curve's
/// load, N.
pub fn curves_csv(curves: &Curves) -> String {
    let mut out = String::from("curve,fz,x,y\n");
    let mut rows = |curve: &str, fz: Option<f64>, x: &[f64], y: &[f64]| {
        let fz = fz.map_or_else(String::new, |f| f.to_string());
        for (x, y) in x.iter().zip(y) {
            out.push_str(&format!("{curve},{fz},{x},{y}\n"));
        }
    };
    for c in &curves.fy_alpha {
        rows("fy_alpha", Some(c.fz), &c.alpha_deg, &c.fy);
    }
    for c in &curves.fx_kappa {
        rows("fx_kappa", Some(c.fz), &c.kappa, &c.fx);
    }
    for c in &curves.ellipse {
        rows("ellipse", Some(c.fz), &c.fx, &c.fy);
    }
    rows(
        "mu_y_load",
        None,
        &curves.mu_y_load.fz,
        &curves.mu_y_load.mu_y,
    );
    out
}

/// A point `u:delta_deg` of `gripmap sensitivity --points`.
pub fn sensitivity_point(text: &str) -> Result<SensitivityPoint, String> {
    let parts: Vec<&str> = text.split(':').collect();
    let [u, delta] = parts.as_slice() else {
        return Err(format!("`{text}`: a point is u:delta_deg"));
    };
    Ok(SensitivityPoint {
        u: number(u)?,
        delta_deg: number(delta)?,
    })
}

/// The `/v1/sensitivity` body of a car and options (only what was given).
pub fn sensitivity_body(
    car: Car,
    speeds_text: Option<&str>,
    steer_deg: Option<&str>,
    longitudinal_acceleration: Option<f64>,
    fields: Option<Vec<String>>,
    points: Option<Vec<SensitivityPoint>>,
) -> Result<SensitivityBody, String> {
    let (setup, preset) = car.members();
    Ok(SensitivityBody {
        setup,
        preset,
        saved: None,
        patch: None,
        speeds: speeds_text
            .map(speeds)
            .transpose()
            .map_err(|e| format!("--speeds: {e}"))?,
        steer_deg: steer_deg
            .map(steer_range)
            .transpose()
            .map_err(|e| format!("--steer-deg: {e}"))?,
        ax_pseudo: longitudinal_acceleration,
        fields,
        points,
    })
}

/// The table of `gripmap sensitivity --format table`: a header of speeds and limit
/// kinds, then one row per field: path, value, unit, and per speed the derivative of
/// the limit and its elasticity (`-` where null).
pub fn sensitivity_table(answer: &SensitivityAnswer) -> String {
    use std::fmt::Write as _;
    let cell = |v: Option<f64>| v.map_or("-".to_owned(), |v| format!("{v:.6e}"));
    let mut out = String::new();
    let _ = write!(out, "{:<36} {:>14} {:<8}", "field", "value", "unit");
    for l in &answer.limits {
        let _ = write!(
            out,
            " {:>14} {:>14}",
            format!("d/dp u={}", l.u),
            "elasticity"
        );
    }
    out.push('\n');
    let _ = write!(out, "{:<36} {:>14} {:<8}", "limit ay (kind)", "", "m/s²");
    for l in &answer.limits {
        let _ = write!(
            out,
            " {:>14} {:>14}",
            cell(l.ay),
            format!("{:?}", l.kind).to_lowercase()
        );
    }
    out.push('\n');
    for f in &answer.fields {
        let _ = write!(
            out,
            "{:<36} {:>14} {:<8}",
            f.path,
            format!("{}", f.value),
            f.unit
        );
        for (d, e) in f.d_limit_ay.iter().zip(&f.elasticity) {
            let _ = write!(out, " {:>14} {:>14}", cell(*d), cell(*e));
        }
        out.push('\n');
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lists_and_ranges() {
        assert_eq!(list("20, 30,40").expect("list"), [20.0, 30.0, 40.0]);
        assert_eq!(
            speeds("10:40:10").expect("range"),
            Speeds::Range(SpeedRange {
                from: 10.0,
                to: 40.0,
                step: 10.0
            })
        );
        assert_eq!(
            steer_range("0:12:0.05").expect("range"),
            SteerRange {
                from: 0.0,
                to: 12.0,
                step: 0.05
            }
        );
        assert!(steer_range("0:12").is_err());
        assert!(steer_range("1,2").is_err());
        assert!(list("a,b").expect_err("not numbers").contains("`a`"));
    }

    #[test]
    fn body_holds_only_what_was_given() {
        let grid = GridOptions {
            speeds: Some("30,50".into()),
            wheels: true,
            ..GridOptions::default()
        };
        let body = map_body(Car::Preset("gp2".into()), &grid).expect("body");
        assert_eq!(body.preset.as_deref(), Some("gp2"));
        assert_eq!(body.speeds, Some(Speeds::List(vec![30.0, 50.0])));
        assert_eq!(body.wheels, Some(true));
        assert_eq!(
            (
                body.steer_deg,
                body.steer_lines_deg,
                body.ay_levels,
                body.ax_pseudo
            ),
            (None, None, None, None)
        );
        let bad = GridOptions {
            ay_levels: Some("x".into()),
            ..GridOptions::default()
        };
        assert!(
            map_body(Car::Preset("gp2".into()), &bad)
                .expect_err("bad")
                .starts_with("--ay-levels")
        );
    }
}
