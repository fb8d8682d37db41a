//! The study: baselines, every case with DIRECT and GCMMA, free-wake re-simulation of the
//! optima, robustness, then the summary, tables and figures.

use uvlm3d::morphing::{
    CycleMeans, DerivativeSource, InputPower, MeansDefinition, MorphingProblem, MorphingRun,
};
use uvlm3d::{Camber, FlappingCase, LoadMethod, TABLE_5_2_NACA00XX, TABLE_5_2_NACA83XX, WakeModel};

use super::config::{CaseSpec, MorphingOptConfig};
use super::figures;
use super::optimise::{
    CaseProblem, RunOutcome, feasible, gcmma_starts, run_direct, run_gcmma, run_sqp,
};
use super::robust::{RobustOutcome, evaluate_samples, perturbed_designs};
use super::vtk;
use crate::prelude::*;

/// Feasibility tolerance of a re-simulated optimum (relative to the baseline values).
pub const FEASIBILITY_TOLERANCE: f64 = 1e-3;

/// The study.
pub struct MorphingOptStudy;

/// `DIR/checkpoints/<fingerprint>/`: the logs of one configuration. The core refuses a log of
/// another solver or other bounds, but not one of another lattice or wake (same points,
/// other values), so the folder is keyed by a 64-bit FNV-1a hash of the whole configuration:
/// a rerun of the same configuration resumes, any other starts afresh.
fn checkpoint_dir(
    cfg: &MorphingOptConfig,
    ctx: &RunContext,
) -> Result<std::path::PathBuf, StudyError> {
    let text = toml::to_string(cfg).map_err(|e| StudyError::Model(e.to_string()))?;
    let hash = text.bytes().fold(0xcbf2_9ce4_8422_2325_u64, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    });
    Ok(ctx
        .out_dir()
        .join("checkpoints")
        .join(format!("{hash:016x}")))
}

/// Printed η of Table 5.8 (Case 1–3) and Table 5.5 (trig-8), per solver
/// `[VTDIRECT, GCMMA, FMINCON]` (`None` where not printed).
fn printed_eta(case: &str) -> [Option<f64>; 3] {
    match case {
        "case1" => [Some(0.2159), Some(0.2174), Some(0.2174)],
        "trig8_naca83" => [Some(0.353), None, None],
        "trig8_naca00" => [Some(0.890), None, None],
        "case2" => [Some(0.282), Some(0.315), Some(0.315)],
        "case3" => [Some(0.42), Some(0.477), Some(0.477)],
        _ => [None; 3],
    }
}

/// Printed `[C̄_L, C̄_T, C̄_P]` of VTDIRECT's optimum (Tables 5.4, 5.5, 5.7).
fn printed_direct_means(case: &str) -> Option<[f64; 3]> {
    match case {
        "case1" => Some([0.695, 0.0345, 0.1601]),
        "trig8_naca83" => Some([0.695, 0.0609, 0.172]),
        "trig8_naca00" => Some([0.29, 0.0632, 0.0727]),
        "case2" => Some([0.695, 0.0515, 0.1826]),
        "case3" => Some([0.695, 0.0818, 0.1943]),
        _ => None,
    }
}

fn source(case: &str) -> &'static str {
    match case {
        "case1" => "Tables 5.4, 5.8",
        "trig8_naca83" | "trig8_naca00" => "Table 5.5",
        _ => "Tables 5.7, 5.8",
    }
}

fn definition(cfg: &MorphingOptConfig) -> MeansDefinition {
    MeansDefinition {
        loads: if cfg.wing.load_method == "kp" {
            LoadMethod::KatzPlotkin
        } else {
            LoadMethod::KuttaJoukowski
        },
        power: if cfg.wing.power == "motion" {
            InputPower::Motion
        } else {
            InputPower::ForwardFlight
        },
    }
}

/// The Table 5.1 case of the configuration with the given camber and wake.
fn base_case(
    cfg: &MorphingOptConfig,
    cambered: bool,
    wake: WakeModel,
) -> Result<FlappingCase, StudyError> {
    let w = &cfg.wing;
    Ok(FlappingCase {
        aspect_ratio: w.aspect_ratio,
        camber: if cambered {
            Camber::naca4(8, 3).map_err(StudyError::model)?
        } else {
            Camber::Flat
        },
        chordwise: w.chordwise,
        spanwise: w.spanwise,
        steps_per_cycle: w.steps_per_cycle,
        cycles: w.cycles,
        alpha_deg: w.alpha_deg,
        flap_deg: w.flap_deg,
        k: w.k,
        wake,
        ..FlappingCase::table_5_1()
    })
}

