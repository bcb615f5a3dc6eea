//! The built-in cars: a set-up and a default MAP grid that fits each.
//!
//! The set-ups are the JSON files of `presets/` at the repository root, embedded at
//! compile time so the binary needs no data directory. The grid is the one the service
//! uses when a request for a preset gives none.

use std::sync::LazyLock;

use super::grid::{Grid, StepRange};
use super::schema::SetUp;
use crate::request::parse_setup;

/// A built-in car.
#[derive(Clone, Debug, PartialEq)]
pub struct Preset {
    /// Identifier used in URLs and on the command line: `formula`, `gp2`, `fsae`, `road`,
    /// and the Magic Formula variants `formula-mf`, `gp2-mf`, `fsae-mf`.
    pub id: &'static str,
    /// One line saying what the car is.
    pub description: &'static str,
    /// The validated set-up.
    pub setup: SetUp,
    /// The default grid for this car (speeds in m/s, steer in deg, levels in m/s²).
    pub grid: Grid,
}

/// All presets, in the order formula, gp2, fsae, road, formula-mf, gp2-mf, fsae-mf.
/// Built on first use.
pub fn presets() -> &'static [Preset] {
    &PRESETS
}

/// The preset with this `id`, if any.
pub fn preset(id: &str) -> Option<&'static Preset> {
    presets().iter().find(|preset| preset.id == id)
}

static PRESETS: LazyLock<Vec<Preset>> =
    LazyLock::new(|| SOURCES.iter().map(Source::build).collect());

/// What a preset is made of before its JSON is parsed.
struct Source {
    id: &'static str,
    description: &'static str,
    json: &'static str,
    grid: fn() -> Grid,
}

impl Source {
    fn build(&self) -> Preset {
        // The embedded files are fixed at compile time and the test
        // `every_preset_parses_and_validates` parses and validates each of them, so this
        // cannot fail in a build whose tests pass.
        let setup = parse_setup(self.json).expect("embedded presets are valid set-ups");
        Preset {
            id: self.id,
            description: self.description,
            setup,
            grid: (self.grid)(),
        }
    }
}

const SOURCES: [Source; 7] = [
    Source {
        id: "formula",
        description: "2013-like Formula car: high downforce, open differential",
        json: include_str!("../../presets/formula.json"),
        grid: formula_grid,
    },
    Source {
        id: "gp2",
        description: "GP2-like single-seater: somewhat less downforce than the Formula car, \
                      limited-slip differential (torque bias ratio 2.5)",
        json: include_str!("../../presets/gp2.json"),
        grid: gp2_grid,
    },
    Source {
        id: "fsae",
        description: "Formula Student car: light and short, with wings, limited-slip \
                      differential (torque bias ratio 2.5)",
        json: include_str!("../../presets/fsae.json"),
        grid: fsae_grid,
    },
    Source {
        id: "road",
        description: "Rear-drive road car: no wings, locked differential",
        json: include_str!("../../presets/road.json"),
        grid: road_grid,
    },
    Source {
        id: "formula-mf",
        description: "The formula car on the race_slick Magic Formula tyre (all four \
                      wheels, the file's pressure)",
        json: include_str!("../../presets/formula-mf.json"),
        grid: formula_grid,
    },
    Source {
        id: "gp2-mf",
        description: "The GP2-like car on the race_slick Magic Formula tyre (all four \
                      wheels, the file's pressure)",
        json: include_str!("../../presets/gp2-mf.json"),
        grid: gp2_grid,
    },
    Source {
        id: "fsae-mf",
        description: "The Formula Student car on the fsae_slick Magic Formula tyre (all \
                      four wheels, the file's pressure)",
        json: include_str!("../../presets/fsae-mf.json"),
        grid: fsae_grid,
    },
];

fn formula_grid() -> Grid {
    grid(
        steps(20.0, 80.0, 2.0),
        steps(0.0, 15.0, 0.05),
        steps(2.0, 40.0, 2.0),
    )
}

