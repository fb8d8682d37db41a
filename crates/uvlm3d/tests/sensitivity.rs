//! The discrete adjoint of the 3-D UVLM (`uvlm3d::sensitivity`) against central finite
//! differences of the simulation itself, on small lattices.

use kinematics::morphing::ModeShape;
use kinematics::spline::{PeriodicSpline, TimeLaw, frequency_from_reduced};
use kinematics::wing3d::WingKinematics3d;
use uvlm3d::sensitivity::{
    Functional, MeanCoefficient, MeanGradients, cycle_mean_gradients, functional_gradients,
};
use uvlm3d::{
    Camber, Coefficients, Collocation, LatticeSpec, LoadMethod, Planform, SimulationConfig,
    Spacing, Symmetry, UnsteadyVlm, Uvlm3dError, WakeModel, WingGeometry, cycle_mean,
};

const SPAN: f64 = 6.0;
const STEPS_PER_CYCLE: usize = 10;
const CYCLES: usize = 2;

fn freq() -> f64 {
    frequency_from_reduced(0.1, 1.0, 1.0)
}

/// The motion with parameter vector `p` (order of `WingKinematics3d::parameters`): α, flap
/// (mean, amplitude, phase), plunge (same), twist F₁ spline (7), twist F₂ trig, bending G₁
/// spline (7), bending G₂ trig.
fn kinematics(p: &[f64]) -> WingKinematics3d {
    let f = freq();
    let trig = |k: usize| TimeLaw::trig(p[k], p[k + 1], f, p[k + 2]).unwrap();
    let spline = |k: usize| TimeLaw::Spline(PeriodicSpline::new(1.0 / f, &p[k..k + 7]).unwrap());
    WingKinematics3d::new(SPAN, p[0], trig(1), trig(4))
        .unwrap()
        .with_twist(ModeShape::F1, spline(7))
        .with_twist(ModeShape::F2, trig(14))
        .with_bending(ModeShape::G1, spline(17))
        .with_bending(ModeShape::G2, trig(24))
}

/// The 28-variable spline parametrisation of Section 5.5.2 (Case 3: seven free breakpoints of
/// each of β₁, β₂, γ_b1, γ_b2) on the Table 5.1 flapping (`A_φ = 45°`, α = 5°): parameters
/// α, flap (3), plunge (3), then 4 × 7 breakpoints (rad for twist, chords for bending).
fn spline_kinematics(p: &[f64]) -> WingKinematics3d {
    let f = freq();
    let trig = |k: usize| TimeLaw::trig(p[k], p[k + 1], f, p[k + 2]).unwrap();
    let spline = |k: usize| TimeLaw::Spline(PeriodicSpline::new(1.0 / f, &p[k..k + 7]).unwrap());
    WingKinematics3d::new(SPAN, p[0], trig(1), trig(4))
        .unwrap()
        .with_twist(ModeShape::F1, spline(7))
        .with_twist(ModeShape::F2, spline(14))
        .with_bending(ModeShape::G1, spline(21))
        .with_bending(ModeShape::G2, spline(28))
}

/// Deterministic pseudo-random numbers in [−1, 1).
fn rnd(i: usize) -> f64 {
    let x = ((i as f64 + 1.0) * 12.9898).sin() * 43758.5453;
    2.0 * (x - x.floor()) - 1.0
}

/// Random design point `i`: twist breakpoints within ±10°, first bending mode within ±0.5
/// chord, second within ±0.08 chord (bending slopes well below 1).
fn spline_design(i: usize) -> Vec<f64> {
    let d = |x: f64| x.to_radians();
    let r = |k: usize| rnd(100 * i + k);
    let mut p = vec![d(5.0), 0.0, d(45.0), 0.0, 0.0, 0.0, 0.0];
    p.extend((0..14).map(|k| d(10.0) * r(k)));
    p.extend((14..21).map(|k| 0.5 * r(k)));
    p.extend((21..28).map(|k| 0.08 * r(k)));
    p
}

fn design() -> Vec<f64> {
    let d = |x: f64| x.to_radians();
    let mut p = vec![d(5.0), d(2.0), d(45.0), d(10.0), 0.02, 0.1, 0.3];
    p.extend([0.05, 0.1, 0.02, -0.08, -0.1, 0.0, 0.04]);
    p.extend([0.0, d(4.0), 0.5]);
    p.extend([0.2, 0.5, -0.1, -0.6, -0.3, 0.2, 0.1]);
    p.extend([0.0, 0.03, 1.0]);
    p
}