/// Baseline means of one camber: with the optimisation wake and the free wake.
struct Baseline {
    opt: CycleMeans,
    /// `None` when `output.free_wake_check` is off.
    free: Option<CycleMeans>,
}

fn optimisation_wake(cfg: &MorphingOptConfig) -> WakeModel {
    if cfg.wing.optimisation_wake == "free" {
        WakeModel::Free
    } else {
        WakeModel::Prescribed
    }
}

fn baseline(cfg: &MorphingOptConfig, cambered: bool) -> Result<Baseline, StudyError> {
    let def = definition(cfg);
    let run = |wake| -> Result<CycleMeans, StudyError> {
        let r = base_case(cfg, cambered, wake)?
            .run()
            .map_err(StudyError::model)?;
        Ok(CycleMeans::of(&r, def))
    };
    let opt = run(optimisation_wake(cfg))?;
    let free = if !cfg.output.free_wake_check {
        None
    } else if optimisation_wake(cfg) == WakeModel::Free {
        Some(opt)
    } else {
        Some(run(WakeModel::Free)?)
    };
    Ok(Baseline { opt, free })
}

/// Everything one case produced.
struct CaseOutcome {
    spec: CaseSpec,
    problem: CaseProblem,
    free: Option<MorphingProblem>,
    direct: (RunOutcome, MorphingRun),
    gcmma_runs: Vec<(RunOutcome, MorphingRun)>,
    /// Index of the reported GCMMA run (best feasible η, else start 0).
    gcmma_best: usize,
    /// SQP from the no-morphing point and from DIRECT's optimum (failed runs left out).
    sqp_runs: Vec<(RunOutcome, MorphingRun)>,
    /// Index of the reported SQP run (best feasible η, else the first).
    sqp_best: usize,
}

impl CaseOutcome {
    fn gcmma(&self) -> &(RunOutcome, MorphingRun) {
        &self.gcmma_runs[self.gcmma_best]
    }

    fn sqp(&self) -> Option<&(RunOutcome, MorphingRun)> {
        self.sqp_runs.get(self.sqp_best)
    }

    /// The reported optimum of each solver that has one: `(printed column, run)`.
    fn reported(&self) -> Vec<(usize, &(RunOutcome, MorphingRun))> {
        let mut v = vec![(0, &self.direct), (1, self.gcmma())];
        v.extend(self.sqp().map(|r| (2, r)));
        v
    }
}

/// How GCMMA and SQP get their derivatives (`wing.derivatives`).
fn derivative_source(cfg: &MorphingOptConfig) -> DerivativeSource {
    if cfg.wing.derivatives == "adjoint" {
        DerivativeSource::Adjoint
    } else {
        DerivativeSource::FiniteDifferences
    }
}

