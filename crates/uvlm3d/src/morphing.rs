//! The morphing design problem of Section 5.5 as an [`optim_core::Problem`]: maximise the
//! propulsive efficiency of a flapping wing by time-varying twist and bending, with its mean
//! lift and thrust held at least at the rigid wing's.
//!
//! ## Model
//! * **Wing and flapping** — a base [`FlappingCase`] (Table 5.1: rectangular AR 6 wing,
//!   `A_φ = 45°`, `k = 0.1`, root angle α, NACA 83XX or 00XX camber, lattice, time steps,
//!   wake model). Its points move by Eq. 5.25, `R = [T](X₀ + γ_b^c i_y + γ_b i_z)` with
//!   `[T] = R_y(α) R_x(φ) R_y(β)` (Section 5.3; crate `kinematics`), flapping by Eq. 5.26 with
//!   `M_φ = ψ_φ = 0`, `φ(t) = A_φ sin ωt`, and `k = ωc/(2U)` (Eq. 5.27).
//! * **Morphing** — Eq. 5.28, `β(y, t) = Σ_i β_i(t) F_i(y)` about the leading edge (Section
//!   5.4.2) and `γ_b(y, t) = Σ_i γ_bi(t) G_i(y)`, with the shapes of Eq. 5.29
//!   ([`kinematics::morphing::ModeShape`]; `F₁ = y/(s/2)`, `G₁ = (y/s)²`, `s` the full span).
//!   Eq. 5.29 prints **the same polynomial for `F₂` and `G₂`**,
//!   `−192η⁴ + 224η³ − 60η²` (`η = y/s`); it is kept as printed (`ModeShape::F2` and `G2`
//!   evaluate it alike), not replaced by a guess.
//! * **Time laws** — Section 5.5.2 ([`MorphingParametrisation`], [`TimeLawFamily`]):
//!   trigonometric `β_i(t) = A sin(ωt + ψ)` at the flapping frequency, or a periodic cubic
//!   spline through `m` breakpoints equally spaced over one period, the last equal to the
//!   first (`kinematics::spline::PeriodicSpline`: value, slope and curvature periodic).
//! * **Problem** — Section 5.5.1: `max η` subject to `C̄_L ≥ C̄_L,bl`, `C̄_T ≥ C̄_T,bl`,
//!   `v ∈ D`. [`MorphingProblem`] poses it for the minimising core: objective `−η`, constraint
//!   responses `[C̄_L, C̄_T]` with [`Limit::AtLeast`] of the baseline (so `g = C̄_bl − C̄ ≤ 0`),
//!   all three from one simulation. Means are over the last cycle ([`FlappingCase::run`]) by
//!   the chosen [`LoadMethod`] and [`InputPower`] ([`MeansDefinition`]): `C̄_P` is the mean
//!   power against the flapping and morphing motion ([`Coefficients::cp`], Eqs. 5.21–5.22)
//!   or Eq. 5.21 with forward flight ([`Coefficients::cp_flight`]), and `η = C̄_T/C̄_P`
//!   (Eq. 5.24).
//! * **Baseline** — Table 5.2's role: this model's own run of the same case without morphing
//!   ([`MorphingProblem::new`]), not the printed numbers; the zero design reproduces it bit
//!   for bit. The box `D` (Tables 5.3, 5.6) belongs to the study; [`MorphingProblem::check_bounds`]
//!   checks one against the limits below.
//!
//! ## Design vector, units and conventions
//! | entry | unit | meaning |
//! |---|---|---|
//! | `A_βi` | deg | twist amplitude at the tip (`F₁(s/2) = F₂(s/2) = 1`) |
//! | `A_γbi` | chords | bending amplitude of the modal coordinate (tip deflection `γ_b1/4`, `γ_b2`) |
//! | `ψ_βi`, `ψ_γbi` | deg | phase |
//! | `K_βi^j` | deg | twist spline value at breakpoint `j` |
//! | `K_γbi^j` | chords | bending spline value at breakpoint `j` |
//!
//! Order: mode by mode in the dissertation's order `β₁, β₂, γ_b1, γ_b2`, restricted to the
//! modes used ([`Mode::ORDER`]); `{A, ψ}` per mode, or `{K¹ … K^{m−1}}` per mode. Case 1 is
//! `{A_β1, ψ_β1, A_γb1, ψ_γb1}`, the 8-variable case
//! `{A_β1, ψ_β1, A_β2, ψ_β2, A_γb1, ψ_γb1, A_γb2, ψ_γb2}`, Case 2 `{K_β1, K_γb1}` (14 with
//! `m = 8`), Case 3 `{K_β1, K_β2, K_γb1, K_γb2}` (28).
//!
//! Signs and phases, all relative to the flapping `φ(t) = A_φ sin ωt` of Eq. 5.26:
//! * `φ > 0` lowers the right tip (`R_x` as printed in Section 5.3), so `t = 0` is
//!   mid-downstroke (`φ = 0`, tip moving down), the bottom of the stroke is `t = T/4`, the
//!   upstroke `T/4 < t < 3T/4`, the top `t = 3T/4`.
//! * `β > 0` is nose up (`R_y` as printed: it lowers the trailing edge), about the leading edge.
//! * `γ_b > 0` deflects along the wing's own `+z` (Eq. 5.25's `γ_b i_z` before `[T]`): up
//!   when the wing is level.
//! * `ψ` is the phase lead of a mode over the flapping, `β_i(t) = A sin(ωt + ψ)` with the same
//!   `ω` (Section 5.5.2: "the frequencies of twist and bending are considered the same as the
//!   frequency of the flapping motion"): `ψ = 0` is in phase with `φ` (largest nose-up twist
//!   at the bottom of the stroke), `ψ = 90°` gives `A cos ωt` (largest at mid-downstroke).
//!   This is the printed form, with the flapping law's own phase (`ψ_φ = 0`) as the reference,
//!   and it is the convention of [`FlappingCase::twist_phase_deg`], so the same first-twist
//!   design builds the same simulation either way (tested bit for bit). A negative amplitude
//!   is the same law as the opposite phase.
//! * Spline breakpoint `K^j` sits at `t_j = (j − 1) T/(m − 1)`, `j = 1 … m`, with `K^m = K¹`:
//!   `K¹` at `t = 0` (mid-downstroke). Section 5.5.2 says only that the spline's placement in
//!   time is not a design variable; the flapping law's origin makes a spline through
//!   `A sin(ωt_j + ψ)` approach the trigonometric design `{A, ψ}` (tested).
//!
//! Whether these signs are Stanford and Beran's (whose optima Tables 5.4–5.7 compare with)
//! is not stated in the dissertation.
//!
//! ## Limits
//! Checked before any simulation ([`MorphingProblem::validate`], named [`MorphingError`]s):
//! the length and finiteness of the design; each twist mode's angle `max_t |β_i(t)| < 90°`;
//! the bending slope `max_{y,t} |Σ_i γ_bi(t) G_i'(y)| < 1` on the whole span, the limit of
//! Eq. 5.25's length-preserving correction `√(1 − γ_b'²)`. Both maxima over the cycle are
//! exact (a spline's between its breakpoints too); the span maximum is an upper bound from a
//! 1025-point grid with a Lipschitz margin ([`limits`]). [`MorphingProblem::check_bounds`]
//! passes a box when every design in it passes, bounding a spline by
//! [`SPLINE_OVERSHOOT`] `× max |K|`. Splines need `m ≥ 4` breakpoints
//! ([`MorphingError::TooFewBreakpoints`]). A design that passes never stops the simulation in
//! the kinematics.
//!
//! On the AR 6 wing (`s = 6c`, `max|G₁'| = 1/s`, `max|G₂'| = 12.30/s`) Table 5.3's boxes
//! (4 and 8 variables) and Table 5.6's box for Case 2 pass; Table 5.6's box for Case 3 does
//! not: its designs with `|K_γb1| = 0.7c`, `|K_γb2| = 0.3c` in the spline's worst sign
//! pattern reach a slope of 1.13 between breakpoints (`tests/morphing.rs`).
//!
//! ## Example
//! ```
//! use optim_core::{Limit, Problem};
//! use uvlm3d::morphing::{MorphingParametrisation, MorphingProblem};
//! use uvlm3d::{FlappingCase, LoadMethod, WakeModel};
//!
//! // A coarse version of the Table 5.1 wing (the study uses FlappingCase::table_5_1()).
//! let case = FlappingCase {
//!     chordwise: 2,
//!     spanwise: 4,
//!     steps_per_cycle: 16,
//!     cycles: 1,
//!     wake: WakeModel::Prescribed,
//!     ..FlappingCase::table_5_1()
//! };
//! let problem =
//!     MorphingProblem::new(case, MorphingParametrisation::case_1(), LoadMethod::KatzPlotkin)?;
//! // Table 5.3's box for {A_β1, ψ_β1, A_γb1, ψ_γb1}
//! problem.check_bounds(&[0.0, -180.0, 0.0, -180.0], &[45.0, 180.0, 0.7, 180.0])?;
//! let bl = problem.baseline();
//! assert_eq!(problem.limits(), vec![Limit::AtLeast(bl.cl), Limit::AtLeast(bl.ct)]);
//! let r = problem.evaluate(&[6.67, 10.0, 0.607, -88.89])?;
//! let run = problem.simulate(&[6.67, 10.0, 0.607, -88.89])?;
//! assert_eq!(r.objective, -run.means.eta);
//! assert_eq!(r.constraints, vec![run.means.cl, run.means.ct]);
//! # Ok::<(), optim_core::EvalError>(())
//! ```

