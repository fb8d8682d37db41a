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

/// Coefficients of the linearised segment law at one target, from the interaction's
/// invariants ([`linearise`]): `φ` and
/// `∂φ/∂r₁ = a₁ r₁ + b r₂ + k_c (r₂ × c) + k_0 r₀`,
/// `∂φ/∂r₂ = a₂ r₂ + b r₁ + k_c (c × r₁) − k_0 r₀` (`r₀ = r₁ − r₂`), all zero where the core
/// cuts the interaction off.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Linearisation {
    /// `φ`.
    pub phi: f64,
    /// `a₁`, `a₂`, `b`, `k_c`, `k_0`.
    pub a1: f64,
    /// See [`Linearisation`].
    pub a2: f64,
    /// See [`Linearisation`].
    pub b: f64,
    /// See [`Linearisation`].
    pub kc: f64,
    /// See [`Linearisation`].
    pub k0: f64,
}

/// The linearised law of one interaction with `core`, from `c² = |r₁ × r₂|²`, `e = r₁·r₂`,
/// `|r₁|`, `|r₂|` and `|r₀|²` (the quantities a node-based kernel shares between segments);
/// [`LinearLaw`] for each core, monomorphised by [`LawKind`] in blocked kernels.
///
/// The singular and cut-off laws (`D = c² = (|r₁||r₂| − e)(|r₁||r₂| + e)`) are evaluated in
/// the cancelled form `φ = (|r₁| + |r₂|)/(4π |r₁||r₂| (|r₁||r₂| + e))`: finite on the
/// segment's line beyond its ends, where `V = 0` but `∂V/∂P` is not. The kernel's cut-off
/// zeroes `V` there within a cylinder of radius `ε` around the line, a jump of `O(ε|∂V/∂P|)`;
/// the derivative returned is that of the law outside it, which a difference with any step
/// `≫ ε` measures. Near the segment itself (projection inside, `e < 0`) and near its end
/// points the interaction is cut off as in the kernel.
#[inline(always)]
pub fn linearise(core: Core3d, c2: f64, e: f64, s1: f64, s2: f64, r02: f64) -> Linearisation {
    let v = Invariants {
        c2,
        e,
        s1,
        s2,
        inv_s1: 1.0 / s1,
        inv_s2: 1.0 / s2,
        r02,
    };
    match LawKind::of(core) {
        LawKind::Singular(l) => l.lin(v),
        LawKind::CutOff(l) => l.lin(v),
        LawKind::Rankine(l) => l.lin(v),
        LawKind::Scully(l) => l.lin(v),
        LawKind::Vatistas2(l) => l.lin(v),
    }
}

/// The invariants of one segment–target interaction that the laws read.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Invariants {
    /// `c² = |r₁ × r₂|²`.
    pub c2: f64,
    /// `e = r₁·r₂`.
    pub e: f64,
    /// `|r₁|`.
    pub s1: f64,
    /// `|r₂|`.
    pub s2: f64,
    /// `1/|r₁|` (shared per node by blocked kernels).
    pub inv_s1: f64,
    /// `1/|r₂|`.
    pub inv_s2: f64,
    /// `|r₀|² = |r₁ − r₂|²`.
    pub r02: f64,
}

/// A core's linearised law, branch-free (selects instead of early returns) so that a loop
/// over targets vectorises.
pub trait LinearLaw: Copy + Send + Sync {
    /// See [`linearise`].
    fn lin(&self, v: Invariants) -> Linearisation;
}

/// The law of each [`Core3d`], for monomorphised kernels.
#[derive(Debug, Clone, Copy)]
pub enum LawKind {
    /// [`Core3d::Singular`].
    Singular(SingularLaw),
    /// [`Core3d::CutOff`].
    CutOff(CutOffLaw),
    /// [`Core3d::Rankine`].
    Rankine(RankineLaw),
    /// [`Core3d::Scully`].
    Scully(ScullyLaw),
    /// [`Core3d::Vatistas2`].
    Vatistas2(Vatistas2Law),
}

impl LawKind {
    /// The law of `core`.
    pub fn of(core: Core3d) -> Self {
        match core {
            Core3d::Singular => LawKind::Singular(SingularLaw),
            Core3d::CutOff { eps } => LawKind::CutOff(CutOffLaw { eps2: eps * eps }),
            Core3d::Rankine { rc } => LawKind::Rankine(RankineLaw { rc2: rc * rc }),
            Core3d::Scully { rc } => LawKind::Scully(ScullyLaw { rc2: rc * rc }),
            Core3d::Vatistas2 { rc } => LawKind::Vatistas2(Vatistas2Law { rc2: rc * rc }),
        }
    }
}

/// [`Core3d::Singular`]'s law.
#[derive(Debug, Clone, Copy)]
pub struct SingularLaw;
/// [`Core3d::CutOff`]'s law (`ε²`).
#[derive(Debug, Clone, Copy)]
pub struct CutOffLaw {
    eps2: f64,
}
/// [`Core3d::Rankine`]'s law (`r_c²`).
#[derive(Debug, Clone, Copy)]
pub struct RankineLaw {
    rc2: f64,
}
/// [`Core3d::Scully`]'s law (`r_c²`).
#[derive(Debug, Clone, Copy)]
pub struct ScullyLaw {
    rc2: f64,
}
/// [`Core3d::Vatistas2`]'s law (`r_c²`).
#[derive(Debug, Clone, Copy)]
pub struct Vatistas2Law {
    rc2: f64,
}