fn geometry(camber: Camber, symmetry: Symmetry, collocation: Collocation) -> WingGeometry {
    WingGeometry::new(
        &Planform::rectangular(1.0, 0.5 * SPAN).unwrap(),
        camber,
        LatticeSpec {
            chordwise: 3,
            spanwise: 4,
            spacing: Spacing::Uniform,
            chordwise_spacing: Spacing::Uniform,
            symmetry,
            collocation,
        },
    )
    .unwrap()
}

fn config(wake: WakeModel) -> SimulationConfig {
    let dt = 1.0 / freq() / STEPS_PER_CYCLE as f64;
    let mut c = SimulationConfig::new(1.0, 3, dt, STEPS_PER_CYCLE * CYCLES);
    c.wake = wake;
    c
}

fn window() -> (f64, f64) {
    let dt = 1.0 / freq() / STEPS_PER_CYCLE as f64;
    let n = STEPS_PER_CYCLE * CYCLES;
    ((n - STEPS_PER_CYCLE) as f64 * dt, n as f64 * dt)
}

type Build = fn(&[f64]) -> WingKinematics3d;

fn run(g: &WingGeometry, kin: Build, p: &[f64], wake: WakeModel, m: LoadMethod) -> MeanGradients {
    cycle_mean_gradients(
        g.clone(),
        kin(p),
        config(wake),
        m,
        window(),
        &MeanCoefficient::ALL,
    )
    .unwrap()
}

/// The four means and η (flight power) of a plain simulation, for the differences.
fn outputs(g: &WingGeometry, kin: Build, p: &[f64], wake: WakeModel, m: LoadMethod) -> [f64; 5] {
    let mut sim = UnsteadyVlm::new(g.clone(), kin(p), config(wake)).unwrap();
    sim.run().unwrap();
    let (t0, t1) = window();
    let series: Vec<(f64, Coefficients)> = sim
        .history()
        .iter()
        .map(|r| {
            let c = match m {
                LoadMethod::KatzPlotkin => r.katz_plotkin,
                LoadMethod::KuttaJoukowski => r.kutta_joukowski,
            };
            (r.t, c)
        })
        .collect();
    let (c, _) = cycle_mean(&series, t0, t1).unwrap();
    [c.cl, c.ct, c.cp, c.cp_flight, c.eta_flight()]
}

fn adjoint_outputs(r: &MeanGradients) -> [Vec<f64>; 5] {
    let [a, b, c, d] = r.d_mean.clone();
    [a, b, c, d, r.eta_flight().1]
}

/// Central differences of the five outputs with respect to parameter `k`, step `h`.
fn central(
    g: &WingGeometry,
    kin: Build,
    p: &[f64],
    k: usize,
    h: f64,
    wake: WakeModel,
    m: LoadMethod,
) -> [f64; 5] {
    let (mut pp, mut pm) = (p.to_vec(), p.to_vec());
    pp[k] += h;
    pm[k] -= h;
    let (a, b) = (outputs(g, kin, &pp, wake, m), outputs(g, kin, &pm, wake, m));
    std::array::from_fn(|c| (a[c] - b[c]) / (2.0 * h))
}

/// Largest relative discrepancy between the adjoint gradient and central differences over all
/// parameters and outputs, each component taking the best of the steps `hs` (the bottom of
/// its V-shaped error curve), relative to `max(|fd|, 1e-3 ‖fd‖∞)` of its output (components
/// below a thousandth of the largest are compared at that scale: their differences carry the
/// round-off of the O(1) outputs, 1e-16/h).
fn worst_discrepancy(
    g: &WingGeometry,
    kin: Build,
    p: &[f64],
    wake: WakeModel,
    m: LoadMethod,
) -> f64 {
    let hs = [1e-4, 1e-5, 1e-6];
    let ad = adjoint_outputs(&run(g, kin, p, wake, m));
    let fds: Vec<Vec<[f64; 5]>> = (0..p.len())
        .map(|k| {
            hs.iter()
                .map(|&h| central(g, kin, p, k, h, wake, m))
                .collect()
        })
        .collect();
    let mut worst = 0.0f64;
    for c in 0..5 {
        let scale = fds.iter().map(|f| f[1][c].abs()).fold(0.0f64, f64::max);
        for k in 0..p.len() {
            let err = fds[k]
                .iter()
                .map(|f| (ad[c][k] - f[c]).abs() / f[c].abs().max(1e-3 * scale))
                .fold(f64::INFINITY, f64::min);
            worst = worst.max(err);
        }
    }
    worst
}

