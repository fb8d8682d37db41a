//! The `ch4-hover-opt` study: runs the model of [`super::objective`] on Table 4.3, the
//! optimisations of Section 4.2.1 and the figures of Section 4.2.2.

use rayon::prelude::*;

use super::config::{DESIGN_NAMES, HoverOptConfig, Insect, ModelChoice, N_DESIGN, SpanChoice};
use super::elliptic::elliptic_factor;
use super::figures;
use super::objective::{HoverEvaluation, HoverModel};
use super::optimise::{RunOutcome, run_gcmma, run_hybrid};
use crate::prelude::*;

/// Study of Chapter 4 (Sections 4.1–4.2).
pub struct HoverOptStudy;

/// Printed elliptic factor of Eq. 4.11.
const ELLIPTIC_PRINTED: f64 = 0.715;

/// Printed `P_ell` of Table 4.3 (mW) for the insect `name`.
fn printed_p_ell(name: &str) -> Option<f64> {
    match name {
        "hawkmoth" => Some(26.86),
        "bumblebee" => Some(3.9),
        _ => None,
    }
}

impl Study for HoverOptStudy {
    const NAME: &'static str = "ch4-hover-opt";
    const TITLE: &'static str =
        "Hover kinematics of insect-like flapping plates optimised by DIRECT + GCMMA (Chapter 4)";
    type Config = HoverOptConfig;

    fn quick_config() -> HoverOptConfig {
        let mut c = HoverOptConfig::default();
        c.numerics.panels = 10;
        c.numerics.steps_per_cycle = 30;
        c.numerics.max_cycles = 4;
        c.numerics.averaging_cycles = 2;
        c.numerics.periodic_tolerance = 0.03;
        c.choices.truncate(4);
        c.optim.direct_max_evaluations = 60;
        c.optim.direct_max_iterations = 6;
        c.optim.gcmma_max_iterations = 4;
        c.optim.gcmma_starts.truncate(2);
        c.optim.hybrid_local_starts = 2;
        c.figures.sweep_points = 5;
        c.figures.field_nx = 40;
        c
    }

    fn run(cfg: &HoverOptConfig, ctx: &mut RunContext) -> Result<(), StudyError> {
        let ef = elliptic_factor();
        ctx.record(
            "elliptic_factor",
            ef,
            Some(ELLIPTIC_PRINTED),
            "1",
            "Eq. 4.11",
        )?;

        table_choices(cfg, ctx)?;

        for insect in &cfg.insects {
            let model = HoverModel::new(insect.clone(), cfg.model.clone(), cfg.numerics.clone());
            let table = model.evaluate(&insect.table_design)?;
            let name = &insect.name;
            ctx.record(
                &format!("{name}_table_lstar"),
                table.lstar,
                Some(insect.table_lstar),
                "1",
                "Table 4.3",
            )?;
            ctx.record(
                &format!("{name}_table_power_mw"),
                table.power_mw,
                Some(insect.table_power_mw),
                "mW",
                "Table 4.3 (P_rect)",
            )?;
            ctx.record(
                &format!("{name}_table_power_ell_mw"),
                ef * table.power_mw,
                printed_p_ell(name),
                "mW",
                "Table 4.3 (P_ell = 0.715 P_rect)",
            )?;
            ctx.record(
                &format!("{name}_table_cycles"),
                table.cycles as f64,
                None,
                "cycles",
                "periodicity test",
            )?;
            ctx.record(
                &format!("{name}_table_lstar_sem"),
                table.lstar_sem,
                None,
                "1",
                "standard error over the averaged cycles",
            )?;
            ctx.record(
                &format!("{name}_table_power_sem_mw"),
                table.power_sem_mw,
                None,
                "mW",
                "standard error over the averaged cycles",
            )?;
            // The optimisers evaluate every design over a fixed, small cycle count (smooth for
            // finite differences, `optim.cycles`) of their own model (`optim.model`, by default
            // with the LE suction force in loads and power); the optimum is re-evaluated with
            // the periodicity test / stationary average.
            let cycles = cfg.optim.cycles;
            let omodel = HoverModel::new(
                insect.clone(),
                cfg.optim.model.clone(),
                cfg.numerics.clone(),
            );
            let mut best = insect.table_design.clone();
            if cfg.optim.enabled {
                // The printed optimum as the optimisers see it (same model, same cycles).
                let t = omodel.evaluate_fixed(&insect.table_design, cycles)?;
                ctx.record(
                    &format!("{name}_table_optmodel_lstar"),
                    t.lstar,
                    Some(insect.table_lstar),
                    "1",
                    "Table 4.3 design, optimisation model and objective",
                )?;
                ctx.record(
                    &format!("{name}_table_optmodel_power_mw"),
                    t.power_mw,
                    Some(insect.table_power_mw),
                    "mW",
                    "Table 4.3 design, optimisation model and objective",
                )?;
                // A free-wake blow-up at a finite-difference point stops GCMMA; the study then
                // reports it instead of optimum keys for this insect.
                match optimise(cfg, ctx, &omodel, cycles) {
                    Ok(x) => best = x,
                    Err(e) => ctx.note(format!("{name}: hybrid optimisation failed: {e}")),
                }
            }
            if cfg.figures.enabled {
                figures::all(cfg, ctx, &omodel, cycles, &best)?;
            }
        }
        ctx.note(format!(
            "model: {} (optimisation: {}, {} cycle(s) per evaluation); span {}; the loads are \
             periodic once consecutive cycle means of L̄* and P̄ change by < {} (relative); see \
             docs/chapter4-hover.md",
            cfg.model.label,
            cfg.optim.model.label,
            cfg.optim.cycles,
            match cfg.model.span {
                SpanChoice::WingPair => "2R = AR·c̄",
                SpanChoice::SingleWing => "R = AR·c̄/2",
            },
            cfg.numerics.periodic_tolerance
        ));
        Ok(())
    }
}

