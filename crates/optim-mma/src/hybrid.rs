//! Hybrid global–local driver: DIRECT on a penalty formulation, then GCMMA from the best point
//! (dissertation, Section 4.2.1 and the procedure described after it; used in Chapters 4–5).
//!
//! 1. **Global stage.** DIRECT ([`optim_direct`]) minimises the penalised objective of
//!    Section 4.2.1, written for constraints `g_i(x) ≤ 0`:
//!
//!    `φ(x) = f(x) + Σ_i α_i (−g_i(x))₋ = f(x) + Σ_i α_i max(0, g_i(x))`,
//!
//!    with `X₋ = −X` for `X < 0`, `0` otherwise, and `α_i = 1000` by default (the value of the
//!    dissertation). (The dissertation's constraint `L̄* ≥ 1` is `g = 1 − L̄* ≤ 0` here, so
//!    `α (L̄* − 1)₋ = α max(0, g)`.) A point whose objective or constraints are NaN/±∞, or at
//!    which the problem returns an error, gets `φ = NaN`, which DIRECT treats as infeasible
//!    (hidden constraint). The stage ends by DIRECT's own stopping rules (iterations,
//!    evaluations, minimum relative change of the best value, box diameter).
//! 2. **Local stage.** GCMMA on the original constrained problem, started from DIRECT's best
//!    point, with its own [`StoppingRules`] (the dissertation's procedure,
//!    [`HybridOptions::local_starts`] = 1, the default).
//!
//!    *Multistart variant* (`local_starts = k > 1`, a standard multistart hybrid, not the
//!    dissertation's): GCMMA from each of the `k` best **distinct** DIRECT points
//!    ([`distinct_starts`]: sample points with the lowest `φ` within a neighbourhood of
//!    [`HybridOptions::start_separation`] of every range, in increasing `φ`); the result is the
//!    local run with the lowest `φ` at its final point (first on ties). The first start is always
//!    DIRECT's best point, so the first local run equals the `k = 1` procedure.
//!
//!    The local run chosen is the one with the lowest merit `φ(x) = f + Σ_i α_i max(0, g_i)` at
//!    its final point (a non-finite `φ` counts as `+∞`; ties go to the lower run index). A
//!    local run that fails (an error of GCMMA or of the problem) ends the whole procedure by
//!    default ([`LocalFailure::Abort`]); with [`LocalFailure::Skip`] it is recorded in
//!    [`HybridResult::runs`] with its error text and the others go on (an error only if every
//!    run fails). [`hybrid_observed`] also reports every local run's GCMMA iterations to a
//!    [`LocalObserver`], told which run it is observing.
//!
//! Every function evaluation of both stages is recorded, in order, in one log
//! ([`HybridResult::log`]): the global stage in DIRECT's (deterministic) evaluation order, then
//! the local stage. Derivative evaluations of the local stage are counted, not logged.

use std::collections::HashMap;
use std::ops::{ControlFlow, Range};
use std::sync::Mutex;

use optim_direct::{Direct, DirectError, DirectOptions, DirectResult};
use thiserror::Error;

use crate::error::{EvalError, MmaError};
use crate::executor::{Executor, OptimResult, StoppingRules};
use crate::problem::{Constraints, CostFunction, Gradient, Jacobian, MmaProblem};
use crate::settings::{Bounds, MmaSettings};
use crate::solver::{Gcmma, IterState};