fn wings() -> [Camber; 2] {
    [Camber::naca4(8, 3).unwrap(), Camber::Flat]
}

fn half(camber: Camber) -> WingGeometry {
    geometry(camber, Symmetry::HalfWithImage, Collocation::RingCentroid)
}

#[test]
fn prescribed_wake_gradients_equal_central_differences_at_20_spline_designs() {
    // Tolerance of the issue: 1e-6 per component (prescribed wake). Both load methods.
    for camber in wings() {
        let g = half(camber);
        for i in 0..20 {
            let m = [LoadMethod::KuttaJoukowski, LoadMethod::KatzPlotkin][i % 2];
            let e = worst_discrepancy(
                &g,
                spline_kinematics,
                &spline_design(i),
                WakeModel::Prescribed,
                m,
            );
            println!("prescribed {camber:?} design {i} {m:?}: worst discrepancy {e:.2e}");
            assert!(e <= 1e-6, "{camber:?} design {i} {m:?}: {e:e}");
        }
    }
}

#[test]
fn free_wake_gradients_equal_central_differences_at_20_spline_designs() {
    // Tolerance of the issue: 1e-5 per component (free wake).
    for camber in wings() {
        let g = half(camber);
        for i in 0..20 {
            let m = [LoadMethod::KatzPlotkin, LoadMethod::KuttaJoukowski][i % 2];
            let e = worst_discrepancy(&g, spline_kinematics, &spline_design(i), WakeModel::Free, m);
            println!("free {camber:?} design {i} {m:?}: worst discrepancy {e:.2e}");
            assert!(e <= 1e-5, "{camber:?} design {i} {m:?}: {e:e}");
        }
    }
}

#[test]
fn full_wing_and_panel_collocation_gradients_equal_central_differences() {
    // Trigonometric and spline laws, plunge and α together (the `kinematics` layout).
    let camber = Camber::naca4(8, 3).unwrap();
    for (sym, col) in [
        (Symmetry::Full, Collocation::RingCentroid),
        (Symmetry::HalfWithImage, Collocation::PanelThreeQuarter),
        (Symmetry::Full, Collocation::PanelThreeQuarter),
    ] {
        let g = geometry(camber, sym, col);
        for (wake, tol) in [(WakeModel::Prescribed, 1e-6), (WakeModel::Free, 1e-5)] {
            for m in [LoadMethod::KatzPlotkin, LoadMethod::KuttaJoukowski] {
                let e = worst_discrepancy(&g, kinematics, &design(), wake, m);
                println!("{sym:?} {col:?} {wake:?} {m:?}: worst discrepancy {e:.2e}");
                assert!(e <= tol, "{sym:?} {col:?} {wake:?} {m:?}: {e:e}");
            }
        }
    }
}

#[test]
fn step_study_error_curve_is_v_shaped() {
    // The discrepancy of one component against central differences falls as h² (truncation)
    // and rises as ε/h (round-off): largest at both ends of 1e-1 … 1e-10, smallest inside.
    let g = half(Camber::naca4(8, 3).unwrap());
    let p = spline_design(3);
    let (wake, m) = (WakeModel::Prescribed, LoadMethod::KuttaJoukowski);
    let k = 9; // a twist breakpoint of β₁
    let ad = adjoint_outputs(&run(&g, spline_kinematics, &p, wake, m))[4][k];
    let hs: Vec<f64> = (1..=10).map(|e| 10f64.powi(-e)).collect();
    let errs: Vec<f64> = hs
        .iter()
        .map(|&h| ((central(&g, spline_kinematics, &p, k, h, wake, m)[4] - ad) / ad).abs())
        .collect();
    for (h, e) in hs.iter().zip(&errs) {
        println!("h = {h:.0e}: relative error of ∂η/∂K = {e:.2e}");
    }
    let (imin, emin) =
        errs.iter().enumerate().fold(
            (0, f64::INFINITY),
            |a, (i, e)| if *e < a.1 { (i, *e) } else { a },
        );
    assert!(
        imin > 0 && imin < hs.len() - 1,
        "minimum at an end: {errs:?}"
    );
    assert!(
        errs[0] > 100.0 * emin && errs[hs.len() - 1] > 100.0 * emin,
        "{errs:?}"
    );
    assert!(emin < 1e-8, "{emin:e}");
}

