//! `ch5-validation`: the 3-D UVLM of Chapter 5 (Sections 5.1–5.4) against its validation cases
//! and the Table 5.2 baseline.
//!
//! Runs (all rectangular wings, chord 1, `U = 1`, half wing with root image, trailing-edge
//! shedding; the plunge sweep and Figure 5.8 also with tip shedding, see
//! `docs/chapter5-uvlm3d.md`):
//! * steady AR 6 flat wing: lift slope (`cl_alpha_ar6`);
//! * plunging AR 6 wing, amplitude 0.175c: mean `C_T` against `k` (Figure 5.6);
//! * flapping/twisting AR 8 wing, 15°, k = 0.1, `F₁` twist 4° leading by 90°, root 0° and 4°
//!   (Figure 5.8);
//! * NACA 83XX AR 8 wing, 45°, k = 0.03082 (Figure 5.9);
//! * Table 5.2 baseline (AR 6, Table 5.1 kinematics) for NACA 83XX and 00XX, both load methods
//!   and root angles 4° and 5°, and lattice / time-step convergence;
//! * the PteraSoftware comparison case (flat plate, 5°, free wake, Kutta–Joukowski), with
//!   PteraSoftware's vortex cores (`ptera_case_*`) and with this crate's default cores
//!   (`ptera_case_default_cores_*`).

use serde::{Deserialize, Serialize};
use uvlm3d::{
    Camber, CaseResult, Collocation, FlappingCase, LatticeSpec, Planform, Spacing, Symmetry,
    TABLE_5_2_NACA00XX, TABLE_5_2_NACA83XX, WakeModel, WingGeometry, steady_vlm,
};

use crate::prelude::*;

/// Configuration of `ch5-validation`.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Ch5ValidationConfig {
    /// Chordwise panels of the unsteady runs.
    pub chordwise: usize,
    /// Spanwise panels per half wing.
    pub spanwise: usize,
    /// Time steps per flapping cycle.
    pub steps_per_cycle: usize,
    /// Cycles simulated (means over the last one).
    pub cycles: usize,
    /// `"free"` or `"prescribed"` wake for the baseline and figure runs.
    pub wake: String,
    /// Root angle of attack of the Table 5.2 keys (deg).
    pub baseline_alpha_deg: f64,
    /// Load method of the Table 5.2 keys: `"kj"` (Kutta–Joukowski) or `"kp"` (Katz & Plotkin).
    pub baseline_method: String,
    /// Reduced frequencies of the plunge sweep (Figure 5.6).
    pub plunge_k: Vec<f64>,
    /// Root angle of the Figure 5.9 run (deg; not printed in the dissertation).
    pub fig59_alpha_deg: f64,
    /// Run the lattice and time-step convergence study (prescribed wake).
    pub convergence: bool,
    /// Collocation rule of every run: `"ring"` (default, Section 5.1: ring centroid, Eqs.
    /// 5.1–5.2 on the ring) or `"panel"` (PteraSoftware's 3/4 of the flat panel with the panel's
    /// normal; `uvlm3d::Collocation`). Identical on the flat plate.
    pub collocation: String,
}

impl Default for Ch5ValidationConfig {
    fn default() -> Self {
        Self {
            chordwise: 6,
            spanwise: 20,
            steps_per_cycle: 40,
            cycles: 3,
            wake: "free".into(),
            baseline_alpha_deg: 5.0,
            baseline_method: "kj".into(),
            plunge_k: vec![0.1, 0.2, 0.4, 0.6, 0.8, 1.0],
            fig59_alpha_deg: 0.0,
            convergence: true,
            collocation: "ring".into(),
        }
    }
}

