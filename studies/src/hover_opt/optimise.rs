//! The optimisations of Section 4.2.1: hybrid DIRECT → GCMMA and GCMMA alone.

use std::ops::ControlFlow;

use optim_mma::hybrid::{HybridError, HybridOptions, LocalFailure, LocalObserver, hybrid_observed};
use optim_mma::optim_direct;
use optim_mma::{
    Bounds, Executor, Gcmma, IterState, MmaError, MmaSettings, OptimResult, StoppingRules,
};

use super::config::{DesignBounds, OptimSettings};
use super::objective::{HoverModel, HoverProblem};
use crate::plumbing::StudyError;

/// One optimisation run's outcome.
#[derive(Debug, Clone)]
pub struct RunOutcome {
    /// Label (`hybrid`, `gcmma start k`).
    pub label: String,
    /// Final design.
    pub x: Vec<f64>,
    /// `P̄` at `x` (mW).
    pub power_mw: f64,
    /// `L̄*` at `x`.
    pub lstar: f64,
    /// Simulations of the global (DIRECT) stage (0 for GCMMA alone).
    pub evals_direct: usize,
    /// Simulations of the GCMMA stage, finite-difference points included.
    pub evals_gcmma: usize,
    /// Progress: `(simulations so far, P̄ [mW], L̄*)` after each GCMMA outer iteration (for
    /// the hybrid, after the DIRECT stage first).
    pub progress: Vec<(usize, f64, f64)>,
    /// Termination message.
    pub termination: String,
}

impl RunOutcome {
    /// Total simulations.
    pub fn evals(&self) -> usize {
        self.evals_direct + self.evals_gcmma
    }

    /// Simulations needed until a point with `P̄ ≤ power` and `L̄* ≥ lstar_min` was reached, if
    /// ever (progress after each GCMMA iteration).
    pub fn evals_to_reach(&self, power: f64, lstar_min: f64) -> Option<usize> {
        self.progress
            .iter()
            .find(|p| p.1 <= power && p.2 >= lstar_min)
            .map(|p| p.0)
    }
}

/// The optimisers work in unit-cube coordinates ([`HoverProblem::scaled`]).
fn mma_bounds(b: &DesignBounds) -> Result<Bounds, StudyError> {
    Bounds::uniform(b.lower.len(), 0.0, 1.0).map_err(StudyError::model)
}

fn problem(model: &HoverModel, cycles: usize, b: &DesignBounds, s: &OptimSettings) -> HoverProblem {
    HoverProblem::new(model.clone(), Some(cycles))
        .scaled(&b.lower, &b.upper)
        .with_fd_step(s.fd_relative_step)
}

fn gcmma_stopping(s: &OptimSettings) -> StoppingRules {
    StoppingRules {
        max_iterations: s.gcmma_max_iterations,
        kkt_tolerance: Some(s.gcmma_kkt_tolerance),
        x_tolerance: Some(1e-7),
        f_tolerance: None,
        max_evaluations: None,
    }
}

/// GCMMA settings of both arms: optim-mma's defaults with the study's conservativeness tolerance.
fn gcmma_settings(s: &OptimSettings) -> MmaSettings {
    MmaSettings {
        conservative_tolerance: s.gcmma_conservative_tolerance,
        ..MmaSettings::default()
    }
}

/// Outcome of the hybrid: the chosen local run and every local run.
#[derive(Debug, Clone)]
pub struct HybridOutcome {
    /// The hybrid's result: the local run with the lowest penalised power
    /// `P̄ + α (L̄* − 1)₋` at its final point; `progress` runs over DIRECT and every local run
    /// in order (cumulative simulations), `evals_gcmma` counts all local runs.
    pub best: RunOutcome,
    /// Every local run (`hybrid start k`, `k = 0` from DIRECT's best point = the
    /// dissertation's single-start hybrid), in the order run; `progress` in cumulative
    /// simulations (DIRECT and the previous local runs included), `evals_gcmma` this run's own.
    pub runs: Vec<RunOutcome>,
    /// DIRECT's best point: design, `P̄` (mW), `L̄*`.
    pub direct_best: (Vec<f64>, f64, f64),
}