#[test]
fn full_wing_gradient_equals_the_half_wing_with_its_image() {
    // A symmetric motion of the full wing is the half wing with its root image: same loads,
    // same gradient (to the round-off of two summation orders).
    let camber = Camber::naca4(8, 3).unwrap();
    for wake in [WakeModel::Prescribed, WakeModel::Free] {
        let m = LoadMethod::KuttaJoukowski;
        let a = adjoint_outputs(&run(&half(camber), kinematics, &design(), wake, m));
        let full = geometry(camber, Symmetry::Full, Collocation::RingCentroid);
        let b = adjoint_outputs(&run(&full, kinematics, &design(), wake, m));
        for c in 0..5 {
            let scale = a[c].iter().fold(0.0f64, |s, v| s.max(v.abs()));
            for k in 0..a[c].len() {
                assert!(
                    (a[c][k] - b[c][k]).abs() <= 1e-9 * scale,
                    "{wake:?} output {c} parameter {k}"
                );
            }
        }
    }
}

#[test]
fn a_phase_whose_amplitude_is_zero_has_exactly_zero_derivative() {
    let mut p = design();
    p[25] = 0.0; // amplitude of the G₂ bending law; its phase is p[26]
    for wake in [WakeModel::Prescribed, WakeModel::Free] {
        let r = run(
            &half(Camber::Flat),
            kinematics,
            &p,
            wake,
            LoadMethod::KatzPlotkin,
        );
        for d in &r.d_mean {
            assert_eq!(d[26], 0.0);
        }
    }
}

#[test]
fn bad_inputs_are_named_errors() {
    let g = half(Camber::Flat);
    let kin = kinematics(&design());
    let steps = STEPS_PER_CYCLE * CYCLES;
    let f = |weights: Vec<[f64; 4]>| Functional {
        method: LoadMethod::KatzPlotkin,
        weights,
    };
    let err = |fs: &[Functional], cfg: SimulationConfig| {
        functional_gradients(g.clone(), kin.clone(), cfg, fs).unwrap_err()
    };
    let field = |e: Uvlm3dError| match e {
        Uvlm3dError::OutOfRange { field, .. } => field,
        other => panic!("unexpected {other:?}"),
    };
    let cfg = config(WakeModel::Prescribed);
    assert_eq!(field(err(&[], cfg)), "functionals.len()");
    assert_eq!(
        field(err(&[f(vec![[0.0; 4]; steps - 1])], cfg)),
        "functional weights length"
    );
    let mut w = vec![[0.0; 4]; steps];
    w[3][1] = f64::NAN;
    assert_eq!(field(err(&[f(w)], cfg)), "functional weight");
    let mut tips = cfg;
    tips.tip_shedding = true;
    assert_eq!(
        field(err(&[f(vec![[0.0; 4]; steps])], tips)),
        "tip_shedding"
    );
    assert_eq!(
        field(
            cycle_mean_gradients(
                g.clone(),
                kin.clone(),
                cfg,
                LoadMethod::KatzPlotkin,
                (1e3, 2e3),
                &MeanCoefficient::ALL,
            )
            .unwrap_err()
        ),
        "mean window"
    );
    // laws that cannot be built never reach the solver: too few breakpoints, NaN parameters
    assert!(PeriodicSpline::new(1.0, &[0.0, 1.0]).is_err());
    assert!(TimeLaw::trig(0.0, f64::NAN, 1.0, 0.0).is_err());
}

#[test]
fn a_subset_of_outputs_has_the_same_gradients_as_all_four() {
    // each functional is its own lane of the sweep: asking for fewer changes no bit
    let g = half(Camber::naca4(8, 3).unwrap());
    for wake in [WakeModel::Prescribed, WakeModel::Free] {
        let m = LoadMethod::KuttaJoukowski;
        let all = run(&g, kinematics, &design(), wake, m);
        let some = cycle_mean_gradients(
            g.clone(),
            kinematics(&design()),
            config(wake),
            m,
            window(),
            &[MeanCoefficient::CpFlight, MeanCoefficient::Cl],
        )
        .unwrap();
        assert_eq!(some.d_mean[0], all.d_mean[0]);
        assert_eq!(some.d_mean[3], all.d_mean[3]);
        assert!(some.d_mean[1].is_empty() && some.d_mean[2].is_empty());
        assert_eq!(some.mean, all.mean);
    }
}