/// Errors of the hybrid driver.
#[derive(Debug, Error)]
pub enum HybridError {
    /// Bad bounds or penalty input, or a failure of the local stage.
    #[error("local stage (GCMMA): {0}")]
    Local(#[from] MmaError),
    /// Failure of the global stage (bad DIRECT options or rules, no feasible point).
    #[error("global stage (DIRECT): {0}")]
    Global(#[from] DirectError),
    /// A multistart option is out of range.
    #[error("{field} = {value} is out of range: allowed {allowed}")]
    Option {
        /// Option name.
        field: &'static str,
        /// Value given.
        value: f64,
        /// Allowed range.
        allowed: &'static str,
    },
    /// Every local run failed ([`LocalFailure::Skip`]); their error texts, in run order.
    #[error("every local run failed: {}", .errors.join("; "))]
    AllLocalRunsFailed {
        /// Error text of each local run (`"run k: ..."`).
        errors: Vec<String>,
    },
    /// A penalty parameter is out of range.
    #[error("penalty[{index}] = {value} is out of range: allowed finite and >= 0")]
    Penalty {
        /// Constraint index.
        index: usize,
        /// Value given.
        value: f64,
    },
}

/// Options of [`hybrid`].
#[derive(Debug, Clone, PartialEq)]
pub struct HybridOptions {
    /// Penalty parameters `α_i` (one per constraint, or one value for all if of length 1).
    /// Default `[1000]` (Section 4.2.1).
    pub penalty: Vec<f64>,
    /// DIRECT options. Default [`DirectOptions::default`].
    pub direct: DirectOptions,
    /// DIRECT stopping rules. Default: 100 iterations, 2000 evaluations, or a relative change of
    /// the best value below 1e-6 over 10 iterations, whichever comes first.
    pub direct_stopping: optim_direct::StoppingRules,
    /// GCMMA settings. Default [`MmaSettings::default`].
    pub local: MmaSettings,
    /// GCMMA stopping rules. Default [`StoppingRules::default`] (KKT residual ≤ 1e-6).
    pub local_stopping: StoppingRules,
    /// Number of local (GCMMA) runs, from the best distinct DIRECT points ([`distinct_starts`]).
    /// Default 1: from DIRECT's best point only (the dissertation's procedure). Must be ≥ 1.
    pub local_starts: usize,
    /// Neighbourhood radius of [`distinct_starts`], as a fraction of every box range (∞-norm of
    /// the range-scaled difference). Default 0.25. Must be in `[0, 1]`.
    pub start_separation: f64,
    /// What a failed local run does. Default [`LocalFailure::Abort`].
    pub local_failure: LocalFailure,
}

/// What [`hybrid`] does when a local (GCMMA) run returns an error.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LocalFailure {
    /// Return that error at once ([`HybridError::Local`]); the default.
    #[default]
    Abort,
    /// Record the run as failed (its error text in [`LocalRun::outcome`]), go on with the next
    /// start, and choose among the runs that completed; [`HybridError::AllLocalRunsFailed`] if
    /// none did.
    Skip,
}

/// Observer of the local stage of [`hybrid_observed`]: told which local run (index into
/// [`HybridResult::runs`], in the order run) each call is about.
///
/// Any closure `FnMut(usize, &str, &IterState) -> ControlFlow<()>` is one (it implements
/// [`Self::observe`]; `start` and `finish` do nothing).
pub trait LocalObserver {
    /// Called before local run `run` starts from `x0` (clamped into the box).
    fn start(&mut self, run: usize, x0: &[f64]) {
        let _ = (run, x0);
    }
    /// Called after GCMMA's initialisation and after every outer iteration of local run `run`
    /// (as [`crate::Observer::observe`], `solver` being the method's name).
    /// `ControlFlow::Break(())` ends that run with [`crate::Termination::Observer`]; the next
    /// run still starts.
    fn observe(&mut self, run: usize, solver: &str, state: &IterState) -> ControlFlow<()>;
    /// Called when local run `run` has ended, with its result or its error (before the failure
    /// policy is applied).
    fn finish(&mut self, run: usize, outcome: Result<&OptimResult, &MmaError>) {
        let _ = (run, outcome);
    }
}

impl<F: FnMut(usize, &str, &IterState) -> ControlFlow<()>> LocalObserver for F {
    fn observe(&mut self, run: usize, solver: &str, state: &IterState) -> ControlFlow<()> {
        self(run, solver, state)
    }
}

/// One local (GCMMA) run of [`hybrid`].
#[derive(Debug, Clone)]
pub struct LocalRun {
    /// Start point (clamped into the box; [`local_starts`]).
    pub start: Vec<f64>,
    /// The run's result (final `x`, `f`, `g`, termination, KKT residual, iterations, function
    /// and derivative evaluation counts), or the text of its error.
    pub outcome: Result<OptimResult, String>,
    /// This run's records in [`HybridResult::log`] (its function evaluations, failed runs
    /// included).
    pub log: Range<usize>,
}

impl LocalRun {
    /// The result, if the run completed.
    pub fn result(&self) -> Option<&OptimResult> {
        self.outcome.as_ref().ok()
    }

