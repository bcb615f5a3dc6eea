//! Speed of the solver: (a) one solve from a continuation predictor, (b) one
//! constant-speed line at 40 m/s, (c) the reference MAP of the solver issue; (a) and
//! (b) also with the Magic Formula 6.1 sample tyre on all four wheels (`_mf61`), (c)
//! also for the `formula-mf` preset (race_slick on all four wheels); (d) the sweep of
//! issue 11; (e) a yaw moment diagram against a MAP of as many points.
//!
//! Run with `cargo bench --bench solver`.

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use gripmap::map::line::{LineRequest, speed_line};
use gripmap::map::{MapRequest, compute};
use gripmap::model::Vehicle;
use gripmap::model::tyre::tir::TirFile;
use gripmap::model::tyre::{AnyTyre, MagicFormula6, MfOptions, Tyre};
use gripmap::setup::{Grid, SetUp, StepRange, preset};
use gripmap::solve::Problem;
use gripmap::solve::continuation::{hermite, hermite_crossing, trace};
use gripmap::solve::linear::linearise;
use gripmap::solve::newton::{Constraint, solve};
use gripmap::solve::problem::{DELTA, Y};
use std::hint::black_box;

fn formula() -> SetUp {
    preset("formula").expect("formula ships").setup.clone()
}

/// The reference grid: 20–80 m/s step 2, δ 0–12° step 0.05°, ã_y 2–40 step 2.
fn reference_grid() -> Grid {
    Grid {
        speeds: (0..31).map(|k| 20.0 + 2.0 * f64::from(k)).collect(),
        steer_deg: StepRange {
            from: 0.0,
            to: 12.0,
            step: 0.05,
        },
        steer_lines_deg: (1..=12).map(f64::from).collect(),
        ay_levels: (1..=20).map(|k| 2.0 * f64::from(k)).collect(),
    }
}

/// The `formula` preset with the MF 6.1 sample on all four wheels at its pressure.
fn formula_mf61() -> Vehicle<AnyTyre> {
    let file = TirFile::parse(include_str!("../tyres/MagicFormula61_Parameters.tir"))
        .expect("the sample reads");
    let tyre = MagicFormula6::new(&file, &MfOptions::default()).expect("default options");
    let tyre = AnyTyre::MagicFormula(Box::new(tyre));
    Vehicle::with_tyres(&formula(), [tyre.clone(), tyre])
}

fn single_solve(c: &mut Criterion) {
    solves(c, &Vehicle::new(&formula()), "");
    solves(c, &formula_mf61(), "_mf61");
}

fn solves<T: Tyre>(c: &mut Criterion, vehicle: &Vehicle<T>, suffix: &str) {
    let problem = Problem {
        vehicle,
        u: 40.0,
        ax_pseudo: 0.0,
    };
    let branch = trace(&problem, 12f64.to_radians(), &|| false).expect("not cancelled");
    // Every grid point of the line, predicted from the branch as the MAP does.
    let cases: Vec<(Y, f64)> = branch
        .points
        .windows(2)
        .map(|w| {
            let delta = 0.5 * (w[0].y[DELTA] + w[1].y[DELTA]);
            (
                hermite(&w[0], &w[1], hermite_crossing(&w[0], &w[1], DELTA, delta)),
                delta,
            )
        })
        .collect();
    let mut k = 0;
    c.bench_function(&format!("a_solve_from_predictor{suffix}"), |b| {
        b.iter_batched(
            || {
                k = (k + 1) % cases.len();
                cases[k]
            },
            |(start, delta)| {
                solve(&problem, black_box(start), Constraint::Delta(delta), 12).expect("converges")
            },
            BatchSize::SmallInput,
        )
    });
    let y = cases[cases.len() / 2].0;
    c.bench_function(&format!("residual_f64{suffix}"), |b| {
        b.iter(|| problem.residual(black_box(&y)))
    });
    c.bench_function(&format!("jacobian_dual6{suffix}"), |b| {
        b.iter(|| problem.jacobian(black_box(&y)))
    });
    // What every reported point adds: its modes and gradients (model.md 13, 14).
    let (x, delta) = problem.si(&y);
    c.bench_function(&format!("linearise{suffix}"), |b| {
        b.iter(|| linearise(vehicle, 40.0, 0.0, black_box(x), delta))
    });
}

fn one_line(c: &mut Criterion) {
    line(c, &Vehicle::new(&formula()), "");
    line(c, &formula_mf61(), "_mf61");
}

