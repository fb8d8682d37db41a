//! The printed optimal designs of Tables 5.4 (Case 1, NACA 83XX) and 5.5 (8 variables,
//! NACA 83XX and 00XX) evaluated in this model (the `ch5-morphing-opt` default case: Table 5.1
//! wing, root 5°, prescribed wake, Kutta–Joukowski, Eq. 5.21 power with forward flight) under
//! every combination of the conventions the dissertation does not state: twist sign, bending
//! sign, phase sign (lead or lag) and sine or cosine reference — 16 readings of each design.
//! `docs/chapter5-optimisation.md` reports the output.
//!
//! `cargo run --release -p uvlm3d --example printed_optima`
use uvlm3d::morphing::{InputPower, MeansDefinition, MorphingParametrisation, MorphingProblem};
use uvlm3d::{Camber, FlappingCase, LoadMethod, WakeModel};
fn wrap(p: f64) -> f64 {
    (p + 180.0).rem_euclid(360.0) - 180.0
}
fn main() {
    let def = MeansDefinition {
        loads: LoadMethod::KuttaJoukowski,
        power: InputPower::ForwardFlight,
    };
    for (name, camber, p, x) in [
        (
            "table5_4 83XX",
            Camber::naca4(8, 3).unwrap(),
            MorphingParametrisation::case_1(),
            vec![6.67f64, 10.0, 0.607, -88.89],
        ),
        (
            "table5_5 83XX",
            Camber::naca4(8, 3).unwrap(),
            MorphingParametrisation::trigonometric_all(),
            vec![15.3, 44.4, 7.28, 57.8, 0.462, -40.0, 0.298, -147.0],
        ),
        (
            "table5_5 00XX",
            Camber::Flat,
            MorphingParametrisation::trigonometric_all(),
            vec![18.2, 53.3, 6.71, -44.4, 0.431, -40.0, 0.299, -156.0],
        ),
    ] {
        let case = FlappingCase {
            camber,
            wake: WakeModel::Prescribed,
            ..FlappingCase::table_5_1()
        };
        let pr = MorphingProblem::new(case, p, def).unwrap();
        let bl = pr.baseline();
        let modes = x.len() / 2;
        let mut best = (f64::NEG_INFINITY, String::new());
        for combo in 0..16u32 {
            let (st, sb, sp, off) = (
                if combo & 1 == 0 { 1.0 } else { -1.0 },
                if combo & 2 == 0 { 1.0 } else { -1.0 },
                if combo & 4 == 0 { 1.0 } else { -1.0 },
                if combo & 8 == 0 { 0.0 } else { 90.0 },
            );
            let y: Vec<f64> = (0..x.len())
                .map(|k| {
                    let twist = (k / 2) < modes / 2;
                    if k % 2 == 0 {
                        x[k].abs()
                    } else {
                        // a negative sign of the amplitude is a half-period phase shift
                        let s = if twist { st } else { sb };
                        let extra = if s < 0.0 { 180.0 } else { 0.0 };
                        wrap(sp * x[k] + off + extra)
                    }
                })
                .collect();
            if let Ok(r) = pr.simulate(&y) {
                let line = format!(
                    "twist {st:+} bend {sb:+} phase {sp:+} ref +{off}°: eta {:.4} gain {:.3} cl {:.4}/{:.4} ct {:.4}/{:.4}",
                    r.means.eta,
                    r.means.eta / bl.eta,
                    r.means.cl,
                    bl.cl,
                    r.means.ct,
                    bl.ct
                );
                if r.means.eta > best.0 {
                    best = (r.means.eta, line.clone());
                }
                println!("{name} {line}");
            }
        }
        println!("BEST {name}: {}", best.1);
    }
}