mod error;
mod gradients;
pub mod limits;
mod parametrisation;

use std::sync::atomic::{AtomicUsize, Ordering};

use optim_core::{EvalError, Limit, Problem, Responses};
use serde::{Deserialize, Serialize};

use crate::cases::{CaseResult, FlappingCase};
use crate::loads::{Coefficients, LoadMethod};
use crate::solver::StepRecord;

pub use error::MorphingError;
pub use gradients::{DerivativeSource, DesignGradients};
pub use limits::{MAX_BENDING_SLOPE, MAX_TWIST_DEG, SPLINE_OVERSHOOT};
pub use parametrisation::{
    Mode, ModeLaws, Modes, MorphingParametrisation, TimeLawFamily, Variable, VariableKind,
};

impl MorphingParametrisation {
    /// Checks design `x` against the limits (module docs) on a wing of full span
    /// `span_chords` (chords; the aspect ratio of a [`FlappingCase`]).
    ///
    /// # Errors
    /// [`MorphingError::WrongLength`], [`MorphingError::NotFinite`],
    /// [`MorphingError::TwistLimit`], [`MorphingError::BendingSlopeLimit`],
    /// [`MorphingError::NotPositive`] (span) and the errors of [`Self::dimension`].
    pub fn validate_design(&self, span_chords: f64, x: &[f64]) -> Result<(), MorphingError> {
        limits::validate_design(self, span_chords, x)
    }