    /// The error text, if the run failed.
    pub fn error(&self) -> Option<&str> {
        self.outcome.as_ref().err().map(String::as_str)
    }

    /// Function evaluations this run made (objective and constraints at one point count as
    /// one; equal to [`OptimResult::n_evaluations`] for a completed run).
    pub fn evaluations(&self) -> usize {
        self.log.len()
    }
}

impl Default for HybridOptions {
    fn default() -> Self {
        Self {
            penalty: vec![1000.0],
            direct: DirectOptions::default(),
            direct_stopping: optim_direct::StoppingRules {
                max_iterations: Some(100),
                max_evaluations: Some(2000),
                min_relative_change: Some(optim_direct::RelativeChange {
                    tolerance: 1e-6,
                    iterations: 10,
                }),
                ..Default::default()
            },
            local: MmaSettings::default(),
            local_stopping: StoppingRules::default(),
            local_starts: 1,
            start_separation: 0.25,
            local_failure: LocalFailure::Abort,
        }
    }
}

/// Which stage made an evaluation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Stage {
    /// DIRECT on the penalised objective.
    Global,
    /// GCMMA on the constrained problem.
    Local,
}

/// One function evaluation.
#[derive(Debug, Clone, PartialEq)]
pub struct EvaluationRecord {
    /// Stage that requested it.
    pub stage: Stage,
    /// Point.
    pub x: Vec<f64>,
    /// Objective `f(x)` (NaN if it failed or was not finite).
    pub objective: f64,
    /// Constraints `g(x)` (empty if they failed).
    pub constraints: Vec<f64>,
    /// Penalised objective `φ(x)` of the global stage (for local evaluations also computed, as a
    /// common measure of progress across stages).
    pub penalized: f64,
}

/// Outcome of [`hybrid`].
#[derive(Debug, Clone)]
pub struct HybridResult {
    /// Final point (from the local stage).
    pub x: Vec<f64>,
    /// Objective at `x`.
    pub f: f64,
    /// Constraints at `x`.
    pub g: Vec<f64>,
    /// Global-stage result (best point and value of `φ`, stopping rule that fired, history).
    pub global: DirectResult,
    /// Local-stage result (KKT residual, termination, history) of the chosen local run
    /// (`runs[chosen]`, the completed run with the lowest merit, module docs).
    pub local: OptimResult,
    /// Index of the chosen run in [`Self::runs`].
    pub chosen: usize,
    /// Every local run, in the order run (one entry unless [`HybridOptions::local_starts`] > 1;
    /// `runs[0]` starts at DIRECT's best point), failed ones included under
    /// [`LocalFailure::Skip`].
    pub runs: Vec<LocalRun>,
    /// Every evaluation of both stages, in order.
    pub log: Vec<EvaluationRecord>,
}

impl HybridResult {
    /// Start points of the local runs, in the order they were run (`starts()[0]` is DIRECT's
    /// best point): [`LocalRun::start`] of every run.
    pub fn starts(&self) -> Vec<&[f64]> {
        self.runs.iter().map(|r| r.start.as_slice()).collect()
    }
}

fn penalized(f: f64, g: &[f64], alpha: &[f64]) -> f64 {
    let mut phi = f;
    for (i, &gi) in g.iter().enumerate() {
        let a = if alpha.len() == 1 { alpha[0] } else { alpha[i] };
        phi += a * gi.max(0.0);
    }
    if phi.is_finite() && g.iter().all(|v| v.is_finite()) {
        phi
    } else {
        f64::NAN
    }
}

