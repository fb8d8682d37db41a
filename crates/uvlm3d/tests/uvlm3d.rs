//! Validation and input-error tests of the 3-D UVLM (fast: each well under a few seconds in
//! release). Heavier reproductions (Table 5.2, Figures 5.6–5.9) live in the `ch5-validation`
//! study.

use faer::Mat;
use faer::prelude::*;
use kinematics::spline::TimeLaw;
use kinematics::wing3d::WingKinematics3d;
use uvlm_core::{Core3d, ring_velocity};
use uvlm3d::{
    Camber, Collocation, FlappingCase, LatticeSpec, PanelFrame, Planform, Section,
    SimulationConfig, Spacing, Symmetry, TrailingEdgeRow, UnsteadyVlm, Uvlm3dError, WakeModel,
    WingGeometry, steady_vlm,
};

fn rect(ar: f64, nc: usize, ns: usize, sym: Symmetry) -> WingGeometry {
    WingGeometry::new(
        &Planform::rectangular(1.0, 0.5 * ar).unwrap(),
        Camber::Flat,
        LatticeSpec {
            chordwise: nc,
            spanwise: ns,
            spacing: Spacing::Uniform,
            chordwise_spacing: Spacing::Uniform,
            symmetry: sym,
            collocation: Default::default(),
        },
    )
    .unwrap()
}

#[test]
fn steady_lift_slope_ar6_matches_lifting_surface_estimates() {
    // Rectangular flat wing, AR 6. References: Helmbold's lifting-surface formula
    // a = 2πA/(2 + √(A² + 4)) = 4.528 /rad (DATCOM-type estimate, within a few % of
    // lifting-surface theory for unswept wings) and lifting-line theory with Glauert's
    // rectangular-wing factor τ ≈ 0.17 (Glauert 1926): a = 2π/(1 + 2(1 + τ)/A) = 4.52 /rad;
    // published VLM/lifting-surface values for rectangular AR 6 wings are slightly lower
    // (≈ 4.3–4.4, e.g. Katz & Plotkin Fig. 12.19's trend). With 8 × 24 panels per half the VLM is
    // converged to < 1 %; we hold it within 6 % of Helmbold and require it below lifting line.
    let g = rect(6.0, 8, 24, Symmetry::HalfWithImage);
    let a = 2f64.to_radians();
    let s = steady_vlm(&g, a, 1000.0).unwrap();
    let slope = s.cl / a;
    let helmbold = 2.0 * std::f64::consts::PI * 6.0 / (2.0 + (36.0f64 + 4.0).sqrt());
    assert!((slope / helmbold - 1.0).abs() < 0.06, "slope {slope}");
    assert!(slope < 4.52, "slope {slope}");
    // Induced drag: C_Di = C_L²/(π A e), span efficiency e ≈ 0.95–0.99 for a rectangular AR 6
    // wing (lifting line: δ ≈ 0.05 in e = 1/(1 + δ)). Near-field Kutta–Joukowski drag of a
    // VLM carries a discretisation error of a few % (Katz & Plotkin Sec. 12.3 recommend the
    // Trefftz plane), so only 0.9 < e < 1.03 is required.
    let e = s.cl * s.cl / (std::f64::consts::PI * 6.0 * s.cdi);
    assert!(e > 0.9 && e < 1.03, "e = {e}");
}

#[test]
fn high_aspect_ratio_approaches_thin_airfoil_theory() {
    // As A → ∞ the lift slope tends to 2π (thin-airfoil theory); at A = 40 lifting line gives
    // 2π/(1 + 2/A·(1+τ)) ≈ 5.95 with τ ≈ 0.1 for very high A. Hold within 3 %.
    let g = rect(40.0, 4, 60, Symmetry::HalfWithImage);
    let a = 1f64.to_radians();
    let slope = steady_vlm(&g, a, 1000.0).unwrap().cl / a;
    let ll = 2.0 * std::f64::consts::PI / (1.0 + 2.0 / 40.0 * 1.1);
    assert!((slope / ll - 1.0).abs() < 0.03, "slope {slope} vs {ll}");
}

/// Thin-airfoil zero-lift angle (rad, negative for positive camber) of a camber line with slope
/// `dz`: α_L0 = −(1/π)∫₀^π (dz/dx)(cos θ − 1) dθ, x = (1 − cos θ)/2 (Glauert; Katz & Plotkin
/// Eq. 5.42). Midpoint rule with 20 000 points: error < 1e-8 rad for the kinked NACA slope.
fn thin_airfoil_zero_lift_angle(dz: impl Fn(f64) -> f64) -> f64 {
    let n = 20_000;
    let h = std::f64::consts::PI / n as f64;
    let sum: f64 = (0..n)
        .map(|k| {
            let th = (k as f64 + 0.5) * h;
            dz(0.5 * (1.0 - th.cos())) * (th.cos() - 1.0)
        })
        .sum();
    -sum * h / std::f64::consts::PI
}