    /// Checks that every design in the box `[lower, upper]` passes
    /// [`Self::validate_design`] on a wing of full span `span_chords` (chords).
    ///
    /// # Errors
    /// [`MorphingError::WrongLength`], [`MorphingError::NotFinite`],
    /// [`MorphingError::InvertedBounds`], [`MorphingError::TwistLimit`],
    /// [`MorphingError::BendingSlopeLimit`] (with the box's supremum),
    /// [`MorphingError::NotPositive`] and the errors of [`Self::dimension`].
    pub fn check_bounds(
        &self,
        span_chords: f64,
        lower: &[f64],
        upper: &[f64],
    ) -> Result<(), MorphingError> {
        limits::check_box(self, span_chords, lower, upper)
    }
}

/// Which input power `C̄_P` (and so `η = C̄_T/C̄_P`) the means use. Eq. 5.21's `V_motion`
/// can be read two ways ([`crate::loads`]); the dissertation does not settle which one
/// Table 5.2 used.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum InputPower {
    /// Work against the flapping and morphing motion ([`Coefficients::cp`]); the `η` of
    /// [`CaseResult`] and [`crate::cycle_mean`].
    Motion,
    /// Eq. 5.21 with the panel velocity of Eq. 5.11, forward flight included
    /// ([`Coefficients::cp_flight`]); the reading the `ch5-validation` study reports first.
    ForwardFlight,
}