/// Per local run of the hybrid: simulations at its start and end, progress after each GCMMA
/// iteration, and the failure text (with the last simulation failure at the time).
#[derive(Debug, Default)]
struct RunRecord {
    before: usize,
    after: usize,
    progress: Vec<(usize, f64, f64)>,
    failure: Option<String>,
}

/// The hybrid's local-stage observer: counts simulations of [`HoverProblem`] per local run.
struct LocalProgress<'a> {
    hp: &'a HoverProblem,
    runs: Vec<RunRecord>,
}

impl LocalProgress<'_> {
    fn run(&mut self, k: usize) -> &mut RunRecord {
        if self.runs.len() <= k {
            self.runs.resize_with(k + 1, RunRecord::default);
        }
        &mut self.runs[k]
    }
}

impl LocalObserver for LocalProgress<'_> {
    fn start(&mut self, run: usize, _x0: &[f64]) {
        let n = self.hp.simulations();
        self.run(run).before = n;
    }
    fn observe(&mut self, run: usize, _solver: &str, st: &IterState) -> ControlFlow<()> {
        let p = progress_point(self.hp, st);
        self.run(run).progress.push(p);
        ControlFlow::Continue(())
    }
    fn finish(&mut self, run: usize, outcome: Result<&OptimResult, &MmaError>) {
        let n = self.hp.simulations();
        let failure = outcome.err().map(|e| failure_text(self.hp, e));
        let r = self.run(run);
        r.after = n;
        r.failure = failure;
    }
}

/// One point of an optimiser's progress (Figure 4.7), the same for both arms: simulations so
/// far, `P̄` (mW) and `L̄* = 1 − g` at the iterate.
fn progress_point(hp: &HoverProblem, st: &IterState) -> (usize, f64, f64) {
    let l = 1.0 - st.g.first().copied().unwrap_or(f64::NAN);
    (hp.simulations(), st.f, l)
}

/// An optimiser error with the problem's last simulation failure.
fn failure_text(hp: &HoverProblem, e: &dyn std::fmt::Display) -> String {
    format!(
        "{e} (last simulation failure: {})",
        hp.last_error().unwrap_or_else(|| "none".into())
    )
}