#[test]
fn cambered_wing_zero_lift_angle_tends_to_thin_airfoil_theory() {
    // NACA 2-3 mean line (m = 0.02, p = 0.3) on a rectangular AR 40 wing: the zero-lift angle
    // −C_L(0)/C_Lα of an untwisted wing is the section's, which thin-airfoil theory gives as
    // −1.9179°. Measured (20 spanwise panels per half): −1.8878° (12 chordwise), −1.9120° (24),
    // −1.9202° (48); the error falls ~3× per halving of the chordwise panel size. At 24
    // chordwise panels we hold 1 % and require the error to have fallen from 12 panels. (At
    // AR 6 the same VLM converges to −1.98°, 3 % more: the lifting-surface reduction of the
    // camber loading differs from that of the angle-of-attack loading — not a discretisation
    // error; docs/chapter5-uvlm3d.md.)
    let (m, p) = (0.02, 0.3);
    let dz = |x: f64| {
        if x < p {
            2.0 * m / (p * p) * (p - x)
        } else {
            2.0 * m / ((1.0 - p) * (1.0 - p)) * (p - x)
        }
    };
    let reference = thin_airfoil_zero_lift_angle(dz);
    assert!(
        (reference.to_degrees() + 1.9179).abs() < 1e-3,
        "{reference}"
    );
    let zero_lift = |nc: usize| {
        let g = WingGeometry::new(
            &Planform::rectangular(1.0, 20.0).unwrap(),
            Camber::naca4(2, 3).unwrap(),
            LatticeSpec {
                chordwise: nc,
                spanwise: 20,
                spacing: Spacing::Uniform,
                chordwise_spacing: Spacing::Uniform,
                symmetry: Symmetry::HalfWithImage,
                collocation: Default::default(),
            },
        )
        .unwrap();
        let c0 = steady_vlm(&g, 0.0, 1000.0).unwrap().cl;
        let c2 = steady_vlm(&g, 2f64.to_radians(), 1000.0).unwrap().cl;
        -c0 / ((c2 - c0) / 2f64.to_radians())
    };
    let (a12, a24) = (zero_lift(12), zero_lift(24));
    let err = |a: f64| (a / reference - 1.0).abs();
    assert!(
        err(a24) < 0.01,
        "α_L0 {} vs {}",
        a24.to_degrees(),
        reference.to_degrees()
    );
    assert!(err(a24) < err(a12), "{} {}", err(a12), err(a24));
}

#[test]
fn collocation_rules_agree_on_a_flat_wing_and_converge_together_on_a_cambered_one() {
    // Flat wing, uniform panels: the ring centroid is the panel's 3/4-chord point and both
    // normals are the plate's, so the two rules are the same discretisation (round-off).
    let flat = |col: Collocation| {
        FlappingCase {
            chordwise: 4,
            spanwise: 8,
            steps_per_cycle: 24,
            cycles: 1,
            wake: WakeModel::Prescribed,
            collocation: col,
            ..FlappingCase::table_5_1()
        }
        .run()
        .unwrap()
        .kutta_joukowski
    };
    let (a, b) = (
        flat(Collocation::RingCentroid),
        flat(Collocation::PanelThreeQuarter),
    );
    assert!(
        (a.cl - b.cl).abs() < 1e-10 && (a.ct - b.ct).abs() < 1e-10,
        "{a:?} {b:?}"
    );
    // 83XX, AR 6, steady, α = 0 (camber lift only). Measured C_L: ring rule 0.5548 / 0.5768 /
    // 0.5842 (0.5867 at 48), panel rule 0.5105 / 0.5498 / 0.5691 (0.5786) at 6 / 12 / 24
    // chordwise panels: both approach ≈ 0.59, the gap shrinking 1.64× then 1.79× per
    // refinement (→ 2, first-order panel rule). Required: > 1.5× per refinement.
    let cl0 = |nc: usize, col: Collocation| {
        let g = FlappingCase {
            camber: Camber::naca4(8, 3).unwrap(),
            chordwise: nc,
            collocation: col,
            ..FlappingCase::table_5_1()
        }
        .build()
        .unwrap()
        .geometry()
        .clone();
        steady_vlm(&g, 0.0, 1000.0).unwrap().cl
    };
    let gap: Vec<f64> = [6, 12, 24]
        .iter()
        .map(|&nc| cl0(nc, Collocation::RingCentroid) - cl0(nc, Collocation::PanelThreeQuarter))
        .collect();
    assert!(gap.iter().all(|g| *g > 0.0), "{gap:?}");
    assert!(gap[0] > 1.5 * gap[1] && gap[1] > 1.5 * gap[2], "{gap:?}");
    // Peer check: PteraSoftware 5.1's steady ring VLM on the same wing (exact thin mean line,
    // uniform chordwise spacing, 20 spanwise panels per half, benches/ptera/ptera_case.py
    // conventions; coefficients on the whole planform) gives C_L(0°) = 0.51045 (6 chordwise),
    // 0.56910 (24) and C_L(4°) = 0.80771, C_Di(4°) = 0.034885 (6). Our panel rule reproduces
    // them to ≤ 0.05 % (measured 0.000 % / 0.008 % / 0.005 % / 0.05 %); the residual is PteraSoftware's
    // arc-length (not x-) uniform panel points on the mean line. Held to 0.2 %.
    let rel = |a: f64, b: f64| (a / b - 1.0).abs();
    assert!(rel(cl0(6, Collocation::PanelThreeQuarter), 0.51045) < 2e-3);
    assert!(rel(cl0(24, Collocation::PanelThreeQuarter), 0.56910) < 2e-3);
    let g = FlappingCase {
        camber: Camber::naca4(8, 3).unwrap(),
        collocation: Collocation::PanelThreeQuarter,
        ..FlappingCase::table_5_1()
    }
    .build()
    .unwrap()
    .geometry()
    .clone();
    let s4 = steady_vlm(&g, 4f64.to_radians(), 1000.0).unwrap();
    assert!(
        rel(s4.cl, 0.80771) < 2e-3 && rel(s4.cdi, 0.034885) < 2e-3,
        "{s4:?}"
    );
}

