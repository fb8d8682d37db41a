//! # optim-core
//!
//! The optimisation core shared by aerorom's solvers (`optim-direct`: DIRECT; `optim-mma`: MMA
//! and GCMMA; `optim-sqp`: SQP): one problem description, one executor, one result type, in
//! the style of argmin and NLopt. A user switches solver by changing one line.
//!
//! ## The problem
//! minimise `f(x)` subject to `g_i(x) ≤ 0` (`i = 1..m`) and `lower ≤ x ≤ upper`.
//!
//! A [`Problem`] returns the objective and every constraint response **together**, from one
//! evaluation (one simulation), as [`Responses`]; each constraint response `c_i` has a
//! [`Limit`] (`c_i ≤ b` or `c_i ≥ b`) that maps it to the standard form `g_i ≤ 0`. Derivatives
//! are optional: exact ones from [`Problem::evaluate_with_derivatives`] (an adjoint), or finite
//! differences formed by the core ([`FiniteDiff`]) with one evaluation per stencil point for the
//! objective and all constraints. An evaluation that returns `Err`, NaN or ±∞ is a failure:
//! counted, logged, never a best point ([`Failure`]).
//!
//! ## The run
//! - [`Bounds`]: validated box, with the map to the unit cube; [`UnitScaled`] poses a problem
//!   on `[0, 1]ⁿ`.
//! - [`Evaluator`]: every evaluation goes through it — cache by the bit pattern of `x` (a point
//!   is never evaluated twice), batches of new points handed to a [`backend::Backend`] (rayon by
//!   default; results bit-identical for any thread count or back end), finite differences, the penalty of a hybrid's global stage, counters, the log.
//! - [`Solver`]: a state machine (`init`, `step`, `best`) that reports a [`Report`] after
//!   initialisation and after every iteration.
//! - [`Executor`]: stopping rules ([`StoppingRules`], one [`Termination`]), observers
//!   ([`Observer`], one signature), finite-difference settings, checkpoint/restart by replay of
//!   the evaluation log ([`checkpoint`]); returns an [`OptimResult`] with the full history and
//!   log.
//! - [`Penalised`] / [`Penalty`]: the exterior penalty of Sections 4.2.1 and 5.5.1 and the
//!   "fixed value when infeasible" alternative, so that DIRECT runs constrained problems.
//! - [`Hybrid`]: any global solver on the penalised problem, then any local solver from its
//!   best distinct points, as one solver.
//!
//! ## Conventions
//! Vectors are `&[f64]`; Jacobians are row-major `m × n` (`jac[i·n + j] = ∂g_i/∂x_j`). Points
//! and values are in the user's units; only DIRECT's box sizes are unit-cube quantities.

pub mod backend;
mod bounds;
pub mod checkpoint;
mod error;
mod evaluator;
mod executor;
mod fd;
mod hybrid;
mod observer;
mod penalty;
mod point_index;
mod problem;
mod report;
mod result;
pub mod roots;
mod scaled;
mod solver;
mod stopping;

pub use bounds::Bounds;
pub use error::{EvalError, Failure, OptimError, Quantity};
pub use evaluator::{Evaluation, EvaluationRecord, Evaluator, Gradients, Outcome};
pub use executor::Executor;
pub use fd::{FiniteDiff, Scheme, Step};
pub use hybrid::{
    GlobalStage, Hybrid, HybridOptions, LocalFailure, LocalRun, distinct_starts, local_starts,
};
pub use observer::Observer;
pub use penalty::{Penalised, Penalty};
pub use problem::{Derivatives, Limit, Objective, Problem, Responses};
pub use report::{Iterate, Report, Stage, relative_change, scaled_change};
pub use result::{HistoryEntry, OptimResult};
pub use scaled::UnitScaled;
pub use solver::{Capabilities, Solver};
pub use stopping::{RelativeChange, RuleTracker, StoppingRules, Target, Termination};
