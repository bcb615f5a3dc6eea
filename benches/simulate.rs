//! Speed of the transient simulation (issue 12 item 2): the `formula` ramp steer
//! 0 → 2° over 20 s at 40 m/s with the default tolerance (rtol 1e-6), output every
//! 0.01 s (2001 samples), from the initial steady state to the serialisable answer;
//! and the frequency response at 200 frequencies.
//!
//! Run with `cargo bench --bench simulate`.

use criterion::{Criterion, criterion_group, criterion_main};
use gripmap::setup::{SetUp, preset};
use gripmap::simulate::{
    DEFAULT_RTOL, Linearisation, Manoeuvre, Simulation, frequency::log_spaced, frequency_response,
    simulate,
};
use std::hint::black_box;

fn formula() -> SetUp {
    preset("formula").expect("formula ships").setup.clone()
}

fn bench(c: &mut Criterion) {
    let setup = formula();
    let ramp = Simulation {
        u0: 40.0,
        delta0_deg: 0.0,
        ax_pseudo: 0.0,
        manoeuvre: Manoeuvre::RampSteer {
            to_deg: 2.0,
            ramp_s: 20.0,
        },
        duration_s: 20.0,
        output_step_s: 0.01,
        rtol: DEFAULT_RTOL,
    };
    c.bench_function("ramp_steer_20s", |b| {
        b.iter(|| simulate(black_box(&setup), black_box(&ramp), &|| false).expect("simulates"))
    });
    let frequencies = log_spaced(0.05, 20.0, 200);
    c.bench_function("frequency_response_200", |b| {
        b.iter(|| {
            frequency_response(
                black_box(&setup),
                40.0,
                0.0,
                0.0,
                Linearisation::HousingSpeed,
                &frequencies,
                &|| false,
            )
            .expect("response")
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
