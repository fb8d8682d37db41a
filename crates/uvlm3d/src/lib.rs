//! # uvlm3d
//!
//! Three-dimensional unsteady vortex-lattice method (UVLM) for flapping, plunging, twisting and
//! bending wings — Chapter 5.1–5.4 of the dissertation.
//!
//! ## Model and conventions
//!
//! * **Frame** (ground frame of Section 5.3): `x` downstream (leading edge → trailing edge),
//!   `y` along the right span, `z` up. The free stream `U` blows along `+x`; the wing flaps in
//!   place, so wake nodes move with `V∞ + V_ind` (Eq. 5.9 with `V_A = 0`).
//! * **Lattice** ([`WingGeometry`]): planforms by spanwise sections ([`Planform`]: rectangular,
//!   swept, tapered), cambered by NACA 4-digit mean lines ([`Camber`]). Ring vortices follow
//!   Katz & Plotkin: each ring's leading segment lies on its panel's quarter chord, its control
//!   point (ring centroid, Figure 5.1) near the three-quarter chord; normals and tangents by the
//!   diagonals (Eqs. 5.1–5.2). [`Collocation::PanelThreeQuarter`] switches to PteraSoftware's
//!   rule (3/4 of the flat panel, the panel's normal; first order on cambered wings, identical on
//!   flat ones). Half wing with the root-plane image ([`Symmetry::HalfWithImage`]) or both
//!   halves; the imaged half keeps its root nodes on the symmetry plane when it flaps, so the
//!   root edge carries no net vorticity (the wing stays closed).
//! * **Segments** (Eq. 5.3 via `uvlm-core`): every segment shared by two rings is stored once
//!   with the difference of their circulations ([`lattice`]), for the bound lattice, the
//!   influence matrix and the wake — about half the work of ring-by-ring evaluation.
//! * **No penetration** (Eq. 5.7): `A Γ = −(V∞ − V_LS + V_W)·n` at the control points, with `V_LS`
//!   from the exact kinematics derivatives (Eq. 5.6, crate `kinematics`). The matrix is rebuilt
//!   and LU-factored (faer, partial pivoting, preallocated workspace) every step when the wing
//!   flaps or deforms, and factored once when it only translates. Pivot and residual checks turn
//!   a singular lattice into [`Uvlm3dError::SingularMatrix`].
//! * **Wake** ([`WakeModel`]): trailing-edge shedding of one ring row per step with the previous
//!   trailing-edge circulation (Kelvin), nodes convected by explicit Euler with the previous
//!   step's velocities (Eqs. 5.9–5.10) through a regularised (Vatistas n = 2) core, or with the
//!   free stream only (prescribed wake). The last ring row's trailing segment, where the newest
//!   wake row starts, lies a quarter of the step's relative travel `(V∞ − V_TE) Δt` behind the
//!   trailing edge (Katz & Plotkin's 0.2–0.3 rule, PteraSoftware's 0.25; [`TrailingEdgeRow`]),
//!   not a fixed quarter panel: this is what makes the loads converge at coarse time steps.
//!   A newly shed row upstream of the trailing edge is [`Uvlm3dError::WakeCrossesWing`].
//!   Optional tip shedding
//!   ([`SimulationConfig::tip_shedding`], the "with tip vorticity shedding" model of
//!   Section 5.4; off by default, the dissertation's recommended model): the wake is shed
//!   along one separation line, trailing edge plus tip side edge(s)
//!   ([`lattice::SheddingLine`]), each shed ring carrying the previous circulation of the ring
//!   next to its edge.
//! * **Loads** ([`loads`]): Katz & Plotkin (Eqs. 5.11–5.20) and Kutta–Joukowski on each bound
//!   segment plus `ρ ∂Γ/∂t A n`, both every step; power input (Eqs. 5.21–5.22), output
//!   (Eq. 5.23), efficiency (Eq. 5.24); ΔC_p per panel; coefficients on `q = ρU²/2` and the whole
//!   planform area.
//! * **Steady VLM** ([`steady_vlm`]) and legacy **VTK** output ([`write_vtk`]).
//! * **Morphing design problem** ([`morphing`], Section 5.5): time-varying twist and bending
//!   (Eqs. 5.28–5.29) with trigonometric or periodic-spline laws on a [`FlappingCase`], posed
//!   as an `optim_core::Problem` ([`MorphingProblem`]: maximise η subject to the rigid wing's
//!   mean lift and thrust), with the design limits checked before any simulation.
//!
//! Units are any consistent set; [`FlappingCase`] uses chord 1, `U = 1`, `ρ = 1`, so times are
//! in `c/U` (the dimensionless variables of Eq. 5.4 rescaled by the number of chordwise panels).
#![warn(missing_docs)]

pub mod cases;
mod error;
pub mod geometry;
pub mod lattice;
pub mod loads;
pub mod morphing;
pub mod sensitivity;
pub mod sheet;
pub mod solver;
pub mod steady;
mod velocity;
pub mod vtk;

pub use cases::{CaseResult, FlappingCase, TABLE_5_2_NACA00XX, TABLE_5_2_NACA83XX};
pub use error::Uvlm3dError;
pub use geometry::{
    Camber, Collocation, LatticeSpec, Planform, Section, Spacing, Symmetry, WingGeometry,
};
pub use loads::{Coefficients, LoadMethod, PanelFrame, cycle_mean};
pub use morphing::{MorphingError, MorphingParametrisation, MorphingProblem};
pub use sheet::{SheetSources, add_sheet_velocity};
pub use solver::{SimulationConfig, StepRecord, TrailingEdgeRow, UnsteadyVlm, WakeModel};
pub use steady::{SteadySolution, steady_vlm};
pub use uvlm_core::Core3d;
pub use vtk::write_vtk;