#[test]
fn plunging_high_aspect_ratio_wing_approaches_garrick_thrust() {
    // Garrick (1936, NACA Rep. 567): a flat plate plunging with amplitude h₀ at reduced
    // frequency k = ωb/U has mean thrust (leading-edge suction plus the tilted lift)
    // C̄_T = π k² (h₀/b)² (F² + G²) = 4π k² (h₀/c)² |C(k)|², C(k) = F + iG Theodorsen's function;
    // C(0.5) = 0.597936 − 0.150710 i (Bessel-function evaluation; NACA Rep. 496 tables 0.5979,
    // −0.1507). Small amplitude h₀ = 0.05 c at k = 0.5 (peak induced incidence 0.05 rad), so
    // linear theory applies: C̄_T = 0.0029864. Rectangular wings of AR 20 and 40, 8 chordwise
    // panels, one spanwise panel per chord, 60 steps per cycle, prescribed (planar) wake, last
    // of 4 cycles. The 3-D deficit falls like 1/AR (measured from AR 10 to 80: 0.002638,
    // 0.002772, 0.002839, 0.002870 with Kutta–Joukowski loads), so the two are extrapolated to
    // AR → ∞: measured KJ 0.002896 (−3.0 %), Katz & Plotkin 0.003048 (+2.1 %); the residual is
    // the time step (KJ +2.5 % from 48 to 60 steps per cycle). Both held to 5 %, and the thrust
    // must grow with AR (less tip loss).
    let garrick = 4.0
        * std::f64::consts::PI
        * 0.25
        * 0.05f64.powi(2)
        * (0.597936f64.powi(2) + 0.150710f64.powi(2));
    assert!((garrick - 0.0029864).abs() < 1e-7, "{garrick}");
    let run = |ar: f64, ns: usize| {
        FlappingCase {
            aspect_ratio: ar,
            spanwise: ns,
            chordwise: 8,
            alpha_deg: 0.0,
            flap_deg: 0.0,
            plunge_chords: 0.05,
            k: 0.5,
            steps_per_cycle: 60,
            cycles: 4,
            wake: WakeModel::Prescribed,
            ..FlappingCase::table_5_1()
        }
        .run()
        .unwrap()
    };
    let (a20, a40) = (run(20.0, 20), run(40.0, 40));
    for (name, c20, c40) in [
        ("KJ", a20.kutta_joukowski.ct, a40.kutta_joukowski.ct),
        ("KP", a20.katz_plotkin.ct, a40.katz_plotkin.ct),
    ] {
        let limit = 2.0 * c40 - c20;
        assert!(
            (limit / garrick - 1.0).abs() < 0.05,
            "{name}: AR 20 {c20}, AR 40 {c40}, AR → ∞ {limit} vs Garrick {garrick}"
        );
        // less 3-D (tip) loss on the longer wing
        assert!(c40 > c20, "{name}: {c20} {c40}");
    }
}