/// Merit of a local run's final point: `φ(f, g)` ([`penalized`]), `+∞` when it is not finite.
fn merit(f: f64, g: &[f64], alpha: &[f64]) -> f64 {
    let phi = penalized(f, g, alpha);
    if phi.is_nan() { f64::INFINITY } else { phi }
}

/// The completed run with the lowest [`merit`], the lower index on ties; `None` if none
/// completed.
fn choose(runs: &[LocalRun], alpha: &[f64]) -> Option<usize> {
    runs.iter()
        .enumerate()
        .filter_map(|(k, r)| r.result().map(|o| (k, merit(o.f, &o.g, alpha))))
        .min_by(|a, b| a.1.total_cmp(&b.1).then(a.0.cmp(&b.0)))
        .map(|(k, _)| k)
}

fn key(x: &[f64]) -> Vec<u64> {
    x.iter().map(|v| v.to_bits()).collect()
}

/// `(f, g)` per evaluated point, keyed by the bit patterns of `x`.
type ValueCache = HashMap<Vec<u64>, (f64, Vec<f64>)>;

/// The penalised objective seen by DIRECT; caches `(f, g)` per point for the log.
struct PenaltyCost<'a, P> {
    problem: &'a P,
    alpha: &'a [f64],
    m: usize,
    seen: Mutex<ValueCache>,
}

impl<P: MmaProblem + Sync> optim_direct::CostFunction for PenaltyCost<'_, P> {
    fn cost(&self, x: &[f64]) -> f64 {
        let f = self.problem.cost(x).unwrap_or(f64::NAN);
        let g = match self.problem.constraints(x) {
            Ok(g) if g.len() == self.m => g,
            _ => Vec::new(),
        };
        let phi = if g.len() == self.m {
            penalized(f, &g, self.alpha)
        } else {
            f64::NAN
        };
        if let Ok(mut seen) = self.seen.lock() {
            seen.insert(key(x), (f, g));
        }
        phi
    }
}

/// Logs the local stage's evaluations (objective then constraints at the same point).
struct Logged<'a, P> {
    problem: &'a P,
    alpha: &'a [f64],
    log: Mutex<Vec<EvaluationRecord>>,
}

impl<P: CostFunction> CostFunction for Logged<'_, P> {
    fn cost(&self, x: &[f64]) -> Result<f64, EvalError> {
        let r = self.problem.cost(x);
        if let Ok(mut log) = self.log.lock() {
            log.push(EvaluationRecord {
                stage: Stage::Local,
                x: x.to_vec(),
                objective: *r.as_ref().unwrap_or(&f64::NAN),
                constraints: Vec::new(),
                penalized: f64::NAN,
            });
        }
        r
    }
}

impl<P: Constraints> Constraints for Logged<'_, P> {
    fn n_constraints(&self) -> usize {
        self.problem.n_constraints()
    }
    fn constraints(&self, x: &[f64]) -> Result<Vec<f64>, EvalError> {
        let r = self.problem.constraints(x);
        if let (Ok(g), Ok(mut log)) = (&r, self.log.lock()) {
            match log.last_mut() {
                Some(last) if last.x == x && last.constraints.is_empty() => {
                    last.constraints = g.clone();
                    last.penalized = penalized(last.objective, g, self.alpha);
                }
                _ => log.push(EvaluationRecord {
                    stage: Stage::Local,
                    x: x.to_vec(),
                    objective: f64::NAN,
                    constraints: g.clone(),
                    penalized: f64::NAN,
                }),
            }
        }
        r
    }
}

impl<P: Gradient> Gradient for Logged<'_, P> {
    fn gradient(&self, x: &[f64]) -> Result<Vec<f64>, EvalError> {
        self.problem.gradient(x)
    }
}