/// Table 4.3 kinematics under every modelling choice: `table43_choices.csv` and `.md`.
fn table_choices(cfg: &HoverOptConfig, ctx: &mut RunContext) -> Result<(), StudyError> {
    let jobs: Vec<(usize, usize)> = (0..cfg.insects.len())
        .flat_map(|i| (0..cfg.choices.len()).map(move |c| (i, c)))
        .collect();
    let results: Vec<Result<HoverEvaluation, StudyError>> = jobs
        .par_iter()
        .map(|&(i, c)| {
            let ins: &Insect = &cfg.insects[i];
            HoverModel::new(ins.clone(), cfg.choices[c].clone(), cfg.numerics.clone())
                .evaluate(&ins.table_design)
        })
        .collect();
    let mut rows = Vec::new();
    let mut md = String::from(
        "| insect | choice | pitch point | LE suction | wake | span | ρ | L̄* | printed L̄* | P_rect (mW) | printed (mW) | cycles (averaged) | periodic |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for (&(i, c), r) in jobs.iter().zip(results) {
        let ins = &cfg.insects[i];
        let ch: &ModelChoice = &cfg.choices[c];
        match r {
            Ok(e) => {
                rows.push(vec![
                    i as f64,
                    c as f64,
                    ch.pitch_point,
                    f64::from(u8::from(ch.leading_edge_suction)),
                    ch.density,
                    e.lstar,
                    e.power_mw,
                    e.cycles as f64,
                    f64::from(u8::from(e.periodic)),
                ]);
                md.push_str(&format!(
                    "| {} | {} | {} | {} | {:?} | {:?} | {} | {:.3} ± {:.3} | {} | {:.2} ± {:.2} | {} | {} ({}) | {} |\n",
                    ins.name,
                    ch.label,
                    ch.pitch_point,
                    ch.leading_edge_suction,
                    ch.wake,
                    ch.span,
                    ch.density,
                    e.lstar,
                    e.lstar_sem,
                    ins.table_lstar,
                    e.power_mw,
                    e.power_sem_mw,
                    ins.table_power_mw,
                    e.cycles,
                    e.averaged_cycles,
                    e.periodic
                ));
            }
            Err(err) => {
                md.push_str(&format!(
                    "| {} | {} | failed: {err} |\n",
                    ins.name, ch.label
                ));
            }
        }
    }
    ctx.write_csv(
        "table43_choices.csv",
        &[
            "insect",
            "choice",
            "pitch_point",
            "suction",
            "density",
            "lstar",
            "power_mw",
            "cycles",
            "periodic",
        ],
        &rows,
    )?;
    let path = ctx.out_dir().join("table43_choices.md");
    std::fs::write(&path, md).map_err(|e| StudyError::io(path, e))?;
    Ok(())
}

