//! The reverse-mode kinematics derivatives (`point_vjp`, `frame_vjp`) against central finite
//! differences of `point`, with every kind of law parameter (trigonometric mean, amplitude and
//! phase, spline breakpoints, α) and both root-pitch conventions.

use kinematics::morphing::ModeShape;
use kinematics::spline::{LawParameter, PeriodicSpline, TimeLaw};
use kinematics::wing3d::{MotionParameter, RootPitch, WingKinematics3d};

const F: f64 = 0.2;

/// The motion with parameter vector `p` in the order of `WingKinematics3d::parameters`.
fn wing(p: &[f64], pitch: RootPitch) -> WingKinematics3d {
    let trig = |k: usize| TimeLaw::trig(p[k], p[k + 1], F, p[k + 2]).unwrap();
    let spline = |k: usize| TimeLaw::Spline(PeriodicSpline::new(1.0 / F, &p[k..k + 7]).unwrap());
    WingKinematics3d::new(6.0, p[0], trig(1), trig(4))
        .unwrap()
        .with_root_pitch(pitch)
        .with_twist(ModeShape::F1, trig(7))
        .with_twist(ModeShape::F2, spline(10))
        .with_bending(ModeShape::G1, spline(17))
        .with_bending(ModeShape::G2, trig(24))
}

fn base() -> Vec<f64> {
    let mut p = vec![0.09, 0.05, 0.7, 0.2, 0.1, 0.3, 0.4, 0.02, 0.1, 1.0];
    p.extend([0.0, 0.05, -0.02, 0.03, 0.0, -0.04, 0.01]);
    p.extend([0.1, 0.6, -0.3, 0.8, 0.2, -0.5, 0.4]);
    p.extend([0.01, 0.05, 2.0]);
    p
}

const POINTS: [[f64; 3]; 5] = [
    [0.0, 0.0, 0.0],
    [0.5, 1.2, 0.02],
    [1.0, 3.0, 0.0],
    [0.3, -2.4, 0.01],
    [0.8, 0.7, -0.03],
];
const TIMES: [f64; 4] = [0.0, 0.7, 1.9, 3.3];

/// Fixed weights of the functional `J = Σ c·position + d·velocity`.
fn weights(i: usize, k: usize) -> ([f64; 3], [f64; 3]) {
    let s = (i * 7 + k * 3) as f64;
    (
        [(s + 0.3).sin(), (1.7 * s).cos(), (0.4 * s + 1.0).sin()],
        [(2.1 * s).cos(), (s + 2.0).sin(), (0.9 * s).cos()],
    )
}

fn functional(w: &WingKinematics3d) -> f64 {
    let mut j = 0.0;
    for (k, &t) in TIMES.iter().enumerate() {
        let f = w.frame(t);
        for (i, &x0) in POINTS.iter().enumerate() {
            let s = w.point(&f, x0).unwrap();
            let (c, d) = weights(i, k);
            for a in 0..3 {
                j += c[a] * s.position[a] + d[a] * s.velocity[a];
            }
        }
    }
    j
}

fn gradient(w: &WingKinematics3d) -> Vec<f64> {
    let mut g = vec![0.0; w.parameters().len()];
    let mut acc = w.frame_adjoint();
    for (k, &t) in TIMES.iter().enumerate() {
        let f = w.frame(t);
        acc.clear();
        for (i, &x0) in POINTS.iter().enumerate() {
            let (c, d) = weights(i, k);
            w.point_vjp(&f, x0, c, d, &mut acc).unwrap();
        }
        w.frame_vjp(t, &acc, &mut g);
    }
    g
}

#[test]
fn parameters_are_listed_in_gradient_order() {
    let w = wing(&base(), RootPitch::StrokePlane);
    let p = w.parameters();
    assert_eq!(p.len(), base().len());
    assert_eq!(p[0], MotionParameter::Alpha);
    assert_eq!(p[3], MotionParameter::Flap(LawParameter::Phase));
    assert_eq!(
        p[12],
        MotionParameter::Twist {
            mode: 1,
            law: LawParameter::Breakpoint(2)
        }
    );
    assert_eq!(
        p[26],
        MotionParameter::Bending {
            mode: 1,
            law: LawParameter::Phase
        }
    );
}

#[test]
fn adjoint_equals_central_differences_for_every_parameter() {
    for pitch in [RootPitch::StrokePlane, RootPitch::Incidence] {
        let p0 = base();
        let g = gradient(&wing(&p0, pitch));
        // Central differences with h = 1e-6 on O(1) functionals: truncation O(h²) ≈ 1e-12,
        // round-off ≈ 1e-16·|J|/h ≈ 1e-9; 1e-7·(1 + |g|) is far above both and far below any
        // real error (a wrong term changes a component at O(1e-2) or more).
        let h = 1e-6;
        for k in 0..p0.len() {
            let (mut pp, mut pm) = (p0.clone(), p0.clone());
            pp[k] += h;
            pm[k] -= h;
            let fd = (functional(&wing(&pp, pitch)) - functional(&wing(&pm, pitch))) / (2.0 * h);
            assert!(
                (g[k] - fd).abs() <= 1e-7 * (1.0 + g[k].abs()),
                "{pitch:?} parameter {k}: adjoint {} vs central difference {fd}",
                g[k]
            );
        }
    }
}

#[test]
fn a_phase_without_amplitude_has_exactly_zero_derivative() {
    let mut p = base();
    p[8] = 0.0; // twist mode 0 amplitude
    let g = gradient(&wing(&p, RootPitch::StrokePlane));
    assert_eq!(g[9], 0.0);
}

#[test]
fn spline_breakpoint_derivatives_reproduce_the_spline() {
    // The spline is linear in its breakpoints: Σ_l q_l ∂q(t)/∂q_l = q(t), same for q̇.
    let q = [0.3, -0.2, 0.5, 0.1, -0.4, 0.0, 0.25];
    let s = PeriodicSpline::new(3.0, &q).unwrap();
    let law = TimeLaw::Spline(s.clone());
    let mut d = Vec::new();
    for &t in &[0.0, 0.2, 1.3, 2.99, 4.1] {
        d.clear();
        law.parameter_derivatives(t, &mut d);
        let v = s.eval(t);
        let rec: [f64; 2] = [0, 1].map(|c| d.iter().zip(&q).map(|(a, b)| a[c] * b).sum());
        // a sum of 7 O(1) terms: round-off ≈ 1e-15
        assert!((rec[0] - v[0]).abs() < 1e-13 && (rec[1] - v[1]).abs() < 1e-13);
    }
}
