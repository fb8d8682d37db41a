//! Linearisation of one segment–point interaction (Eq. 5.3), for the adjoint of the 3-D UVLM:
//! the derivatives of the induced velocity with respect to the target, both end points and the
//! circulation, exact for every [`Core3d`].
//!
//! With `r₁ = P − A`, `r₂ = P − B` the velocity is `V = Γ φ(r₁, r₂) c`, `c = r₁ × r₂`,
//! `φ = (|r₁| + |r₂|)(|r₁||r₂| − r₁·r₂) / (4π |r₁||r₂| D)`, where `D` is the core's
//! denominator in `c² = |c|²` and `|r₀|² = |r₁ − r₂|²` (the conventions of
//! [`segment_velocity`](crate::segment_velocity)): `c²` for the singular and cut-off cores,
//! `max(c², r_c²|r₀|²)` (Rankine), `c² + r_c²|r₀|²` (Scully), `√(c⁴ + r_c⁴|r₀|⁴)` (Vatistas
//! `n = 2`). Where a core cuts the interaction off, `V ≡ 0` and so is every derivative, except
//! on a segment's line beyond its ends for the singular and cut-off laws (see `new`).

use crate::Core3d;
use crate::INV_4PI;
use crate::core3d::REL_TINY2;

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// The linearised interaction of the segment `A → B` with the target `P` per unit circulation.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SegmentTangent {
    r1: [f64; 3],
    r2: [f64; 3],
    /// `r₁ × r₂`.
    c: [f64; 3],
    /// `φ` (zero where the core cuts off).
    phi: f64,
    /// `∂φ/∂r₁`, `∂φ/∂r₂`.
    dphi1: [f64; 3],
    dphi2: [f64; 3],
}

/// Adjoint of one interaction: `∂J/∂P`, `∂J/∂A`, `∂J/∂B`, `∂J/∂Γ`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SegmentAdjoint {
    /// Target.
    pub p: [f64; 3],
    /// Start point.
    pub a: [f64; 3],
    /// End point.
    pub b: [f64; 3],
    /// Circulation.
    pub gamma: f64,
}