/// Hybrid and GCMMA-alone runs for one insect; records the `I_opt_*` keys and writes the
/// progress of Figure 4.7. Returns the hybrid optimum.
fn optimise(
    cfg: &HoverOptConfig,
    ctx: &mut RunContext,
    model: &HoverModel,
    cycles: usize,
) -> Result<Vec<f64>, StudyError> {
    let name = model.insect.name.clone();
    let o = &cfg.optim;
    let pb = ctx.progress(
        1 + o.gcmma_starts.len() as u64,
        &format!("{name}: hybrid + GCMMA runs"),
    );
    let hout = run_hybrid(model, cycles, &cfg.bounds, o)?;
    let hyb = &hout.best;
    pb.inc(1);
    let mut alone: Vec<RunOutcome> = Vec::new();
    for (k, x0) in o.gcmma_starts.iter().enumerate() {
        match run_gcmma(
            model,
            cycles,
            &cfg.bounds,
            o,
            x0,
            &format!("GCMMA start {k}"),
        ) {
            Ok(r) => alone.push(r),
            Err(e) => ctx.note(format!("{name}: GCMMA from start {k} failed: {e}")),
        }
        pb.inc(1);
    }
    pb.finish_and_clear();

    let x = &hyb.x;
    let t = &model.insect.table_design;
    // `I_*` keys in summary order: (key, value, reference, unit, source).
    let mut keys: Vec<(&str, f64, Option<f64>, &str, &str)> = vec![
        (
            "opt_lstar",
            hyb.lstar,
            Some(model.insect.table_lstar),
            "1",
            "Table 4.3",
        ),
        (
            "opt_power_mw",
            hyb.power_mw,
            Some(model.insect.table_power_mw),
            "mW",
            "Table 4.3",
        ),
        ("opt_ax", x[0], Some(t[0]), "c", "Table 4.3"),
        ("opt_ay", x[1], Some(t[1]), "c", "Table 4.3"),
        ("opt_aeta_deg", x[2], Some(t[2]), "deg", "Table 4.3"),
        ("opt_psiy_deg", x[3], Some(t[3]), "deg", "Table 4.3"),
        ("opt_psieta_deg", x[4], Some(t[4]), "deg", "Table 4.3"),
        ("opt_kappa", x[5], Some(t[5]), "1", "Table 4.3"),
        (
            "evals_direct",
            hyb.evals_direct as f64,
            None,
            "evaluations",
            "this run",
        ),
        (
            "evals_gcmma",
            hyb.evals_gcmma as f64,
            None,
            "evaluations",
            "this run",
        ),
    ];
    // Best feasible GCMMA-alone run (L̄* ≥ 0.999), else the best of all.
    let best = alone
        .iter()
        .filter(|r| r.lstar >= 0.999)
        .min_by(|a, b| a.power_mw.total_cmp(&b.power_mw))
        .or_else(|| {
            alone
                .iter()
                .min_by(|a, b| a.power_mw.total_cmp(&b.power_mw))
        });
    if let Some(b) = best {
        keys.extend([
            (
                "gcmma_alone_best_power_mw",
                b.power_mw,
                None,
                "mW",
                "this run",
            ),
            ("gcmma_alone_best_lstar", b.lstar, None, "1", "this run"),
            (
                "gcmma_alone_evals",
                b.evals() as f64,
                None,
                "evaluations",
                "this run",
            ),
        ]);
    }
    // "The same power": within 1 % of the hybrid's final power (the 2nd-cycle objective's own
    // resolution: a wake vortex passing a control point moves L̄* by ~0.01), at L̄* ≥ 0.999;
    // the same criterion for both arms. GCMMA alone is counted cumulatively over its starts in
    // the configured order (Figure 4.7: a user runs them one after the other), the hybrid over
    // DIRECT and its local runs in the order run.
    let target = hyb.power_mw + 0.01 * hyb.power_mw.abs();
    let hybrid_to_reach = hyb.evals_to_reach(target, 0.999);
    let mut offset = 0;
    let mut alone_to_reach = None;
    for r in &alone {
        if let Some(n) = r.evals_to_reach(target, 0.999) {
            alone_to_reach = Some(offset + n);
            break;
        }
        offset += r.evals();
    }
    let alone_total: usize = alone.iter().map(RunOutcome::evals).sum();
    keys.extend([
        (
            "hybrid_local_runs",
            hout.runs.len() as f64,
            None,
            "runs",
            "distinct DIRECT points",
        ),
        (
            "direct_best_power_mw",
            hout.direct_best.1,
            None,
            "mW",
            "this run",
        ),
        (
            "direct_best_lstar",
            hout.direct_best.2,
            None,
            "1",
            "this run",
        ),
    ]);
    if let Some(r0) = hout.runs.first() {
        // The dissertation's procedure: GCMMA from DIRECT's best point only.
        let first = "first local run of the hybrid";
        keys.extend([
            (
                "hybrid_single_start_power_mw",
                r0.power_mw,
                None,
                "mW",
                first,
            ),
            ("hybrid_single_start_lstar", r0.lstar, None, "1", first),
            (
                "hybrid_single_start_evals",
                r0.evals() as f64,
                None,
                "evaluations",
                "this run",
            ),
        ]);
    }
    if let Some(n) = hybrid_to_reach {
        keys.push((
            "hybrid_evals_to_best",
            n as f64,
            None,
            "evaluations",
            "DIRECT + local runs until within 1 % of the hybrid power",
        ));
    }
    keys.push((
        "gcmma_alone_total_evals",
        alone_total as f64,
        None,
        "evaluations",
        "all GCMMA-alone runs",
    ));
    if let Some(n) = alone_to_reach {
        keys.push((
            "gcmma_alone_evals_to_hybrid_power",
            n as f64,
            None,
            "evaluations",
            "cumulative over the GCMMA-alone starts",
        ));
    }
    let reach: Vec<String> = alone
        .iter()
        .map(|r| {
            let reached = r
                .evals_to_reach(target, 0.999)
                .map_or("never".to_string(), |n| n.to_string());
            format!(
                "{}: {reached} (ends {:.2} mW, L̄* {:.3}, {} simulations, {})",
                r.label,
                r.power_mw,
                r.lstar,
                r.evals(),
                r.termination
            )
        })
        .collect();
    let locals: Vec<String> = hout
        .runs
        .iter()
        .map(|r| {
            format!(
                "{} {:.3} mW, L̄* {:.4}, {} simulations ({})",
                r.label, r.power_mw, r.lstar, r.evals_gcmma, r.termination
            )
        })
        .collect();
    ctx.note(format!(
        "{name}: hybrid {:.3} mW at L̄* = {:.4} with {} + {} simulations ({}); DIRECT best \
         {:.3} mW at L̄* = {:.4}; local runs: {}; hybrid reaches within 1 % of its power after \
         {}; GCMMA alone, simulations to reach it at L̄* ≥ 0.999: {} (cumulative over the \
         starts: {}, all runs {alone_total})",
        hyb.power_mw,
        hyb.lstar,
        hyb.evals_direct,
        hyb.evals_gcmma,
        hyb.termination,
        hout.direct_best.1,
        hout.direct_best.2,
        locals.join("; "),
        hybrid_to_reach.map_or("never".into(), |n| n.to_string()),
        reach.join("; "),
        alone_to_reach.map_or("never".into(), |n| n.to_string()),
    ));
    // Re-check periodicity at the optimum with the adaptive test.
    if let Ok(e) = model.evaluate(x) {
        let test = "periodicity test";
        keys.extend([
            ("opt_lstar_periodic_check", e.lstar, None, "1", test),
            ("opt_power_mw_periodic_check", e.power_mw, None, "mW", test),
        ]);
    }
    for (k, v, r, u, s) in keys {
        ctx.record(&format!("{name}_{k}"), v, r, u, s)?;
    }

    // Figure 4.7: progress (simulations, power, lift) of every run.
    let mut rows = Vec::new();
    let mut pw = LinePlot::new(
        &format!("fig4_7_{name}_power.png"),
        &format!("Optimiser progress, {name} (Fig. 4.7)"),
        "simulations",
        "mean power P̄ (mW)",
    );
    let mut lp = LinePlot::new(
        &format!("fig4_7_{name}_lift.png"),
        &format!("Lift during optimisation, {name} (Fig. 4.7)"),
        "simulations",
        "L̄*",
    );
    // Runs numbered as in `optimum_I.csv`: 0 the hybrid (DIRECT's best point, then every local
    // run), 1..=k its local runs, then GCMMA alone; the plots show the local runs (the hybrid's
    // in cumulative simulations, DIRECT included) and GCMMA alone.
    for (k, r) in std::iter::once(hyb)
        .chain(hout.runs.iter())
        .chain(alone.iter())
        .enumerate()
    {
        for p in &r.progress {
            rows.push(vec![k as f64, p.0 as f64, p.1, p.2]);
        }
        if k == 0 {
            continue;
        }
        let pts = |j: usize| -> Vec<(f64, f64)> {
            r.progress
                .iter()
                .filter(|p| p.1.is_finite() && p.2.is_finite())
                .map(|p| (p.0 as f64, if j == 1 { p.1 } else { p.2 }))
                .collect()
        };
        pw = pw.series(Series::line(r.label.clone(), pts(1)));
        lp = lp.series(Series::line(r.label.clone(), pts(2)));
    }
    ctx.write_csv(
        &format!("fig4_7_{name}_progress.csv"),
        &["run", "simulations", "power_mw", "lstar"],
        &rows,
    )?;
    ctx.plot(&pw)?;
    ctx.plot(&lp)?;
    let runs: Vec<Vec<f64>> = std::iter::once(hyb)
        .chain(hout.runs.iter())
        .chain(alone.iter())
        .enumerate()
        .map(|(k, r)| {
            let mut v = vec![k as f64];
            v.extend_from_slice(&r.x);
            v.extend([
                r.power_mw,
                r.lstar,
                r.evals_direct as f64,
                r.evals_gcmma as f64,
            ]);
            v
        })
        .collect();
    let mut header = vec!["run"];
    header.extend(DESIGN_NAMES.iter().take(N_DESIGN));
    header.extend(["power_mw", "lstar", "evals_direct", "evals_gcmma"]);
    ctx.write_csv(&format!("optimum_{name}.csv"), &header, &runs)?;
    Ok(hyb.x.clone())
}
