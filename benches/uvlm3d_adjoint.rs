//! uvlm3d: cost of one exact gradient (discrete adjoint) against one simulation, side by side
//! in one run with the same thread count, on the Table 5.1 case (AR 6, 6 × 20 panels per half
//! wing with the root image, 40 steps per cycle, 3 cycles, NACA 83XX) with the 28-variable
//! spline morphing of Case 3 (Section 5.5.2), both wake models.
//!
//! `simulation`: one run (`FlappingCase::run_with_modes`). `gradient`: one run recording the
//! trajectory plus the backward sweep for the four cycle means (`cycle_mean_gradients`), from
//! which `η` and its gradient follow. The ratio gradient/simulation is the figure of merit;
//! forward differences would cost 29 simulations, central 57.
//!
//! `cargo bench -p aerorom --bench uvlm3d_adjoint`

use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::time::Duration;
use uvlm3d::morphing::{MorphingParametrisation, MorphingProblem};
use uvlm3d::{Camber, FlappingCase, LoadMethod, WakeModel};

/// A Case 3 design inside Table 5.6's box (twist breakpoints within ±10°, bending within
/// ±0.3 and ±0.05 chord).
fn design() -> Vec<f64> {
    (0..28)
        .map(|k| {
            let r = ((k as f64 + 1.0) * 12.9898).sin();
            match k / 7 {
                0 | 1 => 10.0 * r,
                2 => 0.3 * r,
                _ => 0.05 * r,
            }
        })
        .collect()
}

fn bench(c: &mut Criterion) {
    let x = design();
    let mut g = c.benchmark_group("uvlm3d_adjoint_table_5_1_case3");
    g.sample_size(10)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(20));
    for wake in [WakeModel::Prescribed, WakeModel::Free] {
        let case = FlappingCase {
            camber: Camber::naca4(8, 3).unwrap(),
            wake,
            ..FlappingCase::table_5_1()
        };
        let p = MorphingProblem::new(
            case,
            MorphingParametrisation::case_3(),
            LoadMethod::KuttaJoukowski,
        )
        .unwrap();
        let name = format!("{wake:?}").to_lowercase();
        g.bench_function(format!("{name}/simulation"), |b| {
            b.iter(|| black_box(p.simulate(black_box(&x)).unwrap().means.eta))
        });
        g.bench_function(format!("{name}/gradient"), |b| {
            b.iter(|| black_box(p.simulate_with_gradients(black_box(&x)).unwrap().1.eta[0]))
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