impl SegmentTangent {
    /// Linearisation of the segment `a → b` at target `p` with `core`.
    #[inline]
    pub fn new(p: [f64; 3], a: [f64; 3], b: [f64; 3], core: Core3d) -> Self {
        let r1 = [p[0] - a[0], p[1] - a[1], p[2] - a[2]];
        let r2 = [p[0] - b[0], p[1] - b[1], p[2] - b[2]];
        let r0 = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let c = cross(r1, r2);
        let c2 = dot(c, c);
        let r02 = dot(r0, r0);
        let (n1, n2) = (dot(r1, r1), dot(r2, r2));
        let tiny = REL_TINY2 * r02;
        let (s1, s2) = (n1.sqrt(), n2.sqrt());
        let p12 = s1 * s2;
        let e = dot(r1, r2);
        // The singular and cut-off laws (D = c² = (|r₁||r₂| − e)(|r₁||r₂| + e)) are evaluated
        // in the cancelled form φ = (|r₁| + |r₂|)/(4π |r₁||r₂| (|r₁||r₂| + e)): finite on the
        // segment's line beyond its ends, where V = 0 but ∂V/∂P is not. The kernel's cut-off
        // zeroes V there within a cylinder of radius ε around the line, a jump of O(ε|∂V/∂P|);
        // the derivative returned is that of the law outside it, which a difference with any
        // step ≫ ε measures. Near the segment itself (projection inside, e < 0) and near its
        // end points the interaction is cut off as in the kernel.
        let line = |cut2: f64, end2: f64| {
            let near_body = c2 <= cut2 && e < 0.0;
            if near_body || n1 <= end2 || n2 <= end2 {
                return Self::default();
            }
            let q = p12 * (p12 + e);
            let phi = INV_4PI * (s1 + s2) / q;
            let phi_s1 = INV_4PI / q - phi * s2 * (2.0 * p12 + e) / q;
            let phi_s2 = INV_4PI / q - phi * s1 * (2.0 * p12 + e) / q;
            let phi_e = -phi * p12 / q;
            Self {
                r1,
                r2,
                c,
                phi,
                dphi1: std::array::from_fn(|i| phi_s1 * r1[i] / s1 + phi_e * r2[i]),
                dphi2: std::array::from_fn(|i| phi_s2 * r2[i] / s2 + phi_e * r1[i]),
            }
        };
        // (D, ∂D/∂c², ∂D/∂|r₀|², whether the interaction counts) of the cored laws
        let (d, d_c2, d_r02, ok) = match core {
            Core3d::Singular => return line(tiny * r02, tiny),
            Core3d::CutOff { eps } => return line(eps * eps * r02, eps * eps),
            Core3d::Rankine { rc } => {
                let k = rc * rc * r02;
                let ok = n1 > tiny && n2 > tiny;
                if c2 > k {
                    (c2, 1.0, 0.0, ok)
                } else {
                    (k, 0.0, rc * rc, ok)
                }
            }
            Core3d::Scully { rc } => (c2 + rc * rc * r02, 1.0, rc * rc, n1 > tiny && n2 > tiny),
            Core3d::Vatistas2 { rc } => {
                let k = rc * rc * r02;
                let d = (c2 * c2 + k * k).sqrt();
                (d, c2 / d, rc * rc * k / d, n1 > tiny && n2 > tiny)
            }
        };
        if !ok {
            return Self::default();
        }
        let pd = p12 * d;
        let phi = INV_4PI * (s1 + s2) * (p12 - e) / pd;
        let phi_s1 = INV_4PI * ((p12 - e) + (s1 + s2) * s2) / pd - phi / s1;
        let phi_s2 = INV_4PI * ((p12 - e) + (s1 + s2) * s1) / pd - phi / s2;
        let phi_e = -INV_4PI * (s1 + s2) / pd;
        let phi_d = -phi / d;
        // ∂c²/∂r₁ = 2 r₂ × c, ∂c²/∂r₂ = 2 c × r₁, ∂|r₀|²/∂r₁ = −∂|r₀|²/∂r₂ = 2 r₀ (r₀ = r₁ − r₂)
        let (r2c, cr1) = (cross(r2, c), cross(c, r1));
        let dphi1 = std::array::from_fn(|i| {
            phi_s1 * r1[i] / s1 + phi_e * r2[i] + phi_d * 2.0 * (d_c2 * r2c[i] + d_r02 * r0[i])
        });
        let dphi2 = std::array::from_fn(|i| {
            phi_s2 * r2[i] / s2 + phi_e * r1[i] + phi_d * 2.0 * (d_c2 * cr1[i] - d_r02 * r0[i])
        });
        Self {
            r1,
            r2,
            c,
            phi,
            dphi1,
            dphi2,
        }
    }

    /// Velocity for circulation `gamma` (equal to [`crate::segment_velocity`] to round-off).
    #[inline]
    pub fn velocity(&self, gamma: f64) -> [f64; 3] {
        let f = gamma * self.phi;
        [f * self.c[0], f * self.c[1], f * self.c[2]]
    }

    /// Reverse of [`Self::velocity`] with circulation `gamma`: the adjoints of the target, the
    /// end points and the circulation for the velocity adjoint `vbar`.
    #[inline]
    pub fn vjp(&self, gamma: f64, vbar: [f64; 3]) -> SegmentAdjoint {
        let vc = dot(vbar, self.c);
        let phi_bar = gamma * vc;
        let cb = gamma * self.phi;
        let cbar = [cb * vbar[0], cb * vbar[1], cb * vbar[2]];
        // c = r₁ × r₂: r̄₁ += r₂ × c̄, r̄₂ += c̄ × r₁
        let (x1, x2) = (cross(self.r2, cbar), cross(cbar, self.r1));
        let r1b: [f64; 3] = std::array::from_fn(|i| phi_bar * self.dphi1[i] + x1[i]);
        let r2b: [f64; 3] = std::array::from_fn(|i| phi_bar * self.dphi2[i] + x2[i]);
        SegmentAdjoint {
            p: [r1b[0] + r2b[0], r1b[1] + r2b[1], r1b[2] + r2b[2]],
            a: [-r1b[0], -r1b[1], -r1b[2]],
            b: [-r2b[0], -r2b[1], -r2b[2]],
            gamma: self.phi * vc,
        }
    }
}