fn line<T: Tyre>(c: &mut Criterion, vehicle: &Vehicle<T>, suffix: &str) {
    let grid = reference_grid();
    let deltas = grid.steer_deg.values();
    let request = LineRequest {
        grid_deg: &deltas,
        steer_lines_deg: &grid.steer_lines_deg,
        ay_levels: &grid.ay_levels,
    };
    c.bench_function(&format!("b_line_40ms{suffix}"), |b| {
        b.iter(|| {
            speed_line(vehicle, black_box(40.0), 0.0, request, &|| false).expect("not cancelled")
        })
    });
}

fn reference_map(c: &mut Criterion) {
    let mut group = c.benchmark_group("c_reference_map");
    group.sample_size(20);
    // The section 4 tyre, and the `formula-mf` preset (race_slick on all four wheels).
    for id in ["formula", "formula-mf"] {
        let request = MapRequest {
            setup: preset(id).expect("ships").setup.clone(),
            grid: reference_grid(),
            ax_pseudo: 0.0,
        };
        group.bench_function(id, |b| {
            b.iter(|| compute(black_box(&request), &|_, _| {}, &|| false).expect("not cancelled"))
        });
    }
    group.finish();
}

/// Issue 11's sweep figure: one field (`rear.roll_stiffness`) over 20 values at the
/// reference grid's 31 speeds and steer range, as limit-only lines (goal: at most 25×
/// the reference MAP).
fn sweep(c: &mut Criterion) {
    let mut group = c.benchmark_group("d_sweep");
    group.sample_size(10);
    let base = preset("formula").expect("ships").setup.clone();
    let setups: Vec<SetUp> = (0..20)
        .map(|k| {
            let mut s = base.clone();
            s.rear.roll_stiffness = base.rear.roll_stiffness * (0.5 + 0.05 * f64::from(k));
            s
        })
        .collect();
    let refs: Vec<Option<&SetUp>> = setups.iter().map(Some).collect();
    let grid = reference_grid();
    let deltas = grid.steer_deg.values();
    group.bench_function("formula_rear_roll_20x31", |b| {
        b.iter(|| {
            gripmap::map::sweep::limits(
                black_box(&refs),
                &grid.speeds,
                &deltas,
                0.0,
                &|_, _| {},
                &|| false,
            )
            .expect("not cancelled")
        })
    });
    group.finish();
}

/// Issue 12's YMD figure: a yaw moment diagram of 41 β × 41 δ (both −10…10° step
/// 0.5°) at 40 m/s against a MAP of 41 speeds (20–60 m/s) × 41 steer values (0–10°
/// step 0.25°, no steer lines or ã_y levels), both on all threads (goal: the diagram
/// within 2× the MAP).
fn ymd_against_map(c: &mut Criterion) {
    let mut group = c.benchmark_group("e_ymd");
    group.sample_size(20);
    let setup = formula();
    let angles = StepRange {
        from: -10.0,
        to: 10.0,
        step: 0.5,
    };
    let diagram = gripmap::ymd::YmdRequest {
        setup: setup.clone(),
        u: 40.0,
        ax_pseudo: 0.0,
        beta_deg: angles.clone(),
        steer_deg: angles,
    };
    group.bench_function("ymd_41x41", |b| {
        b.iter(|| {
            gripmap::ymd::compute(black_box(&diagram), &|_, _| {}, &|| false)
                .expect("not cancelled")
        })
    });
    let map = MapRequest {
        setup,
        grid: Grid {
            speeds: (0..41).map(|k| 20.0 + f64::from(k)).collect(),
            steer_deg: StepRange {
                from: 0.0,
                to: 10.0,
                step: 0.25,
            },
            steer_lines_deg: vec![],
            ay_levels: vec![],
        },
        ax_pseudo: 0.0,
    };
    group.bench_function("map_41x41", |b| {
        b.iter(|| compute(black_box(&map), &|_, _| {}, &|| false).expect("not cancelled"))
    });
    group.finish();
}

/// Issue 11's sensitivity figure: every default numeric field of `formula` at the
/// reference grid's 31 speeds and steer range (goal: at most 3× the reference MAP).
fn sensitivity(c: &mut Criterion) {
    let mut group = c.benchmark_group("e_sensitivity");
    group.sample_size(10);
    let setup = preset("formula").expect("ships").setup.clone();
    let fields = gripmap::request::sensitivity::default_fields(&setup);
    let grid = reference_grid();
    let deltas = grid.steer_deg.values();
    group.bench_function("formula_all_fields_31", |b| {
        b.iter(|| {
            gripmap::map::sensitivity::sensitivities(
                black_box(&setup),
                &fields,
                &grid.speeds,
                &deltas,
                0.0,
                &[],
                &|| false,
            )
            .expect("not cancelled")
        })
    });
    group.finish();
}

criterion_group!(
    benches,
    single_solve,
    one_line,
    reference_map,
    sweep,
    ymd_against_map,
    sensitivity
);
criterion_main!(benches);