#[test]
fn shared_edge_matrix_equals_ring_by_ring_solve() {
    // The steady solver assembles its influence matrix edge by edge (each shared segment once);
    // an independent ring-by-ring assembly with uvlm-core's ring_velocity must give the same
    // circulations (to round-off: both are sums of the same segment terms).
    let g = rect(4.0, 3, 5, Symmetry::Full);
    let s = steady_vlm(&g, 0.05, 1000.0).unwrap();
    let (sa, ca) = 0.05f64.sin_cos();
    let rot = |p: [f64; 3]| [ca * p[0] + sa * p[2], p[1], -sa * p[0] + ca * p[2]];
    let nodes: Vec<[f64; 3]> = g.nodes.iter().map(|p| rot(*p)).collect();
    let (nc, ns) = (g.nc, g.ns);
    let core = Core3d::CutOff { eps: 1e-8 };
    let ring = |i: usize, j: usize| g.corners(i, j).map(|n| nodes[n]);
    let nr = nc * ns;
    let frames: Vec<PanelFrame> = (0..nr)
        .map(|k| PanelFrame::new(ring(k / ns, k % ns), rot(g.control_points[k]), [0.0; 3]))
        .collect();
    let a = Mat::from_fn(nr, nr, |i, k| {
        let p = frames[i].cp;
        let n = frames[i].n;
        let mut v = ring_velocity(p, ring(k / ns, k % ns), 1.0, core);
        if k / ns == nc - 1 {
            let j = k % ns;
            let (a, b) = (nodes[g.node(nc, j)], nodes[g.node(nc, j + 1)]);
            let far = 1000.0 * g.span;
            let w = ring_velocity(
                p,
                [a, b, [b[0] + far, b[1], b[2]], [a[0] + far, a[1], a[2]]],
                1.0,
                core,
            );
            for c in 0..3 {
                v[c] += w[c];
            }
        }
        v[0] * n[0] + v[1] * n[1] + v[2] * n[2]
    });
    let b = Mat::from_fn(nr, 1, |i, _| -frames[i].n[0]);
    let x = a.partial_piv_lu().solve(&b);
    for k in 0..nr {
        assert!((x[(k, 0)] - s.gamma[k]).abs() < 1e-10 * (1.0 + x[(k, 0)].abs()));
    }
}

#[test]
fn impulsive_start_converges_to_steady_vlm() {
    // A wing started impulsively at fixed α reaches the steady solution as the starting vortex
    // leaves (Wagner-type growth); after 40 chords the remaining deficit is < 1 % (the 3-D
    // Wagner function is within 1 % of 1 after ~20 chords). Different code paths: shed ring
    // wake with Kelvin strengths vs. one far wake row.
    let g = rect(6.0, 4, 10, Symmetry::HalfWithImage);
    let alpha = 5f64.to_radians();
    let st = steady_vlm(&g, alpha, 1000.0).unwrap();
    let kin =
        WingKinematics3d::new(6.0, alpha, TimeLaw::Constant(0.0), TimeLaw::Constant(0.0)).unwrap();
    let mut cfg = SimulationConfig::new(1.0, 4, 0.5, 80);
    cfg.wake = WakeModel::Prescribed;
    let mut sim = UnsteadyVlm::new(g, kin, cfg).unwrap();
    sim.run().unwrap();
    let last = sim.history().last().unwrap();
    assert!(
        (last.kutta_joukowski.cl / st.cl - 1.0).abs() < 0.01,
        "{} vs {}",
        last.kutta_joukowski.cl,
        st.cl
    );
    assert!(
        (last.katz_plotkin.cl / st.cl - 1.0).abs() < 0.02,
        "{} vs {}",
        last.katz_plotkin.cl,
        st.cl
    );
    // Lift grows monotonically after the first steps (no spurious oscillation).
    let h = sim.history();
    for w in h[2..].windows(2) {
        assert!(w[1].kutta_joukowski.cl >= w[0].kutta_joukowski.cl - 1e-9);
    }
}

/// Runs a small flapping case with the root image and as an explicit full wing and requires
/// equal histories: both model the same closed wing.
fn assert_image_equals_full(camber: Camber) {
    let mut c = FlappingCase::table_5_1();
    c.camber = camber;
    c.spanwise = 6;
    c.chordwise = 3;
    c.steps_per_cycle = 16;
    c.cycles = 1;
    let a = c.run().unwrap();
    c.symmetry = Symmetry::Full;
    let b = c.run().unwrap();
    for (x, y) in a.history.iter().zip(&b.history) {
        let (p, q) = (x.kutta_joukowski, y.kutta_joukowski);
        assert!((p.cl - q.cl).abs() < 1e-8, "{camber:?}: {} {}", p.cl, q.cl);
        assert!((p.ct - q.ct).abs() < 1e-8, "{camber:?}: {} {}", p.ct, q.ct);
        assert!((x.katz_plotkin.cp - y.katz_plotkin.cp).abs() < 1e-8);
    }
}