impl Validate for Ch5ValidationConfig {
    fn validate(&self) -> Result<(), ConfigError> {
        check::int_range("chordwise", self.chordwise, 1, 64)?;
        check::int_range("spanwise", self.spanwise, 1, 200)?;
        check::int_range("steps_per_cycle", self.steps_per_cycle, 8, 2000)?;
        check::int_range("cycles", self.cycles, 1, 20)?;
        if self.wake != "free" && self.wake != "prescribed" {
            return Err(ConfigError::new(
                "wake",
                "must be \"free\" or \"prescribed\"",
            ));
        }
        if self.collocation != "ring" && self.collocation != "panel" {
            return Err(ConfigError::new(
                "collocation",
                "must be \"ring\" or \"panel\"",
            ));
        }
        if self.baseline_method != "kj" && self.baseline_method != "kp" {
            return Err(ConfigError::new(
                "baseline_method",
                "must be \"kj\" or \"kp\"",
            ));
        }
        check::in_range("baseline_alpha_deg", self.baseline_alpha_deg, -20.0, 20.0)?;
        check::in_range("fig59_alpha_deg", self.fig59_alpha_deg, -20.0, 20.0)?;
        check::all_finite("plunge_k", &self.plunge_k)?;
        for &k in &self.plunge_k {
            check::in_range("plunge_k", k, 1e-3, 5.0)?;
        }
        Ok(())
    }
}

/// The study.
pub struct Ch5ValidationStudy;

fn wake_model(s: &str) -> WakeModel {
    if s == "prescribed" {
        WakeModel::Prescribed
    } else {
        WakeModel::Free
    }
}

fn collocation(s: &str) -> Collocation {
    if s == "panel" {
        Collocation::PanelThreeQuarter
    } else {
        Collocation::RingCentroid
    }
}

fn run_case(c: &FlappingCase) -> Result<CaseResult, StudyError> {
    c.run().map_err(StudyError::model)
}

/// Last-cycle history as `(t/T, C_L, C_T)` with the chosen method.
fn last_cycle(r: &CaseResult, c: &FlappingCase, kj: bool) -> Vec<(f64, f64, f64)> {
    let n = r.history.len();
    let spc = c.steps_per_cycle;
    let period = c.period();
    let t0 = r.history[n - spc].t;
    r.history[n - spc..]
        .iter()
        .map(|h| {
            let co = if kj {
                h.kutta_joukowski
            } else {
                h.katz_plotkin
            };
            ((h.t - t0) / period, co.cl, co.ct)
        })
        .collect()
}

impl Study for Ch5ValidationStudy {
    const NAME: &'static str = "ch5-validation";
    const TITLE: &'static str = "3-D UVLM validation and Table 5.2 baseline (Sections 5.1–5.5)";
    type Config = Ch5ValidationConfig;

    fn quick_config() -> Ch5ValidationConfig {
        Ch5ValidationConfig {
            chordwise: 4,
            spanwise: 8,
            steps_per_cycle: 24,
            cycles: 2,
            wake: "prescribed".into(),
            plunge_k: vec![0.1, 0.4],
            convergence: false,
            ..Default::default()
        }
    }