/// How the cycle means are read from a run: load method and input power.
/// `LoadMethod::X.into()` is `{loads: X, power: InputPower::Motion}`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct MeansDefinition {
    /// Load method of `C̄_L`, `C̄_T`, `C̄_P`.
    pub loads: LoadMethod,
    /// Input power of `C̄_P` and `η`.
    pub power: InputPower,
}

impl From<LoadMethod> for MeansDefinition {
    fn from(loads: LoadMethod) -> Self {
        Self {
            loads,
            power: InputPower::Motion,
        }
    }
}

impl MeansDefinition {
    /// The step coefficients of `r` by [`Self::loads`].
    pub fn pick(&self, r: &StepRecord) -> Coefficients {
        self.select(r.katz_plotkin, r.kutta_joukowski)
    }

    fn select(&self, katz_plotkin: Coefficients, kutta_joukowski: Coefficients) -> Coefficients {
        match self.loads {
            LoadMethod::KatzPlotkin => katz_plotkin,
            LoadMethod::KuttaJoukowski => kutta_joukowski,
        }
    }
}

/// Last-cycle means of one [`MeansDefinition`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CycleMeans {
    /// `C̄_L`.
    pub cl: f64,
    /// `C̄_T`.
    pub ct: f64,
    /// `C̄_P` by [`MeansDefinition::power`].
    pub cp: f64,
    /// `η = C̄_T/C̄_P` (Eq. 5.24).
    pub eta: f64,
}

impl CycleMeans {
    /// The means of `result` by `definition` (a [`LoadMethod`] converts, with
    /// [`InputPower::Motion`]).
    pub fn of(result: &CaseResult, definition: impl Into<MeansDefinition>) -> Self {
        let d = definition.into();
        let m = d.select(result.katz_plotkin, result.kutta_joukowski);
        let cp = match d.power {
            InputPower::Motion => m.cp,
            InputPower::ForwardFlight => m.cp_flight,
        };
        Self {
            cl: m.cl,
            ct: m.ct,
            cp,
            eta: m.ct / cp,
        }
    }

    fn check_finite(&self) -> Result<(), MorphingError> {
        let fields = [
            ("cl", self.cl),
            ("ct", self.ct),
            ("cp", self.cp),
            ("eta", self.eta),
        ];
        match fields.into_iter().find(|(_, v)| !v.is_finite()) {
            Some((field, value)) => Err(MorphingError::BaselineNotFinite { field, value }),
            None => Ok(()),
        }
    }
}

/// One simulated design: means, laws and the full run (per-step history of both methods).
#[derive(Debug, Clone, PartialEq)]
pub struct MorphingRun {
    /// Last-cycle means by the problem's [`MeansDefinition`].
    pub means: CycleMeans,
    /// The definition of [`Self::means`]; [`Self::series`] uses its load method.
    pub definition: MeansDefinition,
    /// The design's time laws (twist in rad, bending in chords), e.g. to plot `β_i(t)`.
    pub laws: ModeLaws,
    /// The run: every step's loads by both methods, both methods' means, cost counters.
    pub result: CaseResult,
}

impl MorphingRun {
    /// Every step's loads (`t` in `c/U`, from `t = 0`).
    pub fn history(&self) -> &[StepRecord] {
        &self.result.history
    }

    /// `(t, coefficients)` of every step by the definition's load method (e.g. the
    /// lift–thrust plots of Figures 5.11 and 5.15).
    pub fn series(&self) -> Vec<(f64, Coefficients)> {
        let d = self.definition;
        self.history().iter().map(|r| (r.t, d.pick(r))).collect()
    }
}

/// The Section 5.5.1 problem on a base case (module docs): minimise `−η` subject to
/// `C̄_L ≥ C̄_L,bl` (constraint [`Self::LIFT`]) and `C̄_T ≥ C̄_T,bl` ([`Self::THRUST`]).
///
/// [`Problem::evaluate`] validates the design, runs one simulation and returns
/// `{objective: −η, constraints: [C̄_L, C̄_T]}`; it is a pure function of the design.
/// With [`DerivativeSource::Adjoint`] (the default) the problem also gives the exact
/// derivatives of all three responses from one simulation and one adjoint sweep
/// ([`Problem::evaluate_with_derivatives`], [`MorphingProblem::simulate_with_gradients`]);
/// with [`DerivativeSource::FiniteDifferences`] the optimisation core differences it.
#[derive(Debug)]
pub struct MorphingProblem {
    case: FlappingCase,
    parametrisation: MorphingParametrisation,
    definition: MeansDefinition,
    variables: Vec<Variable>,
    baseline: CycleMeans,
    simulations: AtomicUsize,
    derivatives: DerivativeSource,
}