fn run_case(
    cfg: &MorphingOptConfig,
    spec: CaseSpec,
    bl: &Baseline,
    ctx: &mut RunContext,
) -> Result<CaseOutcome, StudyError> {
    let def = definition(cfg);
    let (lower, upper) = cfg.box_of(&spec.parametrisation)?;
    let problem = MorphingProblem::with_baseline(
        base_case(cfg, spec.cambered, optimisation_wake(cfg))?,
        spec.parametrisation,
        def,
        bl.opt,
    )
    .map_err(StudyError::model)?
    .with_derivatives(derivative_source(cfg));
    let free = bl
        .free
        .map(|b| {
            MorphingProblem::with_baseline(
                base_case(cfg, spec.cambered, WakeModel::Free)?,
                spec.parametrisation,
                def,
                b,
            )
            .map_err(StudyError::model)
        })
        .transpose()?;
    if let Err(e) = problem.check_bounds(&lower, &upper) {
        ctx.note(format!(
            "{}: the printed box contains designs outside the physical limits ({e}); they are failed evaluations, never an optimum",
            spec.name
        ));
    }
    let cp = CaseProblem::new(spec, problem, lower, upper)?;
    let dir = checkpoint_dir(cfg, ctx)?;
    eprintln!("{}: {} variables", spec.name, cp.problem().dimension());
    let direct = run_direct(&cp, &cfg.direct, &dir)?;
    let mut gcmma_runs = Vec::new();
    for (k, start) in gcmma_starts(&cp, cfg.gcmma.extra_starts, cfg.gcmma.start_seed)?
        .into_iter()
        .enumerate()
    {
        // A failed start (e.g. GCMMA giving up after 30 rejected trial points) is noted and
        // skipped, so that one bad start does not end an hour-long study.
        match run_gcmma(&cp, &cfg.gcmma, start, k, &dir) {
            Ok(r) => gcmma_runs.push(r),
            Err(e) => ctx.note(format!("{} GCMMA start {k} failed: {e}", spec.name)),
        }
    }
    if gcmma_runs.is_empty() {
        return Err(StudyError::Model(format!(
            "{}: every GCMMA start failed",
            spec.name
        )));
    }
    let mut sqp_runs = Vec::new();
    let sqp_starts = [
        ("sqp_from_baseline", cp.baseline_unit()),
        ("sqp_from_direct", cp.unit.to_unit(&direct.0.x)),
    ];
    for (name, start) in sqp_starts {
        match run_sqp(&cp, &cfg.sqp, start, name, &dir) {
            Ok(r) => sqp_runs.push(r),
            Err(e) => ctx.note(format!("{} {name} failed: {e}", spec.name)),
        }
    }
    let bl_opt = cp.problem().baseline();
    let gcmma_best = best_feasible(&gcmma_runs, &bl_opt);
    let sqp_best = best_feasible(&sqp_runs, &bl_opt);
    Ok(CaseOutcome {
        spec,
        problem: cp,
        free,
        direct,
        gcmma_runs,
        gcmma_best,
        sqp_runs,
        sqp_best,
    })
}

/// Index of the run with the highest η among the feasible ones (re-simulated, 1e-3 relative),
/// else of the run with the smallest relative constraint violation.
fn best_feasible(runs: &[(RunOutcome, MorphingRun)], bl: &CycleMeans) -> usize {
    let violation = |m: &CycleMeans| {
        ((bl.cl - m.cl) / bl.cl.abs())
            .max((bl.ct - m.ct) / bl.ct.abs())
            .max(0.0)
    };
    runs.iter()
        .enumerate()
        .filter(|(_, (r, _))| feasible(&r.means, bl, FEASIBILITY_TOLERANCE))
        .max_by(|a, b| a.1.0.means.eta.total_cmp(&b.1.0.means.eta))
        .or_else(|| {
            runs.iter()
                .enumerate()
                .min_by(|a, b| violation(&a.1.0.means).total_cmp(&violation(&b.1.0.means)))
        })
        .map_or(0, |(k, _)| k)
}

fn record_baselines(
    ctx: &mut RunContext,
    b83: Option<&Baseline>,
    b00: Option<&Baseline>,
) -> Result<(), StudyError> {
    for (name, b, refs) in [
        ("83", b83, TABLE_5_2_NACA83XX),
        ("00", b00, TABLE_5_2_NACA00XX),
    ] {
        let Some(b) = b else { continue };
        let src = "Table 5.2 (this model's no-morphing run, optimisation wake)";
        ctx.record(
            &format!("baseline{name}_cl"),
            b.opt.cl,
            Some(refs[0]),
            "-",
            src,
        )?;
        ctx.record(
            &format!("baseline{name}_ct"),
            b.opt.ct,
            Some(refs[1]),
            "-",
            src,
        )?;
        ctx.record(
            &format!("baseline{name}_cp"),
            b.opt.cp,
            Some(refs[2]),
            "-",
            src,
        )?;
        ctx.record(
            &format!("baseline{name}_eta"),
            b.opt.eta,
            Some(refs[3]),
            "-",
            src,
        )?;
        if let Some(f) = b.free {
            let src = "Table 5.2 (free wake)";
            ctx.record(
                &format!("baseline{name}_free_wake_cl"),
                f.cl,
                Some(refs[0]),
                "-",
                src,
            )?;
            ctx.record(
                &format!("baseline{name}_free_wake_ct"),
                f.ct,
                Some(refs[1]),
                "-",
                src,
            )?;
            ctx.record(
                &format!("baseline{name}_free_wake_eta"),
                f.eta,
                Some(refs[3]),
                "-",
                src,
            )?;
        }
    }
    Ok(())
}