#[test]
fn half_wing_with_image_equals_full_wing() {
    // Symmetric flapping: the image model and the explicit full wing solve the same problem;
    // their coefficients agree to round-off amplified by the free-wake integration.
    assert_image_equals_full(Camber::Flat);
}

#[test]
fn cambered_half_wing_with_image_equals_full_wing() {
    // A cambered wing flapping about the root x-axis moves its root points with z ≠ 0 off the
    // symmetry plane (y = −z sin φ). Both models keep the root closed on the plane (the root
    // nodes of the explicit full wing are shared by its halves), so they must agree as for the
    // flat plate (before the full wing's root was clamped too: 1.5e-5 relative in C_L).
    assert_image_equals_full(Camber::naca4(8, 3).unwrap());
}

#[test]
fn flapping_flat_plate_produces_thrust_and_symmetric_lift() {
    // α = 0 flat plate: lift averages to zero over a cycle by symmetry (up/down strokes mirror),
    // thrust and input power are positive, efficiency in (0, 1).
    let mut c = FlappingCase::table_5_1();
    c.alpha_deg = 0.0;
    c.spanwise = 8;
    c.chordwise = 4;
    c.wake = WakeModel::Prescribed;
    c.cycles = 2;
    let r = c.run().unwrap();
    assert!(
        r.kutta_joukowski.cl.abs() < 5e-3,
        "{}",
        r.kutta_joukowski.cl
    );
    assert!(r.kutta_joukowski.ct > 0.0 && r.kutta_joukowski.cp > r.kutta_joukowski.ct);
    assert!(r.kutta_joukowski_eta > 0.0 && r.kutta_joukowski_eta < 1.0);
}

#[test]
fn forward_flight_power_of_a_gliding_flat_wing_is_its_normal_force_drag() {
    // No flapping: the wing does no work against its own motion (cp = 0), while the Eq. 5.21
    // power with the panel velocity of Eq. 5.11 (forward flight included) is the work of the
    // normal force's streamwise component. For a flat plate every panel normal is
    // n = (sin α, 0, cos α), so cp_flight = (F·n) n_x/(qS) = (C_L cos α − C_T sin α) sin α
    // exactly, for both load methods (checks the normal orientation, the sign of the
    // still-air velocity and, for Kutta–Joukowski, that the panel-assigned forces sum to the
    // total). Tolerance: round-off.
    let mut c = FlappingCase::table_5_1();
    c.flap_deg = 0.0;
    c.spanwise = 6;
    c.chordwise = 3;
    c.steps_per_cycle = 16;
    c.cycles = 1;
    c.wake = WakeModel::Prescribed;
    let r = c.run().unwrap();
    let (s, co) = c.alpha_deg.to_radians().sin_cos();
    for rec in &r.history[1..] {
        for m in [rec.katz_plotkin, rec.kutta_joukowski] {
            assert!(m.cp.abs() < 1e-12, "cp = {}", m.cp);
            let expect = (m.cl * co - m.ct * s) * s;
            assert!(
                (m.cp_flight - expect).abs() < 1e-10 * expect.abs().max(1e-3),
                "cp_flight {} vs {}",
                m.cp_flight,
                expect
            );
            assert!(m.cp_flight > 0.0);
        }
    }
}