impl<P: Jacobian> Jacobian for Logged<'_, P> {
    fn jacobian(&self, x: &[f64]) -> Result<Vec<f64>, EvalError> {
        self.problem.jacobian(x)
    }
}

/// A penalty vector must hold one weight for all `m` constraints or one per constraint.
fn check_penalty_length(alpha: &[f64], m: usize) -> Result<(), HybridError> {
    if alpha.len() == 1 || alpha.len() == m {
        Ok(())
    } else {
        Err(MmaError::WrongLength {
            field: "penalty",
            expected: m,
            found: alpha.len(),
        }
        .into())
    }
}

/// Runs the hybrid DIRECT + GCMMA procedure on `problem` in `bounds` (module docs), without
/// an observer: [`hybrid_observed`] with one that does nothing.
///
/// # Errors
/// As [`hybrid_observed`].
pub fn hybrid<P: MmaProblem + Sync>(
    problem: &P,
    bounds: &Bounds,
    options: &HybridOptions,
) -> Result<HybridResult, HybridError> {
    hybrid_observed(
        problem,
        bounds,
        options,
        &mut |_: usize, _: &str, _: &IterState| ControlFlow::Continue(()),
    )
}

/// Runs the hybrid DIRECT + GCMMA procedure on `problem` in `bounds` (module docs), reporting
/// the local stage to `observer` (start, every GCMMA iteration, end of each local run).
///
/// # Errors
/// [`HybridError::Option`] for `local_starts = 0` or a separation outside `[0, 1]`,
/// [`HybridError::Penalty`] for a negative/non-finite penalty, [`HybridError::Local`] for a
/// penalty of the wrong length or GCMMA's errors ([`LocalFailure::Abort`]),
/// [`HybridError::Global`] for DIRECT's errors (including a run where every point is
/// infeasible), [`HybridError::AllLocalRunsFailed`] when every local run failed under
/// [`LocalFailure::Skip`].
pub fn hybrid_observed<P: MmaProblem + Sync, O: LocalObserver + ?Sized>(
    problem: &P,
    bounds: &Bounds,
    options: &HybridOptions,
    observer: &mut O,
) -> Result<HybridResult, HybridError> {
    let m = problem.n_constraints();
    let alpha = &options.penalty;
    check_penalty_length(alpha, m)?;
    if let Some((index, &value)) = alpha
        .iter()
        .enumerate()
        .find(|&(_, &a)| !(a.is_finite() && a >= 0.0))
    {
        return Err(HybridError::Penalty { index, value });
    }

    if options.local_starts == 0 {
        return Err(HybridError::Option {
            field: "local_starts",
            value: 0.0,
            allowed: ">= 1",
        });
    }
    let r = options.start_separation;
    if !(r.is_finite() && (0.0..=1.0).contains(&r)) {
        return Err(HybridError::Option {
            field: "start_separation",
            value: r,
            allowed: "in [0, 1]",
        });
    }

    let (global, mut log) = global_stage(problem, bounds, options)?;

    // Local stage from the best point(s).
    let starts = local_starts(&log, &global.best_point, bounds, options.local_starts, r);
    let mut runs = Vec::with_capacity(starts.len());
    for (k, x0) in starts.into_iter().enumerate() {
        let logged = Logged {
            problem,
            alpha,
            log: Mutex::new(Vec::new()),
        };
        observer.start(k, &x0);
        let gcmma = Gcmma::with_settings(bounds.clone(), options.local.clone());
        let res = Executor::new(&logged, gcmma, x0.clone())
            .stopping(options.local_stopping)
            .observe(|solver: &str, state: &IterState| observer.observe(k, solver, state))
            .run();
        observer.finish(k, res.as_ref());
        let first = log.len();
        log.extend(logged.log.into_inner().unwrap_or_default());
        let outcome = match (res, options.local_failure) {
            (Ok(r), _) => Ok(r),
            (Err(e), LocalFailure::Abort) => return Err(e.into()),
            (Err(e), LocalFailure::Skip) => Err(e.to_string()),
        };
        runs.push(LocalRun {
            start: x0,
            outcome,
            log: first..log.len(),
        });
    }
    let best = choose(&runs, alpha).and_then(|k| runs[k].result().map(|o| (k, o.clone())));
    let Some((chosen, local)) = best else {
        return Err(HybridError::AllLocalRunsFailed {
            errors: runs
                .iter()
                .enumerate()
                .filter_map(|(k, r)| r.error().map(|e| format!("run {k}: {e}")))
                .collect(),
        });
    };
    Ok(HybridResult {
        x: local.x.clone(),
        f: local.f,
        g: local.g.clone(),
        global,
        local,
        chosen,
        runs,
        log,
    })
}