#[test]
fn per_step_lift_and_thrust_gradients_equal_central_differences() {
    // C_L(t_k) and C_T(t_k) of single steps (weights e_k), the per-step outputs of the issue,
    // free wake, both load methods, through the general functional interface.
    let g = half(Camber::naca4(8, 3).unwrap());
    let p0 = design();
    let steps = STEPS_PER_CYCLE * CYCLES;
    for m in [LoadMethod::KatzPlotkin, LoadMethod::KuttaJoukowski] {
        let picks = [(steps - 1, 0), (steps - 4, 1), (3, 0)];
        let fs: Vec<Functional> = picks
            .iter()
            .map(|&(k, c)| {
                let mut w = vec![[0.0; 4]; steps];
                w[k][c] = 1.0;
                Functional {
                    method: m,
                    weights: w,
                }
            })
            .collect();
        let r =
            functional_gradients(g.clone(), kinematics(&p0), config(WakeModel::Free), &fs).unwrap();
        let value = |p: &[f64], k: usize, c: usize| {
            let mut sim =
                UnsteadyVlm::new(g.clone(), kinematics(p), config(WakeModel::Free)).unwrap();
            sim.run().unwrap();
            let rec = sim.history()[k];
            let co = match m {
                LoadMethod::KatzPlotkin => rec.katz_plotkin,
                LoadMethod::KuttaJoukowski => rec.kutta_joukowski,
            };
            [co.cl, co.ct][c]
        };
        for (l, &(k, c)) in picks.iter().enumerate() {
            let scale = r.gradients[l].iter().fold(0.0f64, |s, v| s.max(v.abs()));
            for j in 0..p0.len() {
                // central differences, h = 1e-5: truncation and round-off both ≲ 1e-9 of the
                // O(1) coefficients; compared at 1e-6 of the gradient's scale
                let h = 1e-5;
                let (mut pp, mut pm) = (p0.clone(), p0.clone());
                pp[j] += h;
                pm[j] -= h;
                let fd = (value(&pp, k, c) - value(&pm, k, c)) / (2.0 * h);
                let ad = r.gradients[l][j];
                assert!(
                    (ad - fd).abs() <= 1e-6 * fd.abs().max(1e-3 * scale),
                    "{m:?} step {k} coefficient {c} parameter {j}: {ad} vs {fd}"
                );
            }
        }
    }
}

#[test]
fn richardson_extrapolated_differences_agree_to_a_few_1e_9() {
    // Central differences err by c₂h² + c₄h⁴ + ε/h; (4 D(h/2) − D(h))/3 removes the h² term.
    // Measured on ∂η/∂α (prescribed wake): the extrapolation's error falls 16× per halving of
    // h, 3e-6 at h = 1.6e-2 to 4.8e-11 at 1e-3 and 2.2e-12 at 5e-4; at h = 1e-3 its round-off
    // is O(1e-16/1e-3). With the free wake the extrapolation converges less regularly (a
    // first-twist-2 breakpoint: 3.6e-8, 5.7e-9, 5.9e-9, 1.8e-9, 2.5e-10, 1.4e-12 at h = 4e-3 …
    // 1.25e-4), so each component takes the better of h = 1e-3 and 2.5e-4. An exactness check a thousand times tighter than the plain differences
    // (no forward-mode implementation exists to compare with; this stands in for it).
    let g = half(Camber::naca4(8, 3).unwrap());
    let p = spline_design(5);
    for (wake, m) in [
        (WakeModel::Prescribed, LoadMethod::KuttaJoukowski),
        (WakeModel::Free, LoadMethod::KatzPlotkin),
    ] {
        let ad = adjoint_outputs(&run(&g, spline_kinematics, &p, wake, m));
        for k in [0, 2, 9, 16, 23, 30] {
            // the better of two steps per component (the bottom of its error curve)
            let rich: Vec<[f64; 5]> = [1e-3, 2.5e-4]
                .iter()
                .map(|&h| {
                    let d1 = central(&g, spline_kinematics, &p, k, h, wake, m);
                    let d2 = central(&g, spline_kinematics, &p, k, 0.5 * h, wake, m);
                    std::array::from_fn(|c| (4.0 * d2[c] - d1[c]) / 3.0)
                })
                .collect();
            for c in 0..5 {
                let scale = ad[c].iter().fold(0.0f64, |s, v| s.max(v.abs()));
                let err = rich
                    .iter()
                    .map(|r| (ad[c][k] - r[c]).abs() / r[c].abs().max(1e-3 * scale))
                    .fold(f64::INFINITY, f64::min);
                println!("{wake:?} {m:?} parameter {k} output {c}: {err:.2e}");
                // measured worst 2.1e-9 (free wake, C̄_P of a twist-2 breakpoint), where the
                // extrapolations themselves still scatter at 1e-9: bound 5e-9
                assert!(
                    err <= 5e-9,
                    "{wake:?} {m:?} parameter {k} output {c}: {err:e}"
                );
            }
        }
    }
}
