//! The morphing problem's exact derivatives (adjoint) against central differences of its own
//! responses, and the identity of its responses with and without derivatives.

use optim_core::Problem;
use uvlm3d::morphing::{
    DerivativeSource, InputPower, MeansDefinition, MorphingParametrisation, MorphingProblem,
};
use uvlm3d::{Camber, FlappingCase, LoadMethod, WakeModel};

fn case(camber: Camber, wake: WakeModel) -> FlappingCase {
    FlappingCase {
        chordwise: 2,
        spanwise: 4,
        steps_per_cycle: 12,
        cycles: 2,
        wake,
        camber,
        ..FlappingCase::table_5_1()
    }
}

fn problem(p: MorphingParametrisation, wake: WakeModel) -> MorphingProblem {
    let def = MeansDefinition {
        loads: LoadMethod::KuttaJoukowski,
        power: InputPower::ForwardFlight,
    };
    MorphingProblem::new(case(Camber::naca4(8, 3).unwrap(), wake), p, def).unwrap()
}

#[test]
fn responses_with_derivatives_are_the_responses_bit_for_bit() {
    for (p, x) in [
        (MorphingParametrisation::case_1(), vec![0.0; 4]),
        (
            MorphingParametrisation::case_1(),
            vec![6.67, 10.0, 0.607, -88.89],
        ),
        (
            MorphingParametrisation::case_2(),
            vec![
                3.0, -2.0, 1.0, 0.5, -4.0, 2.0, 0.0, 0.1, -0.2, 0.3, 0.0, -0.1, 0.2, 0.05,
            ],
        ),
    ] {
        let pr = problem(p, WakeModel::Prescribed);
        let a = pr.evaluate(&x).unwrap();
        let (b, _) = pr.evaluate_with_derivatives(&x).unwrap();
        assert_eq!(a, b, "{p:?}");
    }
}

#[test]
fn design_derivatives_equal_central_differences() {
    // Case 1 ({A, ψ} of β₁ and γ_b1) and Case 2 (14 spline values), both wakes; at the
    // no-morphing point (every mode present with zero amplitude) and inside the box.
    let cases = [
        (MorphingParametrisation::case_1(), vec![0.0; 4], [1e-4; 4]),
        (
            MorphingParametrisation::case_1(),
            vec![6.67, 10.0, 0.607, -88.89],
            [1e-4, 1e-3, 1e-5, 1e-3],
        ),
        (
            MorphingParametrisation::case_2(),
            vec![
                3.0, -2.0, 1.0, 0.5, -4.0, 2.0, 0.0, 0.1, -0.2, 0.3, 0.0, -0.1, 0.2, 0.05,
            ],
            [1e-4; 4],
        ),
    ];
    for wake in [WakeModel::Prescribed, WakeModel::Free] {
        for (p, x, steps) in &cases {
            let pr = problem(*p, wake);
            let (r, d) = pr.evaluate_with_derivatives(x).unwrap();
            let n = x.len();
            for j in 0..n {
                // design units: degrees and chords; steps of 1e-4 keep the central difference's
                // truncation O(h²) and round-off O(1e-16/h) below 1e-8 of the responses' scale
                // (not smaller: the bound segments' cut-off, ε = 1e-8 chord, puts jumps of
                // O(ε) into the responses of a straight wing, which a step ≲ 1e-5 sees)
                let h = steps[j % 4];
                let (mut xp, mut xm) = (x.clone(), x.clone());
                xp[j] += h;
                xm[j] -= h;
                let (a, b) = (pr.evaluate(&xp).unwrap(), pr.evaluate(&xm).unwrap());
                let fd = [
                    (a.objective - b.objective) / (2.0 * h),
                    (a.constraints[0] - b.constraints[0]) / (2.0 * h),
                    (a.constraints[1] - b.constraints[1]) / (2.0 * h),
                ];
                let ad = [d.objective[j], d.constraints[j], d.constraints[n + j]];
                let scale = [
                    r.objective.abs(),
                    r.constraints[0].abs(),
                    r.constraints[1].abs(),
                ];
                for c in 0..3 {
                    // relative to the response per unit of design variable: 1e-6 of it
                    assert!(
                        (ad[c] - fd[c]).abs() <= 1e-6 * scale[c].max(fd[c].abs()),
                        "{wake:?} {p:?} x{j} response {c}: adjoint {} vs difference {}",
                        ad[c],
                        fd[c]
                    );
                }
            }
        }
    }
}

#[test]
fn finite_differences_switch_off_the_derivatives_and_keep_the_fingerprint() {
    let pr = problem(MorphingParametrisation::case_1(), WakeModel::Prescribed);
    let adj = pr.fingerprint();
    assert!(pr.has_derivatives());
    let fd = pr.with_derivatives(DerivativeSource::FiniteDifferences);
    assert!(!fd.has_derivatives());
    assert_ne!(fd.fingerprint(), adj);
    assert!(!fd.fingerprint().contains("adjoint"));
}