/// Keys of one (case, solver) optimum; returns its row of the Table 5.8-style CSV.
fn record_optimum(
    ctx: &mut RunContext,
    c: &CaseOutcome,
    solver_index: usize,
    run: &RunOutcome,
    case_index: usize,
) -> Result<Vec<f64>, StudyError> {
    let name = c.spec.name;
    let key = |q: &str| format!("{name}_{}_{q}", run.solver);
    let bl = c.problem.problem().baseline();
    let eta_ref = printed_eta(name)[solver_index];
    let bl_ref = if c.spec.cambered {
        TABLE_5_2_NACA83XX[3]
    } else {
        TABLE_5_2_NACA00XX[3]
    };
    let means_ref = if solver_index == 0 {
        printed_direct_means(name)
    } else {
        None
    };
    let src = source(name);
    let m = run.means;
    ctx.record(&key("eta"), m.eta, eta_ref, "-", src)?;
    ctx.record(&key("cl"), m.cl, means_ref.map(|r| r[0]), "-", src)?;
    ctx.record(&key("ct"), m.ct, means_ref.map(|r| r[1]), "-", src)?;
    ctx.record(&key("cp"), m.cp, means_ref.map(|r| r[2]), "-", src)?;
    ctx.record(
        &key("simulations"),
        run.simulations as f64,
        None,
        "1",
        "distinct simulations of the run (finite-difference points included)",
    )?;
    ctx.record(
        &key("gain"),
        m.eta / bl.eta,
        eta_ref.map(|e| e / bl_ref),
        "-",
        "η_opt/η_bl; printed η_opt over Table 5.2's η_bl",
    )?;
    ctx.record(
        &key("lift_margin"),
        (m.cl - bl.cl) / bl.cl.abs(),
        None,
        "-",
        "(C̄_L − C̄_L,bl)/C̄_L,bl at the optimum: ≈ 0 when the lift constraint is active",
    )?;
    let ok = feasible(&m, &bl, FEASIBILITY_TOLERANCE);
    ctx.record(
        &key("feasible"),
        f64::from(u8::from(ok)),
        None,
        "1",
        "re-simulated optimum: C̄_L, C̄_T ≥ baseline to 1e-3 relative (1 = yes)",
    )?;
    // free-wake columns are written as −1 when the check is off (CSV values must be finite)
    let mut fm = CycleMeans {
        cl: -1.0,
        ct: -1.0,
        cp: -1.0,
        eta: -1.0,
    };
    if let Some(free) = &c.free {
        fm = free.simulate(&run.x).map_err(StudyError::model)?.means;
        let fbl = free.baseline();
        ctx.record(
            &key("free_wake_eta"),
            fm.eta,
            eta_ref,
            "-",
            "optimum re-simulated with the free wake",
        )?;
        ctx.record(
            &key("free_wake_gain"),
            fm.eta / fbl.eta,
            eta_ref.map(|e| e / bl_ref),
            "-",
            "free wake: η_opt/η_bl",
        )?;
        let free_ok = feasible(&fm, &fbl, FEASIBILITY_TOLERANCE);
        ctx.record(
            &key("free_wake_feasible"),
            f64::from(u8::from(free_ok)),
            None,
            "1",
            "free-wake re-simulation against the free-wake baseline (1 = feasible)",
        )?;
    }
    Ok(vec![
        case_index as f64,
        solver_index as f64,
        c.problem.problem().dimension() as f64,
        m.eta,
        m.cl,
        m.ct,
        m.cp,
        m.eta / bl.eta,
        run.simulations as f64,
        f64::from(u8::from(ok)),
        fm.eta,
        fm.cl,
        fm.ct,
        fm.cp,
        eta_ref.unwrap_or(f64::NAN),
    ])
}

/// `<case>_<label>_eta` (with its printed value, if any) and `<case>_<label>_simulations` of one
/// local run.
fn record_start(
    ctx: &mut RunContext,
    case: &str,
    label: &str,
    eta: f64,
    simulations: usize,
    printed: Option<f64>,
    src: &str,
) -> Result<(), StudyError> {
    ctx.record(&format!("{case}_{label}_eta"), eta, printed, "-", src)?;
    ctx.record(
        &format!("{case}_{label}_simulations"),
        simulations as f64,
        None,
        "1",
        src,
    )
}