#[inline(always)]
fn select(ok: bool, l: Linearisation) -> Linearisation {
    let z = |v: f64| if ok { v } else { 0.0 };
    Linearisation {
        phi: z(l.phi),
        a1: z(l.a1),
        a2: z(l.a2),
        b: z(l.b),
        kc: z(l.kc),
        k0: z(l.k0),
    }
}

/// The cancelled singular law, cut off near the segment's body (`c² ≤ cut2`, `e < 0`) and
/// within `end2` (squared) of its end points.
#[inline(always)]
fn line_law(v: Invariants, cut2: f64, end2: f64) -> Linearisation {
    let Invariants {
        c2,
        e,
        s1,
        s2,
        inv_s1,
        inv_s2,
        ..
    } = v;
    let p12 = s1 * s2;
    let inv_q = 1.0 / (p12 * (p12 + e));
    let phi = INV_4PI * (s1 + s2) * inv_q;
    let t = (2.0 * p12 + e) * inv_q;
    let ok = !(c2 <= cut2 && e < 0.0) && s1 * s1 > end2 && s2 * s2 > end2;
    select(
        ok,
        Linearisation {
            phi,
            a1: (INV_4PI * inv_q - phi * s2 * t) * inv_s1,
            a2: (INV_4PI * inv_q - phi * s1 * t) * inv_s2,
            b: -phi * p12 * inv_q,
            kc: 0.0,
            k0: 0.0,
        },
    )
}

/// A cored law with denominator `D` (given as `1/D`) and its partials `∂D/∂c²`, `∂D/∂|r₀|²`,
/// counted where both end points are farther than `REL_TINY2·|r₀|²` (squared).
#[inline(always)]
fn cored_law(v: Invariants, inv_d: f64, d_c2: f64, d_r02: f64) -> Linearisation {
    let Invariants {
        e,
        s1,
        s2,
        inv_s1,
        inv_s2,
        r02,
        ..
    } = v;
    let tiny = REL_TINY2 * r02;
    let p12 = s1 * s2;
    let inv_pd = inv_d * inv_s1 * inv_s2;
    let phi = INV_4PI * (s1 + s2) * (p12 - e) * inv_pd;
    let phi_d = -phi * inv_d;
    let ok = s1 * s1 > tiny && s2 * s2 > tiny;
    // ∂c²/∂r₁ = 2 r₂ × c, ∂c²/∂r₂ = 2 c × r₁, ∂|r₀|²/∂r₁ = −∂|r₀|²/∂r₂ = 2 r₀
    select(
        ok,
        Linearisation {
            phi,
            a1: (INV_4PI * ((p12 - e) + (s1 + s2) * s2) * inv_pd - phi * inv_s1) * inv_s1,
            a2: (INV_4PI * ((p12 - e) + (s1 + s2) * s1) * inv_pd - phi * inv_s2) * inv_s2,
            b: -INV_4PI * (s1 + s2) * inv_pd,
            kc: 2.0 * phi_d * d_c2,
            k0: 2.0 * phi_d * d_r02,
        },
    )
}

impl LinearLaw for SingularLaw {
    #[inline(always)]
    fn lin(&self, v: Invariants) -> Linearisation {
        let tiny = REL_TINY2 * v.r02;
        line_law(v, tiny * v.r02, tiny)
    }
}

impl LinearLaw for CutOffLaw {
    #[inline(always)]
    fn lin(&self, v: Invariants) -> Linearisation {
        line_law(v, self.eps2 * v.r02, self.eps2)
    }
}

impl LinearLaw for RankineLaw {
    #[inline(always)]
    fn lin(&self, v: Invariants) -> Linearisation {
        let k = self.rc2 * v.r02;
        let outside = v.c2 > k;
        let d = if outside { v.c2 } else { k };
        let (d_c2, d_r02) = if outside { (1.0, 0.0) } else { (0.0, self.rc2) };
        cored_law(v, 1.0 / d, d_c2, d_r02)
    }
}

impl LinearLaw for ScullyLaw {
    #[inline(always)]
    fn lin(&self, v: Invariants) -> Linearisation {
        cored_law(v, 1.0 / (v.c2 + self.rc2 * v.r02), 1.0, self.rc2)
    }
}

impl LinearLaw for Vatistas2Law {
    #[inline(always)]
    fn lin(&self, v: Invariants) -> Linearisation {
        let k = self.rc2 * v.r02;
        let inv_d = 1.0 / (v.c2 * v.c2 + k * k).sqrt();
        cored_law(v, inv_d, v.c2 * inv_d, self.rc2 * k * inv_d)
    }
}

impl SegmentTangent {
    /// Linearisation of the segment `a → b` at target `p` with `core`.
    #[inline]
    pub fn new(p: [f64; 3], a: [f64; 3], b: [f64; 3], core: Core3d) -> Self {
        let r1 = [p[0] - a[0], p[1] - a[1], p[2] - a[2]];
        let r2 = [p[0] - b[0], p[1] - b[1], p[2] - b[2]];
        let r0 = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let c = cross(r1, r2);
        let l = linearise(
            core,
            dot(c, c),
            dot(r1, r2),
            dot(r1, r1).sqrt(),
            dot(r2, r2).sqrt(),
            dot(r0, r0),
        );
        // (a cut-off interaction has every coefficient zero: V and all adjoints vanish)
        let (r2c, cr1) = (cross(r2, c), cross(c, r1));
        Self {
            r1,
            r2,
            c,
            phi: l.phi,
            dphi1: std::array::from_fn(|i| {
                l.a1 * r1[i] + l.b * r2[i] + l.kc * r2c[i] + l.k0 * r0[i]
            }),
            dphi2: std::array::from_fn(|i| {
                l.a2 * r2[i] + l.b * r1[i] + l.kc * cr1[i] - l.k0 * r0[i]
            }),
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