impl MorphingProblem {
    /// Index of the lift constraint `C̄_L ≥ C̄_L,bl`.
    pub const LIFT: usize = 0;
    /// Index of the thrust constraint `C̄_T ≥ C̄_T,bl`.
    pub const THRUST: usize = 1;

    /// The problem on `case` with the baseline computed as the case's own run without
    /// morphing (one simulation, [`FlappingCase::run`]); means by `definition` (a
    /// [`LoadMethod`] converts, with [`InputPower::Motion`]).
    ///
    /// # Errors
    /// The parametrisation's errors ([`MorphingParametrisation::dimension`]),
    /// [`MorphingError::BaseCaseMorphs`] when `case.twist_deg ≠ 0`, and
    /// [`MorphingError::Simulation`] when the base case is invalid or its run fails.
    pub fn new(
        case: FlappingCase,
        parametrisation: MorphingParametrisation,
        definition: impl Into<MeansDefinition>,
    ) -> Result<Self, MorphingError> {
        let definition = definition.into();
        let variables = Self::check_setup(&case, &parametrisation)?;
        let baseline = CycleMeans::of(&case.run()?, definition);
        let problem = Self::assemble(case, parametrisation, definition, variables, baseline);
        problem.simulations.store(1, Ordering::Relaxed);
        Ok(problem)
    }

    /// The problem with a baseline computed before (e.g. [`Self::baseline`] of a problem on
    /// the same case and definition, to share one baseline between Cases 1–3). No
    /// simulation runs; the case is built once to check it.
    ///
    /// # Errors
    /// As [`Self::new`], and [`MorphingError::BaselineNotFinite`].
    pub fn with_baseline(
        case: FlappingCase,
        parametrisation: MorphingParametrisation,
        definition: impl Into<MeansDefinition>,
        baseline: CycleMeans,
    ) -> Result<Self, MorphingError> {
        let variables = Self::check_setup(&case, &parametrisation)?;
        baseline.check_finite()?;
        case.build()?;
        let definition = definition.into();
        Ok(Self::assemble(
            case,
            parametrisation,
            definition,
            variables,
            baseline,
        ))
    }

    fn check_setup(
        case: &FlappingCase,
        parametrisation: &MorphingParametrisation,
    ) -> Result<Vec<Variable>, MorphingError> {
        let variables = parametrisation.variables()?;
        if case.twist_deg != 0.0 {
            return Err(MorphingError::BaseCaseMorphs {
                twist_deg: case.twist_deg,
            });
        }
        Ok(variables)
    }

    fn assemble(
        case: FlappingCase,
        parametrisation: MorphingParametrisation,
        definition: MeansDefinition,
        variables: Vec<Variable>,
        baseline: CycleMeans,
    ) -> Self {
        Self {
            case,
            parametrisation,
            definition,
            variables,
            baseline,
            simulations: AtomicUsize::new(0),
            derivatives: DerivativeSource::Adjoint,
        }
    }

    /// The problem with its derivatives from `source` (default [`DerivativeSource::Adjoint`]).
    pub fn with_derivatives(mut self, source: DerivativeSource) -> Self {
        self.derivatives = source;
        self
    }

    /// Where the derivatives come from.
    pub fn derivative_source(&self) -> DerivativeSource {
        self.derivatives
    }

    /// The baseline means `(C̄_L,bl, C̄_T,bl, C̄_P,bl, η_bl)`: the case without morphing.
    pub fn baseline(&self) -> CycleMeans {
        self.baseline
    }

    /// The base case.
    pub fn case(&self) -> &FlappingCase {
        &self.case
    }

    /// The parametrisation.
    pub fn parametrisation(&self) -> MorphingParametrisation {
        self.parametrisation
    }

    /// How the means are read (load method, input power).
    pub fn definition(&self) -> MeansDefinition {
        self.definition
    }

    /// The design variables in order (names, units).
    pub fn variables(&self) -> &[Variable] {
        &self.variables
    }

