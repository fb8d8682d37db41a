//! # uvlm-core
//!
//! Biot–Savart kernels and vortex-element storage shared by the 2-D and 3-D unsteady
//! vortex-lattice solvers of aerorom.
//!
//! ## Model and conventions
//!
//! * **2-D point vortex** (dissertation Eq. 3.3):
//!   `V(r) = −(Γ/2π) e_z × (r − r₀)/|r − r₀|²`, i.e. `u = Γ·dy/(2π r²)`, `v = −Γ·dx/(2π r²)` with
//!   `(dx, dy) = r − r₀`. **A positive Γ turns clockwise** (the dissertation's and Katz & Plotkin's
//!   2-D convention); with a free stream in +x, a positive bound circulation gives positive lift.
//!   Regularised cores: see [`Core2d`] (vortex blob for wakes, Eq. 3.13's "vortex blob concept").
//! * **3-D straight segment** (dissertation Eq. 5.3, written in the Katz & Plotkin vector form):
//!   from `A` to `B` with circulation Γ (right-handed about `B − A`),
//!   `V(P) = Γ/(4π) · (r₁ × r₂)/|r₁ × r₂|² · r₀·(r₁/|r₁| − r₂/|r₂|)`, with `r₁ = P − A`,
//!   `r₂ = P − B`, `r₀ = B − A`. This equals `Γ/(4πh)(cos θ₁ − cos θ₂) e` of Eq. 5.3 (the printed
//!   `2π` there is a typo: the infinite-line limit must be `Γ/(2πh)`, which the tests check).
//!   Regularised cores: see [`Core3d`]. On the segment's own line (and at its end points) the
//!   velocity is exactly zero, never NaN.
//! * **Vortex ring**: four segments `c₀→c₁→c₂→c₃→c₀` with one Γ ([`ring_velocity`]); a positive
//!   Γ circulates right-handed about `n ∝ (c₂ − c₀) × (c₃ − c₁)` (the normal of Eq. 5.1) and
//!   induces velocity along `+n` through the ring (tested on the axis of a square ring).
//!
//! ## Batched evaluation
//!
//! Sources and targets are stored as structures of arrays ([`Vortices2d`], [`Points2d`],
//! [`Segments3d`], [`Points3d`]). The batched kernels ([`accumulate_velocity_2d`],
//! [`accumulate_velocity_3d`]) loop over blocks of [`TARGET_BLOCK`] targets held in stack arrays
//! and, for each source, update the whole block: the innermost loop is a branch-free map over
//! independent targets, so it vectorises with baseline SSE2 (no `-C target-cpu`, no fast-math)
//! and sums each target's sources in source order, so batched results equal the scalar kernels
//! bit for bit. The `par_` variants split the targets over rayon tasks; nothing allocates inside
//! the loops.
//!
//! ## Wake storage
//!
//! [`Wake2d`] (point vortices) and [`WakeLattice3d`] (rows of wake nodes and rings) are SoA
//! vectors with preallocated capacity and amortised growth: shedding appends, it never copies
//! the whole wake.
#![warn(missing_docs)]

mod batch2d;
mod batch3d;
mod core2d;
mod core3d;
mod error;
mod tangent3d;
mod wake;

pub use batch2d::{
    Points2d, Vortices2d, accumulate_velocity_2d, par_accumulate_velocity_2d, velocity_2d_at,
};
pub use batch3d::{
    Points3d, Segments3d, accumulate_velocity_3d, par_accumulate_velocity_3d, velocity_3d_at,
};
pub use core2d::{Core2d, point_vortex_velocity, point_vortex_vorticity};
pub use core3d::{Core3d, ring_velocity, segment_velocity};
pub use error::CoreError;
pub use tangent3d::{
    CutOffLaw, Invariants, LawKind, LinearLaw, Linearisation, RankineLaw, ScullyLaw,
    SegmentAdjoint, SegmentTangent, SingularLaw, Vatistas2Law, linearise,
};
pub use wake::{Wake2d, WakeLattice3d};

/// Number of targets processed together in the batched kernels (fits L1 with room to spare).
pub const TARGET_BLOCK: usize = 64;

/// Minimum number of targets per rayon task in the `par_` kernels.
pub const PAR_MIN_TARGETS: usize = 2 * TARGET_BLOCK;

/// `1/(2π)`.
pub(crate) const INV_2PI: f64 = 0.5 * std::f64::consts::FRAC_1_PI;
/// `1/(4π)`.
pub(crate) const INV_4PI: f64 = 0.25 * std::f64::consts::FRAC_1_PI;