#[test]
fn bad_inputs_are_errors_not_nan() {
    assert!(matches!(
        Planform::rectangular(1.0, 0.0),
        Err(Uvlm3dError::OutOfRange {
            field: "semi_span",
            ..
        })
    ));
    let secs = vec![
        Section {
            y: 0.0,
            x_le: 0.0,
            chord: 1.0,
        },
        Section {
            y: 2.0,
            x_le: 0.0,
            chord: 1.0,
        },
        Section {
            y: 1.0,
            x_le: 0.0,
            chord: 1.0,
        },
    ];
    assert!(matches!(
        Planform::new(secs),
        Err(Uvlm3dError::SectionsOutOfOrder { index: 2, .. })
    ));
    let p = Planform::rectangular(1.0, 3.0).unwrap();
    let spec = LatticeSpec {
        chordwise: 0,
        spanwise: 4,
        spacing: Spacing::Uniform,
        chordwise_spacing: Spacing::Uniform,
        symmetry: Symmetry::Full,
        collocation: Default::default(),
    };
    assert!(matches!(
        WingGeometry::new(&p, Camber::Flat, spec),
        Err(Uvlm3dError::OutOfRange {
            field: "lattice.chordwise",
            ..
        })
    ));
    // Wake crossing the wing: a plunge so fast that the trailing edge outruns the shed row.
    let g = rect(6.0, 2, 3, Symmetry::HalfWithImage);
    let kin =
        WingKinematics3d::new(6.0, 0.0, TimeLaw::Constant(0.0), TimeLaw::Constant(0.0)).unwrap();
    let cfg = SimulationConfig::new(1.0, 2, 0.5, 5);
    let mut bad = SimulationConfig { speed: -1.0, ..cfg };
    assert!(UnsteadyVlm::new(g.clone(), kin.clone(), bad).is_err());
    bad = SimulationConfig {
        dt: f64::NAN,
        ..cfg
    };
    assert!(UnsteadyVlm::new(g.clone(), kin.clone(), bad).is_err());
    // Surge-like motion is not in the laws; emulate a wing moving downstream faster than the
    // flow with a huge pitch-up about the root: flap a 90°-pitched wing? Use an explicit
    // backward-swept section instead: the geometry below is rotated so the TE moves upstream.
    let kin_fast = WingKinematics3d::new(
        6.0,
        80f64.to_radians(),
        TimeLaw::Constant(0.0),
        TimeLaw::trig(0.0, 50.0, 0.5, 0.0).unwrap(),
    )
    .unwrap();
    let mut sim =
        UnsteadyVlm::new(g.clone(), kin_fast, SimulationConfig::new(1.0, 2, 0.5, 5)).unwrap();
    let e = sim.run().unwrap_err();
    assert!(
        matches!(
            e,
            Uvlm3dError::WakeCrossesWing { .. } | Uvlm3dError::Diverged { .. }
        ),
        "{e:?}"
    );
    // Singular influence matrix: a collapsed lattice (all nodes at one point).
    let mut g2 = g.clone();
    for n in g2.nodes.iter_mut() {
        *n = [0.0, 0.0, 0.0];
    }
    let mut sim = UnsteadyVlm::new(g2, kin, cfg).unwrap();
    assert!(matches!(
        sim.step().unwrap_err(),
        Uvlm3dError::SingularMatrix { .. }
    ));
}