/// The global stage alone: DIRECT on the penalised objective `φ` with `options.penalty`,
/// `options.direct` and `options.direct_stopping` (module docs, step 1). Returns DIRECT's result
/// and the log of its evaluations (in DIRECT's order). The penalty is not re-validated here
/// ([`hybrid`] does it); a penalty vector of the wrong length is an error.
///
/// # Errors
/// [`HybridError::Local`] for a penalty of the wrong length, [`HybridError::Global`] for
/// DIRECT's errors.
pub fn global_stage<P: MmaProblem + Sync>(
    problem: &P,
    bounds: &Bounds,
    options: &HybridOptions,
) -> Result<(DirectResult, Vec<EvaluationRecord>), HybridError> {
    let m = problem.n_constraints();
    let alpha = &options.penalty;
    check_penalty_length(alpha, m)?;
    let dbounds = optim_direct::Bounds::new(bounds.lower().to_vec(), bounds.upper().to_vec())?;
    let cost = PenaltyCost {
        problem,
        alpha,
        m,
        seen: Mutex::new(HashMap::new()),
    };
    let solver = Direct::new(dbounds, options.direct.clone())?;
    let global = optim_direct::Executor::new(&cost, solver)
        .stopping(options.direct_stopping.clone())
        .run()?;
    let seen = cost.seen.into_inner().unwrap_or_default();
    let log: Vec<EvaluationRecord> = global
        .solver
        .all_evaluations()
        .map(|e| {
            let (objective, constraints) = seen
                .get(&key(&e.point))
                .cloned()
                .unwrap_or((f64::NAN, Vec::new()));
            EvaluationRecord {
                stage: Stage::Global,
                penalized: e.value.unwrap_or(f64::NAN),
                x: e.point,
                objective,
                constraints,
            }
        })
        .collect();
    Ok((global, log))
}

/// The start points of the local stage: [`distinct_starts`] of the global stage's `log`, or
/// the global stage's `best_point` alone when the log has no finite value, each clamped into
/// `bounds` (inside the box by construction; the clamp guards against round-off in the
/// unit-cube mapping). Never empty.
pub fn local_starts(
    log: &[EvaluationRecord],
    best_point: &[f64],
    bounds: &Bounds,
    k: usize,
    separation: f64,
) -> Vec<Vec<f64>> {
    let mut starts = distinct_starts(log, bounds, k, separation);
    if starts.is_empty() {
        starts.push(best_point.to_vec());
    }
    for s in &mut starts {
        for (v, (&lo, &up)) in s.iter_mut().zip(bounds.lower().iter().zip(bounds.upper())) {
            *v = v.clamp(lo, up);
        }
    }
    starts
}