/// Hybrid DIRECT (penalty `P̄ + α(L̄* − 1)₋`) → GCMMA (lift as a constraint, parallel
/// forward-difference gradients of [`HoverProblem`], with the backward point when a stencil
/// simulation fails) on `model` over `bounds`; `cycles` fixed per evaluation. GCMMA runs from
/// the `s.hybrid_local_starts` best distinct DIRECT points
/// ([`optim_mma::hybrid::distinct_starts`], radius `s.hybrid_start_separation`), the first
/// being DIRECT's best point. [`optim_mma::hybrid::hybrid_observed`] runs both stages, with an
/// observer recording each local run's progress and the [`LocalFailure::Skip`] policy; the
/// best run is the one `hybrid` chooses (lowest merit `P̄ + α (1 − L̄*)₊`, non-finite = ∞,
/// ties by index). One [`HoverProblem`] (one simulation cache) serves every stage, so
/// simulation counts are exact: distinct simulations, finite-difference points included.
///
/// # Errors
/// Optimiser failures of the global stage ([`StudyError::Model`]); a failed local run is
/// reported in the best run's `termination` and skipped when choosing the best, unless all
/// fail.
pub fn run_hybrid(
    model: &HoverModel,
    cycles: usize,
    bounds: &DesignBounds,
    s: &OptimSettings,
) -> Result<HybridOutcome, StudyError> {
    let mb = mma_bounds(bounds)?;
    let hp = problem(model, cycles, bounds, s);
    let opts = HybridOptions {
        penalty: vec![s.penalty],
        direct_stopping: optim_direct::StoppingRules {
            max_iterations: Some(s.direct_max_iterations),
            max_evaluations: Some(s.direct_max_evaluations),
            ..Default::default()
        },
        local: gcmma_settings(s),
        local_stopping: gcmma_stopping(s),
        local_starts: s.hybrid_local_starts,
        start_separation: s.hybrid_start_separation,
        local_failure: LocalFailure::Skip,
        ..HybridOptions::default()
    };
    let mut obs = LocalProgress {
        hp: &hp,
        runs: Vec::new(),
    };
    let res = hybrid_observed(&hp, &mb, &opts, &mut obs);
    let records = obs.runs;
    let failed: Vec<String> = records
        .iter()
        .enumerate()
        .filter_map(|(k, r)| r.failure.as_ref().map(|f| format!("hybrid start {k}: {f}")))
        .collect();
    let hr = match res {
        Ok(hr) => hr,
        Err(HybridError::AllLocalRunsFailed { .. }) => {
            return Err(StudyError::Model(format!(
                "every local run of the hybrid failed: {}",
                failed.join("; ")
            )));
        }
        Err(e) => return Err(StudyError::Model(failure_text(&hp, &e))),
    };
    // Simulations of DIRECT: all made before the first local run started.
    let evals_direct = records.first().map_or(hp.simulations(), |r| r.before);
    let (p0, l0) = hp.values(&hr.global.best_point);
    let direct_best = (hp.to_design(&hr.global.best_point), p0, l0);
    let mut runs = Vec::with_capacity(hr.runs.len());
    let mut chosen = None;
    for (k, (run, rec)) in hr.runs.iter().zip(records).enumerate() {
        let Some(res) = run.result() else { continue };
        if k == hr.chosen {
            chosen = Some(runs.len());
        }
        let (power_mw, lstar) = hp.values(&res.x);
        runs.push(RunOutcome {
            label: format!("hybrid start {k}"),
            x: hp.to_design(&res.x),
            power_mw,
            lstar,
            evals_direct,
            evals_gcmma: rec.after - rec.before,
            progress: rec.progress,
            termination: format!(
                "{:?} after DIRECT {:?}",
                res.termination, hr.global.stop_reason
            ),
        });
    }
    let Some(c) = chosen.and_then(|i| runs.get(i)) else {
        return Err(StudyError::Model(format!(
            "the hybrid chose local run {}, which has no result",
            hr.chosen
        )));
    };
    let mut progress = vec![(evals_direct, p0, l0)];
    for r in &runs {
        progress.extend(r.progress.iter().copied());
    }
    let mut termination = format!(
        "best of {} local runs: start {}, {}",
        runs.len(),
        hr.chosen,
        c.termination
    );
    if !failed.is_empty() {
        termination.push_str(&format!("; failed: {}", failed.join("; ")));
    }
    let best = RunOutcome {
        label: "hybrid".into(),
        x: c.x.clone(),
        power_mw: c.power_mw,
        lstar: c.lstar,
        evals_direct,
        evals_gcmma: hp.simulations() - evals_direct,
        progress,
        termination,
    };
    Ok(HybridOutcome {
        best,
        runs,
        direct_best,
    })
}

/// GCMMA alone from `x0`.
///
/// # Errors
/// Optimiser failures ([`StudyError::Model`]).
pub fn run_gcmma(
    model: &HoverModel,
    cycles: usize,
    bounds: &DesignBounds,
    s: &OptimSettings,
    x0: &[f64],
    label: &str,
) -> Result<RunOutcome, StudyError> {
    let mb = mma_bounds(bounds)?;
    let hp = problem(model, cycles, bounds, s);
    let mut progress = Vec::new();
    let res = Executor::new(
        &hp,
        Gcmma::with_settings(mb, gcmma_settings(s)),
        hp.to_unit(x0),
    )
    .stopping(gcmma_stopping(s))
    .observe(|_: &str, st: &IterState| {
        progress.push(progress_point(&hp, st));
        ControlFlow::Continue(())
    })
    .run()
    .map_err(|e| StudyError::Model(failure_text(&hp, &e)))?;
    let (power_mw, lstar) = hp.values(&res.x);
    Ok(RunOutcome {
        label: label.into(),
        x: hp.to_design(&res.x),
        power_mw,
        lstar,
        evals_direct: 0,
        evals_gcmma: hp.simulations(),
        progress,
        termination: format!("{:?}", res.termination),
    })
}