#[test]
fn vtk_file_is_written() {
    let mut c = FlappingCase::table_5_1();
    c.spanwise = 4;
    c.chordwise = 2;
    c.steps_per_cycle = 8;
    c.cycles = 1;
    let mut sim = c.build().unwrap();
    for _ in 0..4 {
        sim.step().unwrap();
    }
    let dir = std::env::temp_dir().join(format!("uvlm3d_vtk_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("step.vtk");
    uvlm3d::write_vtk(&sim, &path).unwrap();
    let s = std::fs::read_to_string(&path).unwrap();
    assert!(s.starts_with("# vtk DataFile Version 3.0"));
    // 3 × 5 wing nodes + 4 wake node rows of 5; 8 wing rings + 12 wake rings
    assert!(s.contains("POINTS 35 double"));
    assert!(s.contains("POLYGONS 20 100"));
    assert!(!s.contains("NaN"));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn step_fraction_trailing_row_lies_a_fraction_of_the_relative_travel_behind_the_te() {
    // TrailingEdgeRow::StepFraction(f): node = x_TE + f Δt (V∞ − V_TE), with x_TE and V_TE
    // from the kinematics (checked here against an independent evaluation). At the root of a
    // flapping wing V_TE = 0 and U Δt = Δc, so it coincides with the quarter-panel row exactly.
    let (nc, ns, dt, f) = (4, 6, 0.25, 0.25);
    let kin = || {
        WingKinematics3d::new(
            6.0,
            0.0,
            TimeLaw::trig(0.0, 0.4, 0.05, 0.3).unwrap(),
            TimeLaw::Constant(0.0),
        )
        .unwrap()
    };
    let build = |row| {
        let mut cfg = SimulationConfig::new(1.0, nc, dt, 8);
        cfg.trailing_edge_row = row;
        UnsteadyVlm::new(rect(6.0, nc, ns, Symmetry::HalfWithImage), kin(), cfg).unwrap()
    };
    let mut q = build(TrailingEdgeRow::QuarterPanel);
    let mut s = build(TrailingEdgeRow::StepFraction(f));
    for _ in 0..3 {
        q.step().unwrap();
        s.step().unwrap();
    }
    let t = 2.0 * dt;
    let k0 = q.geometry().node(nc, 0);
    for i in 0..3 {
        assert!((q.nodes()[k0][i] - s.nodes()[k0][i]).abs() < 1e-14);
    }
    let fr = kin().frame(t);
    let te = kin().point(&fr, s.geometry().trailing_edge()[ns]).unwrap();
    let want = [
        te.position[0] + f * dt * (1.0 - te.velocity[0]),
        te.position[1] - f * dt * te.velocity[1],
        te.position[2] - f * dt * te.velocity[2],
    ];
    let got = s.nodes()[s.geometry().node(nc, ns)];
    for i in 0..3 {
        assert!((got[i] - want[i]).abs() < 1e-12, "{got:?} vs {want:?}");
    }
    // the tip moves, so the two placements differ there
    let tip_q = q.nodes()[q.geometry().node(nc, ns)];
    assert!((tip_q[2] - got[2]).abs() > 1e-3);
    // bad fraction: an error naming the field
    let mut cfg = SimulationConfig::new(1.0, nc, dt, 8);
    cfg.trailing_edge_row = TrailingEdgeRow::StepFraction(0.0);
    assert!(matches!(
        UnsteadyVlm::new(rect(6.0, nc, ns, Symmetry::HalfWithImage), kin(), cfg),
        Err(Uvlm3dError::OutOfRange {
            field: "trailing_edge_row fraction",
            ..
        })
    ));
}

#[test]
fn step_fraction_row_removes_most_of_the_time_step_sensitivity() {
    // Issue 6's comparison case at reduced resolution (4 × 8 per half, prescribed wake):
    // with the quarter-panel row C̄_T changes by 11.6 % from 40 to 80 steps per cycle
    // (measured; full 6 × 20 lattice: 0.0592 → 0.0690, +17 %), with the step-fraction row by
    // 2.7 % (full lattice 0.0703 → 0.0721); PteraSoftware, which uses the step-fraction row,
    // changes by 2.3 % (0.0725 → 0.0742, measured with benches/ptera/ptera_case.py). Require
    // the step-fraction change to be under a third of the quarter-panel one and under 5 %.
    let ct = |row, spc| {
        let mut c = FlappingCase::table_5_1();
        c.chordwise = 4;
        c.spanwise = 8;
        c.wake = WakeModel::Prescribed;
        c.steps_per_cycle = spc;
        c.trailing_edge_row = Some(row);
        c.run().unwrap().kutta_joukowski.ct
    };
    let q = ct(TrailingEdgeRow::QuarterPanel, 80) / ct(TrailingEdgeRow::QuarterPanel, 40) - 1.0;
    let s = ct(TrailingEdgeRow::StepFraction(0.25), 80)
        / ct(TrailingEdgeRow::StepFraction(0.25), 40)
        - 1.0;
    assert!(s.abs() < q.abs() / 3.0 && s.abs() < 0.05, "{q} vs {s}");
}

#[test]
fn ptera_case_matches_pterasoftware_with_its_cores() {
    // Issue 6's comparison case (flat plate AR 6, 6 × 20 per half, root 5°, 45° flapping,
    // k = 0.1, 40 steps per cycle, 3 cycles, Kutta–Joukowski loads, prescribed wake), with
    // PteraSoftware's vortex cores. Reference: PteraSoftware 5.1, prescribed wake,
    // C̄_L = 0.3056, C̄_T = 0.0725 (NOTES.md; re-measured with benches/ptera/ptera_case.py).
    // The issue asks for 2 %.
    let c = FlappingCase {
        wake: WakeModel::Prescribed,
        ..FlappingCase::table_5_1()
    }
    .with_ptera_cores();
    let r = c.run().unwrap();
    let (cl, ct) = (r.kutta_joukowski.cl, r.kutta_joukowski.ct);
    assert!((cl / 0.3056 - 1.0).abs() < 0.02, "C_L {cl}");
    assert!((ct / 0.0725 - 1.0).abs() < 0.02, "C_T {ct}");
}

#[test]
fn tip_shedding_half_wing_with_image_equals_full_wing() {
    // With tip shedding the half wing sheds from its right tip, the full wing from both; the
    // image model and the explicit full wing must still agree to round-off (checks the
    // shedding line's two tip branches, their orientation and the loads on the tip edges).
    let mut c = FlappingCase::table_5_1();
    c.spanwise = 5;
    c.chordwise = 3;
    c.steps_per_cycle = 16;
    c.cycles = 1;
    c.tip_shedding = true;
    let a = c.run().unwrap();
    c.symmetry = Symmetry::Full;
    let b = c.run().unwrap();
    assert_eq!(b.wake_rings, 2 * a.wake_rings);
    for (x, y) in a.history.iter().zip(&b.history) {
        assert!((x.kutta_joukowski.cl - y.kutta_joukowski.cl).abs() < 1e-8);
        assert!((x.kutta_joukowski.ct - y.kutta_joukowski.ct).abs() < 1e-8);
        assert!((x.katz_plotkin.cl - y.katz_plotkin.cl).abs() < 1e-8);
    }
}

#[test]
fn tip_shedding_is_a_small_lift_increment_at_rest_and_keeps_flapping_symmetry() {
    // Wing at rest at 5° (AR 6, 6 × 20): shedding from the tip side edges adds side-edge
    // vortex lift, a small positive increment at this angle (Lamar's side-edge suction
    // analogy: ΔC_L ∝ sin²α, a few % of C_L at 5°); require 0 < ΔC_L < 5 % of C_L.
    let steady = |tip| {
        let c = FlappingCase {
            flap_deg: 0.0,
            tip_shedding: tip,
            wake: WakeModel::Prescribed,
            cycles: 2,
            ..FlappingCase::table_5_1()
        };
        c.run().unwrap().history.last().unwrap().kutta_joukowski.cl
    };
    let (off, on) = (steady(false), steady(true));
    assert!(on > off && on < 1.05 * off, "{off} vs {on}");
    // α = 0 flapping: up- and downstrokes mirror, so C̄_L = 0 with tip shedding too.
    let c = FlappingCase {
        alpha_deg: 0.0,
        chordwise: 4,
        spanwise: 8,
        tip_shedding: true,
        wake: WakeModel::Prescribed,
        cycles: 2,
        ..FlappingCase::table_5_1()
    };
    let r = c.run().unwrap();
    assert!(
        r.kutta_joukowski.cl.abs() < 5e-3,
        "{}",
        r.kutta_joukowski.cl
    );
    assert!(r.kutta_joukowski.ct > 0.0);
}

#[test]
fn katz_plotkin_drag_of_a_steady_wing_is_its_induced_drag() {
    // Gliding flat wing (no flapping), AR 6, α = 5°, Table 5.1 lattice, prescribed wake: the
    // drag of Eqs. 5.12/5.14 is then the induced drag alone, which for a planar wing is at
    // least Munk's minimum C_L²/(π AR) (elliptic loading, e = 1); a rectangular AR 6 wing has
    // e ≈ 0.9–0.97 (Glauert's δ), so the band e ∈ [0.85, 1] is a physical check, not a fit.
    // Kutta–Joukowski gives e = 1.01 on this lattice, Katz & Plotkin 0.90; with the wake's
    // newest front legs counted without the coincident trailing-edge bound segments the
    // Katz & Plotkin "drag" was a thrust (C_T = +0.0058).
    let mut c = FlappingCase::table_5_1();
    c.flap_deg = 0.0;
    c.cycles = 2;
    c.wake = WakeModel::Prescribed;
    let r = c.run().unwrap();
    let m = r.katz_plotkin;
    let ar = c.aspect_ratio;
    let cdi_min = m.cl * m.cl / (std::f64::consts::PI * ar);
    let cd = -m.ct;
    assert!(
        cd >= cdi_min && cd <= cdi_min / 0.85,
        "K&P C_D {cd} vs C_L²/(πAR) {cdi_min} (C_L {})",
        m.cl
    );
}

#[test]
fn tapered_and_swept_flapping_cases_keep_span_and_area() {
    // A straight-tapered, swept planform of the same span and mean chord: area b·c̄, root
    // chord 2c̄/(1 + λ), tip chord λ times it, tip leading edge at (b/2) tan Λ.
    let (lambda, sweep) = (0.4, 20.0f64);
    let case = uvlm3d::FlappingCase {
        taper_ratio: lambda,
        sweep_le_deg: sweep,
        chordwise: 2,
        spanwise: 6,
        steps_per_cycle: 12,
        cycles: 1,
        wake: uvlm3d::WakeModel::Prescribed,
        ..uvlm3d::FlappingCase::table_5_1()
    };
    let sim = case.build().unwrap();
    let g = sim.geometry();
    // exact for straight-tapered panels up to round-off
    assert!((g.area - case.span()).abs() < 1e-12 * case.span());
    assert!((g.root_chord - 2.0 / (1.0 + lambda)).abs() < 1e-12);
    let te = g.trailing_edge();
    let tip = te[te.len() - 1];
    let le_tip = 0.5 * case.span() * sweep.to_radians().tan();
    assert!(
        (tip[0] - (le_tip + lambda * g.root_chord)).abs() < 1e-9,
        "{tip:?}"
    );
    let r = case.run().unwrap();
    assert!(r.kutta_joukowski.cl.is_finite() && r.kutta_joukowski.ct.is_finite());
    // bad planforms are named errors before anything runs
    for (taper, sweep, field) in [(0.0, 0.0, "taper_ratio"), (1.0, 70.0, "sweep_le_deg")] {
        let bad = uvlm3d::FlappingCase {
            taper_ratio: taper,
            sweep_le_deg: sweep,
            ..case.clone()
        };
        match bad.build().unwrap_err() {
            uvlm3d::Uvlm3dError::OutOfRange { field: f, .. } => assert_eq!(f, field),
            e => panic!("{e:?}"),
        }
    }
}