    /// Number of design variables.
    pub fn dimension(&self) -> usize {
        self.variables.len()
    }

    /// Simulations run by this problem so far (the baseline of [`Self::new`] included).
    pub fn simulations(&self) -> usize {
        self.simulations.load(Ordering::Relaxed)
    }

    /// Checks design `x` against the limits (module docs) without simulating.
    ///
    /// # Errors
    /// See [`MorphingParametrisation::validate_design`].
    pub fn validate(&self, x: &[f64]) -> Result<(), MorphingError> {
        self.parametrisation.validate_design(self.case.span(), x)
    }

    /// Checks that every design in `[lower, upper]` passes [`Self::validate`] (e.g. Tables
    /// 5.3, 5.6 given by the study).
    ///
    /// # Errors
    /// See [`MorphingParametrisation::check_bounds`].
    pub fn check_bounds(&self, lower: &[f64], upper: &[f64]) -> Result<(), MorphingError> {
        self.parametrisation
            .check_bounds(self.case.span(), lower, upper)
    }

    /// The validated design's time laws (twist in rad, bending in chords).
    ///
    /// # Errors
    /// See [`Self::validate`].
    pub fn laws(&self, x: &[f64]) -> Result<ModeLaws, MorphingError> {
        self.validate(x)?;
        self.parametrisation.laws(x, self.case.frequency())
    }

    /// Validates design `x`, then runs it: means, laws and the per-step history.
    ///
    /// # Errors
    /// See [`Self::validate`]; [`MorphingError::Simulation`] if the run fails.
    pub fn simulate(&self, x: &[f64]) -> Result<MorphingRun, MorphingError> {
        let laws = self.laws(x)?;
        self.simulations.fetch_add(1, Ordering::Relaxed);
        let result = self.case.run_with_modes(&laws.twist, &laws.bending)?;
        Ok(MorphingRun {
            means: CycleMeans::of(&result, self.definition),
            definition: self.definition,
            laws,
            result,
        })
    }
}

impl Problem for MorphingProblem {
    /// `[C̄_L ≥ C̄_L,bl, C̄_T ≥ C̄_T,bl]`.
    fn limits(&self) -> Vec<Limit> {
        vec![
            Limit::AtLeast(self.baseline.cl),
            Limit::AtLeast(self.baseline.ct),
        ]
    }

    /// The case (wing, lattice, steps, wake, cores), the parametrisation, the means' definition
    /// and the baseline, in Rust's exact float formatting: a checkpoint log of another model is
    /// refused on restart.
    fn fingerprint(&self) -> String {
        let derivatives = match self.derivatives {
            // (finite differences leave the fingerprint of the problem without derivatives)
            DerivativeSource::FiniteDifferences => "",
            DerivativeSource::Adjoint => "; adjoint derivatives",
        };
        format!(
            "uvlm3d morphing: {:?}; {:?}; {:?}; baseline {:?}{derivatives}",
            self.case, self.parametrisation, self.definition, self.baseline
        )
    }

    /// `{objective: −η, constraints: [C̄_L, C̄_T]}` from one simulation.
    fn evaluate(&self, x: &[f64]) -> Result<Responses, EvalError> {
        let m = self.simulate(x)?.means;
        Ok(Responses {
            objective: -m.eta,
            constraints: vec![m.cl, m.ct],
        })
    }

    fn has_derivatives(&self) -> bool {
        self.derivatives == DerivativeSource::Adjoint
    }

    /// The responses of [`Problem::evaluate`] (the same bits) and their exact derivatives
    /// from one simulation and one adjoint sweep.
    fn evaluate_with_derivatives(
        &self,
        x: &[f64],
    ) -> Result<(Responses, optim_core::Derivatives), EvalError> {
        let (run, g) = self.simulate_with_gradients(x)?;
        let n = x.len();
        let mut constraints = Vec::with_capacity(2 * n);
        constraints.extend_from_slice(&g.cl);
        constraints.extend_from_slice(&g.ct);
        Ok((
            Responses {
                objective: -run.means.eta,
                constraints: vec![run.means.cl, run.means.ct],
            },
            optim_core::Derivatives {
                objective: g.eta.iter().map(|v| -v).collect(),
                constraints,
            },
        ))
    }
}