fn gp2_grid() -> Grid {
    grid(
        steps(20.0, 80.0, 2.0),
        steps(0.0, 12.0, 0.05),
        steps(2.0, 40.0, 2.0),
    )
}

fn fsae_grid() -> Grid {
    grid(
        steps(5.0, 35.0, 1.0),
        steps(0.0, 25.0, 0.1),
        steps(2.0, 30.0, 2.0),
    )
}

/// 9 and 54 m/s are the speeds of the chapter's road-car figures (7.20, 7.22).
fn road_grid() -> Grid {
    grid(
        steps(9.0, 54.0, 3.0),
        steps(0.0, 20.0, 0.1),
        steps(1.0, 10.0, 1.0),
    )
}

fn steps(from: f64, to: f64, step: f64) -> StepRange {
    StepRange { from, to, step }
}

/// A grid with speeds (m/s) and lateral-acceleration levels (m/s²) from ranges and
/// constant-steer lines at every whole degree from 1 to the end of the steer range.
fn grid(speeds: StepRange, steer_deg: StepRange, ay_levels: StepRange) -> Grid {
    // Whole degrees in (0, to]; the steer ranges here end on whole degrees.
    let last_line = steer_deg.to.floor() as u32;
    Grid {
        speeds: speeds.values(),
        steer_lines_deg: (1..=last_line).map(f64::from).collect(),
        steer_deg,
        ay_levels: ay_levels.values(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::request::{validate, validate_grid};

    #[test]
    fn every_preset_parses_and_validates() {
        // Parses the embedded JSON directly, so a bad file fails here with its error
        // rather than as a panic inside the LazyLock.
        for source in &SOURCES {
            let setup = parse_setup(source.json)
                .unwrap_or_else(|err| panic!("preset {}: {err}", source.id));
            assert_eq!(validate(&setup), Ok(()), "{}", source.id);
        }
        assert_eq!(presets().len(), 7);
    }

    #[test]
    fn every_default_grid_validates() {
        for preset in presets() {
            assert_eq!(validate_grid(&preset.grid), Ok(()), "{}", preset.id);
        }
    }

    #[test]
    fn lookup_by_id() {
        assert_eq!(preset("gp2").map(|p| p.setup.mass), Some(680.0));
        assert!(std::ptr::eq(
            preset("road").expect("road exists"),
            &presets()[3]
        ));
        assert!(preset("Formula").is_none(), "ids are case-sensitive");
        assert!(preset("").is_none());
    }

    #[test]
    fn descriptions_are_one_line() {
        for preset in presets() {
            assert!(!preset.description.is_empty(), "{}", preset.id);
            assert!(!preset.description.contains('\n'), "{}", preset.id);
            assert!(!preset.description.contains("  "), "{}", preset.id);
        }
    }

    #[test]
    fn each_preset_serialises_and_parses_back_equal() {
        for preset in presets() {
            let json = serde_json::to_string_pretty(&preset.setup).expect("a SetUp serialises");
            let back = parse_setup(&json).unwrap_or_else(|err| panic!("{}: {err}", preset.id));
            assert_eq!(back, preset.setup, "{}", preset.id);
        }
    }

    #[test]
    fn grids_serialise_and_parse_back_equal() {
        for preset in presets() {
            let json = serde_json::to_string(&preset.grid).expect("a Grid serialises");
            let back: Grid = serde_json::from_str(&json).expect("and parses back");
            assert_eq!(back, preset.grid, "{}", preset.id);
        }
    }

    /// (speeds first, last, count), (steer to, step, count), steer lines, (ay first,
    /// last, count).
    type Shape = (
        (f64, f64, usize),
        (f64, f64, usize),
        usize,
        (f64, f64, usize),
    );

    fn shape(grid: &Grid) -> Shape {
        let s = &grid.speeds;
        let steer = grid.steer_deg.values();
        let ay = &grid.ay_levels;
        (
            (s[0], s[s.len() - 1], s.len()),
            (grid.steer_deg.to, grid.steer_deg.step, steer.len()),
            grid.steer_lines_deg.len(),
            (ay[0], ay[ay.len() - 1], ay.len()),
        )
    }

    #[test]
    fn default_grids_fit_each_car() {
        let expected: [(&str, Shape); 7] = [
            (
                "formula",
                ((20.0, 80.0, 31), (15.0, 0.05, 301), 15, (2.0, 40.0, 20)),
            ),
            (
                "gp2",
                ((20.0, 80.0, 31), (12.0, 0.05, 241), 12, (2.0, 40.0, 20)),
            ),
            (
                "fsae",
                ((5.0, 35.0, 31), (25.0, 0.1, 251), 25, (2.0, 30.0, 15)),
            ),
            (
                "road",
                ((9.0, 54.0, 16), (20.0, 0.1, 201), 20, (1.0, 10.0, 10)),
            ),
            (
                "formula-mf",
                ((20.0, 80.0, 31), (15.0, 0.05, 301), 15, (2.0, 40.0, 20)),
            ),
            (
                "gp2-mf",
                ((20.0, 80.0, 31), (12.0, 0.05, 241), 12, (2.0, 40.0, 20)),
            ),
            (
                "fsae-mf",
                ((5.0, 35.0, 31), (25.0, 0.1, 251), 25, (2.0, 30.0, 15)),
            ),
        ];
        for (id, want) in expected {
            let grid = &preset(id).expect("preset exists").grid;
            assert_eq!(shape(grid), want, "{id}");
            assert_eq!(grid.steer_deg.from, 0.0, "{id}");
            // Steer lines are the whole degrees 1, 2, …, N.
            let whole: Vec<f64> = (1..=want.2).map(|k| k as f64).collect();
            assert_eq!(grid.steer_lines_deg, whole, "{id}");
        }
    }

    #[test]
    fn road_grid_holds_the_figure_speeds_exactly() {
        let speeds = &preset("road").expect("road exists").grid.speeds;
        assert!(speeds.contains(&9.0) && speeds.contains(&54.0));
    }

    #[test]
    fn preset_set_ups_match_their_descriptions() {
        use crate::setup::schema::Differential;
        let diff = |id| &preset(id).expect("exists").setup.driveline.differential;
        assert_eq!(diff("formula"), &Differential::Open);
        assert_eq!(diff("road"), &Differential::Locked);
        for id in ["gp2", "fsae"] {
            assert!(
                matches!(diff(id), Differential::LimitedSlip { efficiency, .. } if *efficiency == 0.4),
                "{id}: torque bias ratio 1/0.4 = 2.5"
            );
        }
        // Each MF variant is its car with only the tyres changed, on all four wheels.
        for (mf, base, tyre) in [
            ("formula-mf", "formula", "race_slick"),
            ("gp2-mf", "gp2", "race_slick"),
            ("fsae-mf", "fsae", "fsae_slick"),
        ] {
            let (mf, base) = (
                &preset(mf).expect("exists").setup,
                &preset(base).expect("exists").setup,
            );
            for axle in [&mf.front, &mf.rear] {
                let fields = axle.tyre.magic_formula().expect("an MF tyre").fields();
                assert_eq!(fields.tir_id.as_deref(), Some(tyre));
                assert_eq!(fields.pressure, None, "the file's pressure");
            }
            let mut same = mf.clone();
            same.name.clone_from(&base.name);
            same.front.tyre = base.front.tyre.clone();
            same.rear.tyre = base.rear.tyre.clone();
            assert_eq!(&same, base);
        }
        let road = &preset("road").expect("exists").setup.aero;
        assert_eq!(
            (road.front_downforce_area, road.rear_downforce_area),
            (0.0, 0.0)
        );
    }
}