/// Every GCMMA start's η and simulations (the dissertation: "GCMMA is insensitive to the
/// initial guess"), the simulations of all starts together, and each SQP run's η and
/// simulations.
fn record_gcmma_starts(ctx: &mut RunContext, c: &CaseOutcome) -> Result<(), StudyError> {
    let name = c.spec.name;
    for (r, _) in &c.gcmma_runs {
        let src = "GCMMA from this start (start0 = no morphing)";
        record_start(ctx, name, &r.label, r.means.eta, r.simulations, None, src)?;
    }
    for (r, _) in &c.sqp_runs {
        let printed = match (name, r.label.as_str()) {
            ("case3", "sqp_from_baseline") => Some(0.46),
            ("case3", "sqp_from_direct") => Some(0.477),
            _ => None,
        };
        let src = "SQP (FMINCON's counterpart) from this start; Section 5.6, Fig. 5.16(c)";
        record_start(
            ctx,
            name,
            &r.label,
            r.means.eta,
            r.simulations,
            printed,
            src,
        )?;
    }
    let total: usize = c.gcmma_runs.iter().map(|(r, _)| r.simulations).sum();
    ctx.record(
        &format!("{name}_gcmma_all_starts_simulations"),
        total as f64,
        None,
        "1",
        "simulations of every GCMMA start together",
    )
}

/// Records every reported optimum and writes `table5_8.csv` (one row per case and solver).
fn write_table58(ctx: &mut RunContext, cases: &[CaseOutcome]) -> Result<(), StudyError> {
    let mut table = Vec::new();
    for (i, c) in cases.iter().enumerate() {
        for (solver, (run, _)) in c.reported() {
            table.push(record_optimum(ctx, c, solver, run, i)?);
        }
    }
    for r in &mut table {
        // an unprinted reference is written as −1 (CSV values must be finite)
        if let Some(v) = r.last_mut().filter(|v| v.is_nan()) {
            *v = -1.0;
        }
    }
    ctx.write_csv(
        "table5_8.csv",
        &[
            "case_index",
            "solver_direct0_gcmma1_sqp2",
            "variables",
            "eta",
            "cl",
            "ct",
            "cp",
            "gain",
            "simulations",
            "feasible",
            "free_wake_eta",
            "free_wake_cl",
            "free_wake_ct",
            "free_wake_cp",
            "printed_eta",
        ],
        &table,
    )?;
    Ok(())
}

/// The figures, design tables and VTK series of one case.
fn case_figures(
    ctx: &mut RunContext,
    cfg: &MorphingOptConfig,
    c: &CaseOutcome,
) -> Result<(), StudyError> {
    let all: Vec<&(RunOutcome, MorphingRun)> = std::iter::once(&c.direct)
        .chain(&c.gcmma_runs)
        .chain(&c.sqp_runs)
        .collect();
    let chosen: Vec<&(RunOutcome, MorphingRun)> =
        c.reported().into_iter().map(|(_, r)| r).collect();
    figures::case_outputs(ctx, c.spec.name, &c.problem, &all, &chosen)?;
    if cfg.output.vtk_snapshots > 0 {
        for (run, _) in chosen {
            vtk::vtk_series(ctx, &c.problem, run, cfg.output.vtk_snapshots)?;
        }
    }
    Ok(())
}

fn robustness(
    cfg: &MorphingOptConfig,
    cases: &[CaseOutcome],
    ctx: &RunContext,
) -> Result<Vec<RobustOutcome>, StudyError> {
    let r = &cfg.robust;
    let dir = checkpoint_dir(cfg, ctx)?;
    let mut out = Vec::new();
    for c in cases {
        if !["case1", "case2", "case3"].contains(&c.spec.name) {
            continue;
        }
        let (opt, _) = c.gcmma();
        let mut sets = vec![(c.spec.name.to_string(), r.samples, false)];
        if c.spec.name == "case3" {
            for &n in &r.case3_samples {
                sets.push((format!("case3_{n}"), n, false));
            }
            sets.push(("case3_first_modes".into(), r.first_modes_samples, true));
        }
        for (k, (tag, n, first)) in sets.into_iter().enumerate() {
            let pts = perturbed_designs(
                &c.problem,
                &opt.x,
                n,
                r.perturbation,
                r.seed + k as u64,
                first,
            )?;
            let log = dir.join(format!("robust_{tag}.jsonl"));
            out.push(evaluate_samples(
                &c.problem,
                &tag,
                pts,
                opt.means.eta,
                &log,
            )?);
        }
    }
    Ok(out)
}

