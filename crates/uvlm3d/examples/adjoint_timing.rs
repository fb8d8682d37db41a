//! Wall time of one simulation and one adjoint gradient on the Table 5.1 Case 3 design
//! (a quick look; the benchmark is `benches/uvlm3d_adjoint.rs`).
use std::time::Instant;
use uvlm3d::morphing::{MorphingParametrisation, MorphingProblem};
use uvlm3d::{Camber, FlappingCase, LoadMethod, WakeModel};
fn main() {
    let only = std::env::args().nth(1);
    let x: Vec<f64> = (0..28)
        .map(|k| {
            let r = ((k as f64 + 1.0) * 12.9898).sin();
            match k / 7 {
                0 | 1 => 10.0 * r,
                2 => 0.3 * r,
                _ => 0.05 * r,
            }
        })
        .collect();
    for wake in [WakeModel::Prescribed, WakeModel::Free] {
        if only.as_deref().is_some_and(|o| o != format!("{wake:?}")) {
            continue;
        }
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
        let t = Instant::now();
        p.simulate(&x).unwrap();
        let ts = t.elapsed().as_secs_f64();
        let t = Instant::now();
        p.simulate_with_gradients(&x).unwrap();
        let tg = t.elapsed().as_secs_f64();
        println!(
            "{wake:?}: simulation {ts:.3} s, gradient {tg:.3} s, ratio {:.2}",
            tg / ts
        );
    }
}