/// Up to `k` distinct start points for the local stage from the global stage's evaluations
/// (`log` records of [`Stage::Global`] with a finite `φ`; others are ignored).
///
/// A point is a candidate when no other evaluated point within `separation` of it has a lower
/// `φ` (a local minimum of the sample, Törn & Viitanen's topographical criterion with a
/// radius instead of a neighbour count); the distance is the ∞-norm of the difference scaled by
/// each box range, `max_i |x_i − y_i| / (u_i − l_i)`. Candidates are taken in increasing `φ`
/// (DIRECT's order on ties), skipping any within `separation` of one already taken. The first
/// point returned is therefore the best point of the sample. Returns fewer than `k` points when
/// the sample has fewer distinct local minima, none when no evaluation is finite.
pub fn distinct_starts(
    log: &[EvaluationRecord],
    bounds: &Bounds,
    k: usize,
    separation: f64,
) -> Vec<Vec<f64>> {
    let range: Vec<f64> = bounds
        .lower()
        .iter()
        .zip(bounds.upper())
        .map(|(&l, &u)| u - l)
        .collect();
    let dist = |a: &[f64], b: &[f64]| {
        a.iter()
            .zip(b)
            .zip(&range)
            .map(|((&x, &y), &r)| (x - y).abs() / r)
            .fold(0.0, f64::max)
    };
    let pts: Vec<&EvaluationRecord> = log
        .iter()
        .filter(|e| e.stage == Stage::Global && e.penalized.is_finite())
        .collect();
    let mut order: Vec<usize> = (0..pts.len()).collect();
    order.sort_by(|&a, &b| pts[a].penalized.total_cmp(&pts[b].penalized));
    let mut chosen: Vec<Vec<f64>> = Vec::new();
    for &i in &order {
        if chosen.len() >= k {
            break;
        }
        let p = pts[i];
        let local_min = pts
            .iter()
            .all(|q| q.penalized >= p.penalized || dist(&q.x, &p.x) > separation);
        let far = chosen.iter().all(|c| dist(c, &p.x) > separation);
        if local_min && far {
            chosen.push(p.x.clone());
        }
    }
    chosen
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::executor::Termination;

    fn done(f: f64, g: Vec<f64>) -> LocalRun {
        LocalRun {
            start: vec![0.0],
            outcome: Ok(OptimResult {
                solver: "GCMMA",
                x: vec![0.0],
                f,
                g,
                max_violation: 0.0,
                kkt: None,
                multipliers: None,
                iterations: 1,
                n_evaluations: 1,
                n_gradient_evaluations: 1,
                termination: Termination::KktTolerance,
                history: Vec::new(),
            }),
            log: 0..1,
        }
    }

    fn failed() -> LocalRun {
        LocalRun {
            start: vec![0.0],
            outcome: Err("evaluation of the gradient failed: test".into()),
            log: 0..0,
        }
    }

    #[test]
    fn the_chosen_run_has_the_lowest_merit() {
        let alpha = [1000.0];
        // Merits φ = f + 1000 max(0, g) (Section 4.2.1), by hand: 1 + 1000·0.1 = 101 (lowest f
        // but infeasible), 50 (feasible), failed (skipped), NaN → +∞, 50 again (a tie: the
        // lower index wins), 60 + 1000·0 = 60.
        let runs = vec![
            done(1.0, vec![0.1]),
            done(50.0, vec![-1.0]),
            failed(),
            done(f64::NAN, vec![-1.0]),
            done(50.0, vec![-2.0]),
            done(60.0, vec![0.0]),
        ];
        assert_eq!(merit(1.0, &[0.1], &alpha), 101.0);
        assert_eq!(merit(f64::NAN, &[-1.0], &alpha), f64::INFINITY);
        assert_eq!(merit(1.0, &[f64::NAN], &alpha), f64::INFINITY);
        assert_eq!(choose(&runs, &alpha), Some(1));
        // Without the penalty the infeasible run is the best.
        assert_eq!(choose(&runs, &[0.0]), Some(0));
        // A non-finite merit is still a completed run, chosen only if nothing else completed.
        assert_eq!(
            choose(&[failed(), done(f64::NAN, vec![0.0])], &alpha),
            Some(1)
        );
        assert_eq!(choose(&[failed(), failed()], &alpha), None);
        assert_eq!(
            runs[2].error(),
            Some("evaluation of the gradient failed: test")
        );
        assert_eq!(runs[1].evaluations(), 1);
    }
}