fn record_robustness(
    ctx: &mut RunContext,
    cfg: &MorphingOptConfig,
    sets: &[RobustOutcome],
) -> Result<(), StudyError> {
    let printed = |tag: &str| -> Option<f64> {
        match tag {
            "case1" => Some(0.28),
            "case2" => Some(0.39),
            "case3" => Some(0.575),
            "case3_first_modes" => Some(0.61),
            t if t == format!("case3_{}", 1000) => Some(0.567),
            t if t == format!("case3_{}", 4000) => Some(0.5677),
            _ => None,
        }
    };
    let src = "Section 5.7, Table 5.9";
    for s in sets {
        let key = match s.tag.strip_prefix("case3_") {
            Some(rest) if rest.parse::<usize>().is_ok() => {
                format!("robust_case3_feasible_share_{rest}")
            }
            _ => format!("robust_{}_feasible_share", s.tag),
        };
        ctx.record(&key, s.feasible_share(), printed(&s.tag), "1", src)?;
        ctx.record(
            &format!("robust_{}_within_band_share", s.tag),
            s.within_share(cfg.robust.band),
            None,
            "1",
            "share of all samples within the band of the optimal η",
        )?;
        ctx.record(
            &format!("robust_{}_within_band_feasible_share", s.tag),
            s.within_feasible_share(cfg.robust.band),
            None,
            "1",
            "share of the feasible samples within the band of the optimal η",
        )?;
        if s.failed > 0 {
            ctx.note(format!(
                "robustness {}: {} of {} perturbed designs failed (outside the physical limits or a failed simulation); counted infeasible",
                s.tag,
                s.failed,
                s.samples.len()
            ));
        }
    }
    Ok(())
}

impl Study for MorphingOptStudy {
    const NAME: &'static str = "ch5-morphing-opt";
    const TITLE: &'static str =
        "Optimal active shape morphing of a flapping wing (Sections 5.5–5.7, Tables 5.2–5.9)";
    type Config = MorphingOptConfig;

    fn quick_config() -> MorphingOptConfig {
        MorphingOptConfig::quick()
    }

    fn run(cfg: &MorphingOptConfig, ctx: &mut RunContext) -> Result<(), StudyError> {
        let specs = cfg.case_specs();
        eprintln!("ch5-morphing-opt: baselines");
        let b83 = specs
            .iter()
            .any(|s| s.cambered)
            .then(|| baseline(cfg, true))
            .transpose()?;
        let b00 = specs
            .iter()
            .any(|s| !s.cambered)
            .then(|| baseline(cfg, false))
            .transpose()?;
        record_baselines(ctx, b83.as_ref(), b00.as_ref())?;
        ctx.record(
            "gradients_adjoint",
            f64::from(u8::from(derivative_source(cfg) == DerivativeSource::Adjoint)),
            None,
            "-",
            "wing.derivatives: 1 = exact adjoint gradients for GCMMA and SQP, 0 = forward differences",
        )?;
        ctx.note(match derivative_source(cfg) {
            DerivativeSource::Adjoint => {
                "GCMMA and SQP derivatives: exact, by the UVLM adjoint (wing.derivatives = \"adjoint\")".to_string()
            }
            DerivativeSource::FiniteDifferences => format!(
                "GCMMA and SQP derivatives: forward differences, steps {} (GCMMA) and {} (SQP) in the unit box (wing.derivatives = \"finite-differences\")",
                cfg.gcmma.fd_step, cfg.sqp.fd_step
            ),
        });
        let mut cases = Vec::new();
        for spec in specs {
            let bl = if spec.cambered { &b83 } else { &b00 };
            let bl = bl
                .as_ref()
                .ok_or_else(|| StudyError::Model("missing baseline".into()))?;
            cases.push(run_case(cfg, spec, bl, ctx)?);
        }
        write_table58(ctx, &cases)?;
        for c in &cases {
            record_gcmma_starts(ctx, c)?;
            case_figures(ctx, cfg, c)?;
        }
        if cfg.robust.enabled {
            let sets = robustness(cfg, &cases, ctx)?;
            record_robustness(ctx, cfg, &sets)?;
            figures::robustness_outputs(ctx, &sets)?;
        }
        Ok(())
    }
}
