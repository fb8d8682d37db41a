//! The linearised segment–point interaction against central differences of
//! `segment_velocity`, for every core, and its velocity against the kernel.

use uvlm_core::{Core3d, SegmentTangent, segment_velocity};

fn cores() -> [Core3d; 5] {
    [
        Core3d::Singular,
        Core3d::CutOff { eps: 1e-3 },
        Core3d::Rankine { rc: 0.3 },
        Core3d::Scully { rc: 0.3 },
        Core3d::Vatistas2 { rc: 0.3 },
    ]
}

/// Deterministic pseudo-random numbers in [−1, 1).
fn rnd(i: usize) -> f64 {
    let x = ((i as f64 + 1.0) * 12.9898).sin() * 43758.5453;
    2.0 * (x - x.floor()) - 1.0
}

#[test]
fn vjp_equals_central_differences_for_every_core() {
    let vbar = [0.3, -0.7, 0.5];
    for core in cores() {
        for case in 0..40 {
            let r = |k: usize| rnd(case * 17 + k);
            let a = [r(0), r(1), r(2)];
            let b = [
                a[0] + 0.8 + 0.3 * r(3),
                a[1] + 0.4 * r(4),
                a[2] + 0.4 * r(5),
            ];
            // targets from far to inside the core (the Rankine kink at h = r_c is avoided by
            // the random spread; a target exactly on it has a one-sided derivative)
            let scale = [2.0, 0.5, 0.1][case % 3];
            let p = [
                0.5 * (a[0] + b[0]) + scale * r(6),
                a[1] + scale * r(7),
                a[2] + scale * r(8),
            ];
            let g = 1.3 + r(9);
            let t = SegmentTangent::new(p, a, b, core);
            let v = t.velocity(g);
            let v0 = segment_velocity(p, a, b, g, core);
            let vs = v0.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            for i in 0..3 {
                // two algebraically equal forms of Eq. 5.3: round-off only
                assert!(
                    (v[i] - v0[i]).abs() <= 1e-12 * (1.0 + vs),
                    "{core:?} {case}"
                );
            }
            let adj = t.vjp(g, vbar);
            let j = |p: [f64; 3], a: [f64; 3], b: [f64; 3], g: f64| {
                let v = segment_velocity(p, a, b, g, core);
                v[0] * vbar[0] + v[1] * vbar[1] + v[2] * vbar[2]
            };
            // central differences, h = 1e-6 on O(1) geometry: error ≈ h²|V'''| + 1e-16|V|/h,
            // below 1e-8 relative; the bound 1e-6·(1 + scale) is well above that
            let h = 1e-6;
            let check = |name: &str, ad: f64, fd: f64, s: f64| {
                assert!(
                    (ad - fd).abs() <= 1e-6 * (1.0 + s),
                    "{core:?} case {case} {name}: adjoint {ad} vs difference {fd}"
                );
            };
            let s = adj
                .p
                .iter()
                .chain(&adj.a)
                .chain(&adj.b)
                .fold(0.0f64, |m, x| m.max(x.abs()));
            for k in 0..3 {
                let e = |x: [f64; 3], d: f64| {
                    let mut y = x;
                    y[k] += d;
                    y
                };
                let fp = (j(e(p, h), a, b, g) - j(e(p, -h), a, b, g)) / (2.0 * h);
                let fa = (j(p, e(a, h), b, g) - j(p, e(a, -h), b, g)) / (2.0 * h);
                let fb = (j(p, a, e(b, h), g) - j(p, a, e(b, -h), g)) / (2.0 * h);
                check("target", adj.p[k], fp, s);
                check("start", adj.a[k], fa, s);
                check("end", adj.b[k], fb, s);
            }
            let fg = (j(p, a, b, g + h) - j(p, a, b, g - h)) / (2.0 * h);
            check("circulation", adj.gamma, fg, adj.gamma.abs());
        }
    }
}

#[test]
fn a_target_on_the_segment_line_has_zero_velocity_and_derivatives() {
    for core in cores() {
        let t = SegmentTangent::new([2.0, 0.0, 0.0], [0.0; 3], [1.0, 0.0, 0.0], core);
        let adj = t.vjp(1.0, [1.0, 1.0, 1.0]);
        assert_eq!(t.velocity(1.0), [0.0; 3]);
        assert_eq!(adj.gamma, 0.0);
        assert!(
            adj.p
                .iter()
                .chain(&adj.a)
                .chain(&adj.b)
                .all(|x| x.is_finite())
        );
    }
}

#[test]
fn on_the_line_beyond_the_ends_the_derivative_is_the_laws_slope() {
    // V = 0 on the segment's line beyond its ends, but moving the target off the line changes
    // V at first order: the cancelled form of the singular and cut-off laws gives that slope
    // (a difference with step ≫ ε = 1e-10 sees it too). Step 1e-3: the kernel's form
    // d₁|r₂| − d₂|r₁| cancels to O(δ²) near the line, so a smaller step loses digits; the
    // central difference of this odd function has truncation O(δ²) ≈ 1e-6 relative.
    for core in [Core3d::Singular, Core3d::CutOff { eps: 1e-10 }] {
        let (a, b) = ([0.0, 0.0, 0.0], [1.0, 0.0, 0.0]);
        for p in [[2.5, 0.0, 0.0], [-0.7, 0.0, 0.0]] {
            let t = SegmentTangent::new(p, a, b, core);
            assert_eq!(t.velocity(1.0), [0.0; 3]);
            for (k, vbar) in [[0.0, 0.0, 1.0], [0.0, 1.0, 0.0]].into_iter().enumerate() {
                let adj = t.vjp(1.0, vbar);
                let h = 1e-3;
                let j = |d: f64| {
                    let mut q = p;
                    q[1 + k] += d; // move along y for the z wash, along z for the y wash
                    let v = segment_velocity(q, a, b, 1.0, core);
                    v[0] * vbar[0] + v[1] * vbar[1] + v[2] * vbar[2]
                };
                let fd = (j(h) - j(-h)) / (2.0 * h);
                let ad = adj.p[1 + k];
                assert!(
                    fd.abs() > 1e-3,
                    "{core:?} {p:?}: the slope is not zero ({fd})"
                );
                assert!(
                    (ad - fd).abs() <= 1e-5 * fd.abs(),
                    "{core:?} {p:?}: {ad} vs {fd}"
                );
            }
        }
    }
}