    fn run(cfg: &Ch5ValidationConfig, ctx: &mut RunContext) -> Result<(), StudyError> {
        let base = FlappingCase {
            chordwise: cfg.chordwise,
            spanwise: cfg.spanwise,
            steps_per_cycle: cfg.steps_per_cycle,
            cycles: cfg.cycles,
            wake: wake_model(&cfg.wake),
            collocation: collocation(&cfg.collocation),
            ..FlappingCase::table_5_1()
        };
        let pb = ctx.progress(6, "ch5-validation");
        // --- steady lift slope, AR 6 flat rectangular wing
        let geom = WingGeometry::new(
            &Planform::rectangular(1.0, 3.0).map_err(StudyError::model)?,
            Camber::Flat,
            LatticeSpec {
                chordwise: cfg.chordwise.max(4),
                spanwise: cfg.spanwise.max(8),
                spacing: Spacing::Uniform,
                chordwise_spacing: Spacing::Uniform,
                symmetry: Symmetry::HalfWithImage,
                collocation: collocation(&cfg.collocation),
            },
        )
        .map_err(StudyError::model)?;
        let a = 2f64.to_radians();
        let st = steady_vlm(&geom, a, 1000.0).map_err(StudyError::model)?;
        let helmbold = std::f64::consts::TAU * 6.0 / (2.0 + 40f64.sqrt());
        ctx.record(
            "cl_alpha_ar6",
            st.cl / a,
            Some(helmbold),
            "1/rad",
            "Helmbold lifting-surface estimate 2πA/(2+√(A²+4))",
        )?;
        pb.inc(1);

        // --- Table 5.2 baseline: both cambers, both root angles, both load methods
        let mut table = Vec::new();
        let (refs83, refs00) = (TABLE_5_2_NACA83XX, TABLE_5_2_NACA00XX);
        let mut keyed = Vec::new();
        for (name, camber, refs) in [
            (
                "83",
                Camber::naca4(8, 3).map_err(StudyError::model)?,
                refs83,
            ),
            ("00", Camber::Flat, refs00),
        ] {
            for alpha in [4.0, 5.0] {
                let c = FlappingCase {
                    camber,
                    alpha_deg: alpha,
                    ..base.clone()
                };
                let r = run_case(&c)?;
                let code = if name == "83" { 8.0 } else { 0.0 };
                for (m, co) in [(0.0, r.kutta_joukowski), (1.0, r.katz_plotkin)] {
                    table.push(vec![
                        code,
                        alpha,
                        m,
                        co.cl,
                        co.ct,
                        co.cp_flight,
                        co.eta_flight(),
                        co.cp,
                        co.eta(),
                        refs[0],
                        refs[1],
                        refs[2],
                        refs[3],
                    ]);
                }
                if (alpha - cfg.baseline_alpha_deg).abs() < 1e-9 {
                    keyed.push((name, r.clone(), refs));
                }
                if name == "00" && alpha == 5.0 && c.wake == WakeModel::Free {
                    // the same case with PteraSoftware's own vortex cores: the like-for-like
                    // comparison (the default cores differ from PteraSoftware's 3 %-chord
                    // Scully core on the bound lattice, which alone lifts C_L by ~3.5 %)
                    let p = run_case(&c.clone().with_ptera_cores())?;
                    ctx.record(
                        "ptera_case_cl",
                        p.kutta_joukowski.cl,
                        Some(0.3042),
                        "-",
                        "PteraSoftware 5.1, KJ, free wake (NOTES.md); PteraSoftware's cores",
                    )?;
                    ctx.record(
                        "ptera_case_ct",
                        p.kutta_joukowski.ct,
                        Some(0.0724),
                        "-",
                        "PteraSoftware 5.1, KJ, free wake (NOTES.md); PteraSoftware's cores",
                    )?;
                    ctx.record(
                        "ptera_case_seconds",
                        p.seconds,
                        Some(43.0),
                        "s",
                        "PteraSoftware 5.1 wall time on this machine (issue 6)",
                    )?;
                    ctx.record(
                        "ptera_case_default_cores_cl",
                        r.kutta_joukowski.cl,
                        Some(0.3042),
                        "-",
                        "PteraSoftware 5.1, KJ, free wake (NOTES.md); uvlm3d default cores",
                    )?;
                    ctx.record(
                        "ptera_case_default_cores_ct",
                        r.kutta_joukowski.ct,
                        Some(0.0724),
                        "-",
                        "PteraSoftware 5.1, KJ, free wake (NOTES.md); uvlm3d default cores",
                    )?;
                }
            }
        }
        // keys at the configured root angle (another angle: run it separately)
        if keyed.is_empty() {
            for (name, camber, refs) in [
                (
                    "83",
                    Camber::naca4(8, 3).map_err(StudyError::model)?,
                    refs83,
                ),
                ("00", Camber::Flat, refs00),
            ] {
                let c = FlappingCase {
                    camber,
                    alpha_deg: cfg.baseline_alpha_deg,
                    ..base.clone()
                };
                keyed.push((name, run_case(&c)?, refs));
            }
        }
        for (name, r, refs) in &keyed {
            let co = if cfg.baseline_method == "kj" {
                r.kutta_joukowski
            } else {
                r.katz_plotkin
            };
            let src = "Table 5.2";
            // C̄_P and η by Eq. 5.21 with V_motion = the panel velocity of Eq. 5.11 ("due to
            // forward flight, flapping motion, and wing deformation"); the flapping-only power
            // (the wing's work against its own motion) is kept under `_flapping` keys.
            let src_flapping = "Table 5.2 (our flapping-motion power, not the printed definition)";
            ctx.record(
                &format!("baseline{name}_cl"),
                co.cl,
                Some(refs[0]),
                "-",
                src,
            )?;
            ctx.record(
                &format!("baseline{name}_ct"),
                co.ct,
                Some(refs[1]),
                "-",
                src,
            )?;
            ctx.record(
                &format!("baseline{name}_cp"),
                co.cp_flight,
                Some(refs[2]),
                "-",
                src,
            )?;
            ctx.record(
                &format!("baseline{name}_eta"),
                co.eta_flight(),
                Some(refs[3]),
                "-",
                src,
            )?;
            ctx.record(
                &format!("baseline{name}_cp_flapping"),
                co.cp,
                Some(refs[2]),
                "-",
                src_flapping,
            )?;
            ctx.record(
                &format!("baseline{name}_eta_flapping"),
                co.eta(),
                Some(refs[3]),
                "-",
                src_flapping,
            )?;
        }
        ctx.write_csv(
            "table5_2.csv",
            &[
                "naca_first_digit",
                "alpha_deg",
                "method_kj0_kp1",
                "cl",
                "ct",
                "cp",
                "eta",
                "cp_flapping",
                "eta_flapping",
                "ref_cl",
                "ref_ct",
                "ref_cp",
                "ref_eta",
            ],
            &table,
        )?;
        pb.inc(1);

        // --- Figure 5.6: plunging AR 6 wing, h = 0.175c
        let mut rows = Vec::new();
        let mut pts = Vec::new();
        let mut pts_tip = Vec::new();
        for &k in &cfg.plunge_k {
            let c = FlappingCase {
                flap_deg: 0.0,
                plunge_chords: 0.175,
                alpha_deg: 0.0,
                k,
                ..base.clone()
            };
            let r = run_case(&c)?;
            let rt = run_case(&FlappingCase {
                tip_shedding: true,
                ..c.clone()
            })?;
            ctx.record(
                &format!("plunge_ct_k{k}"),
                r.kutta_joukowski.ct,
                None,
                "-",
                "Figure 5.6 (read from plot only)",
            )?;
            ctx.record(
                &format!("plunge_ct_tip_k{k}"),
                rt.kutta_joukowski.ct,
                None,
                "-",
                "Figure 5.6, with tip shedding (read from plot only)",
            )?;
            rows.push(vec![
                k,
                r.kutta_joukowski.ct,
                r.katz_plotkin.ct,
                rt.kutta_joukowski.ct,
                rt.katz_plotkin.ct,
            ]);
            pts.push((k, r.kutta_joukowski.ct));
            pts_tip.push((k, rt.kutta_joukowski.ct));
        }
        ctx.write_csv(
            "fig5_6_plunge_ct.csv",
            &["k", "ct_kj", "ct_kp", "ct_kj_tip", "ct_kp_tip"],
            &rows,
        )?;
        ctx.plot(
            &LinePlot::new(
                "fig5_6_plunge_ct.png",
                "Plunging AR 6 wing, h = 0.175c (Fig. 5.6)",
                "k",
                "mean C_T",
            )
            .series(Series::line("UVLM, no tip shedding (KJ)", pts))
            .series(Series::dashed("UVLM, tip shedding (KJ)", pts_tip))
            .series(Series::points(
                "UVLM (KP)",
                rows.iter().map(|r| (r[0], r[2])).collect(),
            )),
        )?;
        pb.inc(1);

        // --- Figure 5.8: flapping/twisting AR 8 wing
        for alpha in [0.0, 4.0] {
            let c = FlappingCase {
                aspect_ratio: 8.0,
                flap_deg: 15.0,
                twist_deg: 4.0,
                twist_phase_deg: 90.0,
                alpha_deg: alpha,
                k: 0.1,
                spanwise: cfg.spanwise,
                ..base.clone()
            };
            let r = run_case(&c)?;
            let h = last_cycle(&r, &c, true);
            let ct_ = FlappingCase {
                tip_shedding: true,
                ..c.clone()
            };
            let rt = run_case(&ct_)?;
            let ht = last_cycle(&rt, &ct_, true);
            let rows: Vec<Vec<f64>> = h
                .iter()
                .zip(&ht)
                .map(|((t, l, d), (_, lt, dt))| vec![*t, *l, *d, *lt, *dt])
                .collect();
            let tag = format!("fig5_8_alpha{alpha}");
            ctx.write_csv(
                &format!("{tag}.csv"),
                &["t_over_T", "cl", "ct", "cl_tip", "ct_tip"],
                &rows,
            )?;
            ctx.plot(
                &LinePlot::new(
                    &format!("{tag}.png"),
                    &format!("Flapping/twisting AR 8, root {alpha}° (Fig. 5.8)"),
                    "t/T",
                    "coefficient",
                )
                .series(Series::line("C_L", h.iter().map(|x| (x.0, x.1)).collect()))
                .series(Series::dashed(
                    "C_T",
                    h.iter().map(|x| (x.0, x.2)).collect(),
                ))
                .series(Series::points(
                    "C_L, tip shedding",
                    ht.iter().map(|x| (x.0, x.1)).collect(),
                ))
                .series(Series::points(
                    "C_T, tip shedding",
                    ht.iter().map(|x| (x.0, x.2)).collect(),
                )),
            )?;
            ctx.record(
                &format!("fig58_alpha{alpha}_tip_mean_ct"),
                rt.kutta_joukowski.ct,
                None,
                "-",
                "Figure 5.8, with tip shedding (plot only)",
            )?;
            ctx.record(
                &format!("fig58_alpha{alpha}_mean_cl"),
                r.kutta_joukowski.cl,
                None,
                "-",
                "Figure 5.8 (plot only)",
            )?;
            ctx.record(
                &format!("fig58_alpha{alpha}_mean_ct"),
                r.kutta_joukowski.ct,
                None,
                "-",
                "Figure 5.8 (plot only)",
            )?;
        }
        pb.inc(1);

        // --- Figure 5.9: cambered AR 8, 45°, k = 0.03082
        let c = FlappingCase {
            aspect_ratio: 8.0,
            camber: Camber::naca4(8, 3).map_err(StudyError::model)?,
            flap_deg: 45.0,
            k: 0.03082,
            alpha_deg: cfg.fig59_alpha_deg,
            ..base.clone()
        };
        let r = run_case(&c)?;
        let h = last_cycle(&r, &c, true);
        let rows: Vec<Vec<f64>> = h.iter().map(|(t, l, d)| vec![*t, *l, *d]).collect();
        ctx.write_csv("fig5_9.csv", &["t_over_T", "cl", "ct"], &rows)?;
        ctx.plot(
            &LinePlot::new(
                "fig5_9.png",
                "NACA 83XX AR 8, 45°, k = 0.03082 (Fig. 5.9)",
                "t/T",
                "coefficient",
            )
            .series(Series::line("C_L", h.iter().map(|x| (x.0, x.1)).collect()))
            .series(Series::dashed(
                "C_T",
                h.iter().map(|x| (x.0, x.2)).collect(),
            )),
        )?;
        ctx.record(
            "fig59_mean_cl",
            r.kutta_joukowski.cl,
            None,
            "-",
            "Figure 5.9 (plot only)",
        )?;
        pb.inc(1);

        // --- convergence of the 00XX baseline (prescribed wake, KJ)
        if cfg.convergence {
            let mut rows = Vec::new();
            for (nc, ns, spc) in [
                (4, 12, 40),
                (6, 20, 40),
                (8, 28, 40),
                (6, 20, 80),
                (6, 20, 160),
            ] {
                let c = FlappingCase {
                    chordwise: nc,
                    spanwise: ns,
                    steps_per_cycle: spc,
                    wake: WakeModel::Prescribed,
                    collocation: collocation(&cfg.collocation),
                    ..FlappingCase::table_5_1()
                };
                let r = run_case(&c)?;
                rows.push(vec![
                    nc as f64,
                    ns as f64,
                    spc as f64,
                    r.kutta_joukowski.cl,
                    r.kutta_joukowski.ct,
                    r.kutta_joukowski.cp,
                    r.katz_plotkin.cl,
                    r.katz_plotkin.ct,
                    r.katz_plotkin.cp,
                ]);
            }
            ctx.write_csv(
                "convergence_naca00_prescribed.csv",
                &[
                    "nc",
                    "ns",
                    "steps_per_cycle",
                    "cl_kj",
                    "ct_kj",
                    "cp_kj",
                    "cl_kp",
                    "ct_kp",
                    "cp_kp",
                ],
                &rows,
            )?;
        }
        pb.inc(1);
        ctx.note("Table 5.2: all method/angle variants are in table5_2.csv; see docs/chapter5-uvlm3d.md for which reproduce.");
        Ok(())
    }
}
