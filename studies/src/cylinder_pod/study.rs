//! The study: velocity and pressure POD, Galerkin ROM (steady and pulsating inflow), LSE and loads.

use std::f64::consts::{PI, TAU};
use std::path::{Path, PathBuf};

use cfd_cylinder::analysis::periodic_stats;
use rom_pod::{
    CylinderSnapshots, ForceWeights, GalerkinRom, Pod, StochasticEstimator, pod_vorticity_fields,
    reconstruct_loads,
};

use super::config::CylinderPodConfig;
use super::fields::{mirror, sample};
use super::generate::generate_snapshot_sets;
use crate::prelude::*;

/// `ch2-cylinder-pod`.
#[derive(Debug, Clone, Copy)]
pub struct CylinderPodStudy;

const TABLE_2_1: &str = "Table 2.1";

fn exists(dir: &str) -> bool {
    !dir.is_empty() && Path::new(dir).join("description.json").is_file()
}

/// `given`, or — when it is the default location (`results/ch2-cylinder-cfd/<set>`) and holds no
/// snapshot set — the `ch2-cylinder-cfd` output next to this study's own output folder
/// (`<out>/../ch2-cylinder-cfd/<set>`), where `reproduce --out DIR` and
/// `--out DIR/ch2-cylinder-pod` runs put it. An explicit, non-default path is never replaced.
fn locate(given: &str, default: &str, out: &Path, set: &str) -> String {
    if given != default || exists(given) {
        return given.to_string();
    }
    out.parent()
        .map(|root| {
            let sibling = root.join("ch2-cylinder-cfd").join(set);
            sibling.to_string_lossy().into_owned()
        })
        .filter(|sibling| exists(sibling))
        .unwrap_or_else(|| given.to_string())
}

/// The directories to read, generating the coarse sets into `<out>/snapshots/` if asked.
fn resolve_dirs(cfg: &CylinderPodConfig, out: &Path) -> Result<(PathBuf, PathBuf), StudyError> {
    let defaults = CylinderPodConfig::default();
    let snapshot_dir = locate(&cfg.snapshot_dir, &defaults.snapshot_dir, out, "steady");
    let pulsating_dir = locate(
        &cfg.pulsating_dir,
        &defaults.pulsating_dir,
        out,
        "pulsating",
    );
    let (s_ok, p_ok) = (exists(&snapshot_dir), exists(&pulsating_dir));
    let gen_root = out.join("snapshots");
    let (gs, gp) = (gen_root.join("steady"), gen_root.join("pulsating"));
    if (!s_ok || !p_ok) && cfg.generate_if_missing {
        let have = gs.join("description.json").is_file() && gp.join("description.json").is_file();
        if !have {
            generate_snapshot_sets(&cfg.generate, &gs, Some(&gp))?;
        }
    }
    let pick = |given: &str,
                ok: bool,
                generated: &Path,
                field: &str|
     -> Result<PathBuf, StudyError> {
        if ok {
            Ok(PathBuf::from(given))
        } else if cfg.generate_if_missing {
            Ok(generated.to_path_buf())
        } else {
            Err(StudyError::Model(format!(
                "{field} = \"{given}\": {} not found (run ch2-cylinder-cfd first, point {field} at \
                 its output, or set generate_if_missing = true)",
                Path::new(given).join("description.json").display()
            )))
        }
    };
    Ok((
        pick(&snapshot_dir, s_ok, &gs, "snapshot_dir")?,
        pick(&pulsating_dir, p_ok, &gp, "pulsating_dir")?,
    ))
}

/// √(Σ(a − b)² / Σ(b − b̄)²): RMS error relative to the RMS fluctuation of the reference b.
fn rms_rel(a: &[f64], b: &[f64]) -> f64 {
    let n = b.len() as f64;
    let mb = b.iter().sum::<f64>() / n;
    let e: f64 = a.iter().zip(b).map(|(x, y)| (x - y).powi(2)).sum();
    let v: f64 = b.iter().map(|y| (y - mb).powi(2)).sum();
    (e / v).sqrt()
}

/// Phase-portrait metrics of the (q1, q2) plane (Figure 2.6): the largest radius error
/// max_t |r_rom − r̃| / mean r̃ (r = √(q1² + q2²)), and the phase difference
/// arg(q_rom) − arg(q̃) at the end of the window (rad, in (−π, π]).
fn portrait_metrics(rom: &[Vec<f64>], proj: &[Vec<f64>]) -> (f64, f64) {
    let r = |c: &[f64]| c[0].hypot(c[1]);
    let mean_r = proj.iter().map(|c| r(c)).sum::<f64>() / proj.len() as f64;
    let err = rom
        .iter()
        .zip(proj)
        .map(|(a, b)| (r(a) - r(b)).abs())
        .fold(0.0, f64::max)
        / mean_r;
    let last = proj.len() - 1;
    let d = rom[last][1].atan2(rom[last][0]) - proj[last][1].atan2(proj[last][0]);
    (err, (d + PI).rem_euclid(TAU) - PI)
}

/// Frequency (mean crossings of q1) and mean radius of a long ROM run, or None if it diverged.
fn long_run(rom: &GalerkinRom, q0: &[f64], t0: f64, t_len: f64, dt: f64) -> Option<(f64, f64)> {
    let n = (t_len / (10.0 * dt)).ceil() as usize;
    let ts: Vec<f64> = (1..=n).map(|k| t0 + k as f64 * 10.0 * dt).collect();
    let q = rom.integrate(q0, t0, dt, &ts, |_| (0.0, 0.0)).ok()?;
    // discard the first half (transient towards the ROM's own attractor)
    let h = n / 2;
    let q1: Vec<f64> = q[h..].iter().map(|c| c[0]).collect();
    let f = periodic_stats(&ts[h..], &q1).ok()?.frequency;
    let r = q[h..].iter().map(|c| c[0].hypot(c[1])).sum::<f64>() / (n - h) as f64;
    (f.is_finite() && r.is_finite()).then_some((f, r))
}

/// Label of the study's ROM.
const VORT_ROM: &str = "Galerkin projection of the CFD's discrete vorticity equation";
/// Label of Eq. 2.5 / 2.14 as printed.
const PRIM_ROM: &str =
    "Eq. 2.5 as printed (primitive variables, pressure dropped, rom-pod operators)";

fn pts(x: &[f64], y: impl Iterator<Item = f64>) -> Vec<(f64, f64)> {
    x.iter().copied().zip(y).collect()
}

impl Study for CylinderPodStudy {
    const NAME: &'static str = "ch2-cylinder-pod";
    const TITLE: &'static str =
        "POD, Galerkin ROM and LSE of the cylinder wake and loads (Section 2.1)";
    type Config = CylinderPodConfig;

    fn quick_config() -> CylinderPodConfig {
        CylinderPodConfig::quick()
    }

    fn run(cfg: &CylinderPodConfig, ctx: &mut RunContext) -> Result<(), StudyError> {
        let (steady_dir, puls_dir) = resolve_dirs(cfg, ctx.out_dir())?;
        let mut s = CylinderSnapshots::load(&steady_dir).map_err(StudyError::model)?;
        let ns = s.n_snapshots();
        if cfg.n_modes >= ns || cfg.n_pressure_modes >= ns {
            return Err(StudyError::Config(ConfigError::new(
                "n_modes",
                format!(
                    "n_modes = {}, n_pressure_modes = {}: both must be below the {ns} snapshots of \
                     {}",
                    cfg.n_modes,
                    cfg.n_pressure_modes,
                    steady_dir.display()
                ),
            )));
        }
        ctx.note(format!(
            "steady set {} ({} x {} grid, {ns} snapshots, dt_s = {}); pulsating set {}",
            steady_dir.display(),
            s.description.grid.n_r,
            s.description.grid.n_theta,
            s.description.snapshot_interval,
            puls_dir.display()
        ));
        let g = s.description.grid.clone();
        let re = s.description.re;
        let ops = s.operators().map_err(StudyError::model)?;
        let n = ops.n_points();
        let m = cfg.n_modes;
        let ts = s.time.clone();

        // ---- Strouhal number of the CFD run: loads over the snapshot window, widened to at
        // least 40 time units (never into the first half of the recorded history) ----
        let (t_lo, t_hi) = (s.loads[0][0], s.loads[s.loads.len() - 1][0]);
        let t_from = ts[0].min(t_hi - 40.0).max(0.5 * (t_lo + t_hi));
        let k0 = s.loads.partition_point(|r| r[0] < t_from);
        let lt: Vec<f64> = s.loads[k0..].iter().map(|r| r[0]).collect();
        let lcl: Vec<f64> = s.loads[k0..].iter().map(|r| r[2] + r[3]).collect();
        let lcd: Vec<f64> = s.loads[k0..].iter().map(|r| r[4] + r[5]).collect();
        let st = periodic_stats(&lt, &lcl).map_err(StudyError::model)?;
        ctx.record(
            "strouhal",
            st.frequency,
            Some(0.186),
            "-",
            "Section 2.1.1 (f_s = 0.186); of the CFD run read",
        )?;

        // ---- velocity POD (Section 2.1.3, Figures 2.3–2.5) ----
        let vel = s.take_velocity_set().map_err(StudyError::model)?;
        let pod = Pod::method_of_snapshots(&vel, m).map_err(StudyError::model)?;
        let frac = pod.energy_fractions();
        let cum = pod.cumulative_energy();
        ctx.record(
            "energy_10_modes",
            cum[m - 1],
            Some(0.999),
            "-",
            "Figure 2.3 (10 modes hold > 99.9 %)",
        )?;
        let sv = pod.singular_values();
        let n_show = ns.min(40);
        ctx.write_csv(
            "fig2_3_singular_values.csv",
            &[
                "mode",
                "sigma_over_sigma1",
                "energy_fraction",
                "cumulative_energy",
            ],
            &(0..n_show)
                .map(|i| vec![(i + 1) as f64, sv[i] / sv[0], frac[i], cum[i]])
                .collect::<Vec<_>>(),
        )?;
        let idx: Vec<f64> = (1..=n_show).map(|i| i as f64).collect();
        ctx.plot(
            &LinePlot::new(
                "fig2_3a_singular_values.png",
                "Normalised singular values, velocity POD (Fig. 2.3a)",
                "mode",
                "sigma_i / sigma_1",
            )
            .series(Series::points(
                "sigma_i/sigma_1",
                pts(&idx, (0..n_show).map(|i| (sv[i] / sv[0]).max(1e-16))),
            ))
            .log_y(),
        )?;
        ctx.plot(
            &LinePlot::new(
                "fig2_3b_cumulative_energy.png",
                "Cumulative energy, velocity POD (Fig. 2.3b)",
                "modes",
                "cumulative energy",
            )
            .series(Series::points(
                "energy",
                pts(&idx, cum.iter().take(n_show).copied()),
            )),
        )?;
        // pairs and symmetries (Eqs. 2.1–2.2): parity ⟨Φ_i, SΦ_i⟩, S the mirror about y = 0;
        // expected −1 for modes 1, 2, 5, 6 and +1 for modes 3, 4
        let n_sym = m.min(6);
        let expected = [-1.0, -1.0, 1.0, 1.0, -1.0, -1.0];
        let mut sym_defect = 0.0f64;
        let mut parity = Vec::new();
        for i in 0..n_sym {
            let p = vel.inner(&pod.modes[i], &mirror(&g, &pod.modes[i]));
            parity.push(p);
            sym_defect = sym_defect.max((p - expected[i]).abs());
        }
        let pair_ratio = (0..n_sym / 2)
            .map(|p| pod.eigenvalues[2 * p + 1] / pod.eigenvalues[2 * p])
            .fold(1.0, f64::min);
        ctx.record(
            "mode_symmetry_defect",
            sym_defect,
            Some(0.0),
            "-",
            "Eqs. 2.1-2.2: max_i |<Phi_i, S Phi_i> - (-1, -1, +1, +1, -1, -1)_i|, modes 1-6",
        )?;
        ctx.record(
            "mode_pair_energy_ratio_min",
            pair_ratio,
            Some(1.0),
            "-",
            "Fig. 2.3: modes in pairs, min lambda_2k/lambda_2k-1 over the first 3 pairs",
        )?;
        ctx.note(format!(
            "velocity mode parities (Eqs. 2.1-2.2): {parity:.4?}"
        ));
        // Figures 2.4–2.5: φ^u and φ^v of modes 1–6 on a Cartesian window
        let (nx, ny, xr, yr) = (141usize, 61usize, (-2.0, 12.0), (-3.0, 3.0));
        let xs: Vec<f64> = (0..nx)
            .map(|i| xr.0 + (xr.1 - xr.0) * i as f64 / (nx - 1) as f64)
            .collect();
        let ys: Vec<f64> = (0..ny)
            .map(|j| yr.0 + (yr.1 - yr.0) * j as f64 / (ny - 1) as f64)
            .collect();
        let circle: Vec<(f64, f64)> = (0..=64)
            .map(|k| {
                let a = TAU * k as f64 / 64.0;
                (0.5 * a.cos(), 0.5 * a.sin())
            })
            .collect();
        for (comp, fig, name) in [(0usize, "fig2_4", "u"), (1, "fig2_5", "v")] {
            let mut rows = Vec::with_capacity(nx * ny);
            let mut per_mode: Vec<Vec<f64>> = vec![Vec::with_capacity(nx * ny); n_sym];
            for &y in &ys {
                for &x in &xs {
                    let mut row = vec![x, y];
                    for (i, pm) in per_mode.iter_mut().enumerate() {
                        let f = &pod.modes[i][comp * n..(comp + 1) * n];
                        let v = sample(&g, f, x, y);
                        pm.push(v);
                        row.push(if v.is_finite() { v } else { 0.0 });
                    }
                    rows.push(row);
                }
            }
            let mut header = vec!["x".to_string(), "y".to_string()];
            header.extend((1..=n_sym).map(|i| format!("phi{i}_{name}")));
            let hdr: Vec<&str> = header.iter().map(|s| s.as_str()).collect();
            ctx.write_csv(&format!("{fig}_modes_{name}.csv"), &hdr, &rows)?;
            for (i, values) in per_mode.into_iter().enumerate() {
                ctx.plot_field(&FieldPlot {
                    file: format!("{fig}_mode{}_{name}.png", i + 1),
                    title: format!(
                        "phi_{}^{name} (Fig. {})",
                        i + 1,
                        if comp == 0 { "2.4" } else { "2.5" }
                    ),
                    x_label: "x/D".into(),
                    y_label: "y/D".into(),
                    x_range: xr,
                    y_range: yr,
                    nx,
                    ny,
                    values,
                    limits: None,
                    overlays: vec![circle.clone()],
                })?;
            }
        }

        // ---- Galerkin ROM vs projected snapshots (Eq. 2.6), Figure 2.6 ----
        // The study's ROM: Galerkin projection of the CFD's own discrete vorticity equation
        // (rom_pod::vorticity: same stencils, no pressure term, no data fitted). Eq. 2.5 as
        // printed, with rom-pod's primitive-variable operators, is kept as `*_primitive`.
        let vort = s.read_vorticity().map_err(StudyError::model)?;
        let (vmean, vmodes, poisson_defect) =
            pod_vorticity_fields(&ops, &pod, &vort).map_err(StudyError::model)?;
        drop(vort);
        ctx.record(
            "vorticity_poisson_defect",
            poisson_defect,
            None,
            "-",
            "max relative defect of the 5-point Poisson equation for the mean and mode (omega, psi) (round-off: the data follow the CFD's discretisation)",
        )?;
        if poisson_defect > 1e-8 {
            ctx.note(format!(
                "vorticity_poisson_defect = {poisson_defect:.1e}: the snapshots do not follow the \
                 vorticity-streamfunction discretisation of cfd-cylinder, so the vorticity-form \
                 ROM is not an exact projection for them; compare with the *_primitive keys"
            ));
        }
        let rom = GalerkinRom::assemble_vorticity(&ops, &vmean, &vmodes, re)
            .map_err(StudyError::model)?;
        drop((vmean, vmodes));
        let rom_prim = GalerkinRom::assemble(&ops, &s.weights, &pod.mean, &pod.modes, re)
            .map_err(StudyError::model)?;
        let proj = &pod.coefficients;
        let t_window = ts[ns - 1] - ts[0];
        let mean_r = proj.iter().map(|c| c[0].hypot(c[1])).sum::<f64>() / ns as f64;
        let mut portrait = |rom: &GalerkinRom,
                            suffix: &str,
                            what: &str|
         -> Result<Vec<Vec<f64>>, StudyError> {
            let q = rom
                .integrate(&proj[0], ts[0], cfg.rom_dt, &ts, |_| (0.0, 0.0))
                .map_err(StudyError::model)?;
            let (phase_err, drift) = portrait_metrics(&q, proj);
            ctx.record(
                &format!("rom_phase_err{suffix}"),
                phase_err,
                None,
                "-",
                &format!("Fig. 2.6; issue: <= 0.05. max_t |r_ROM - r_proj| / mean r_proj in the (q1, q2) plane, {what}"),
            )?;
            ctx.record(
                &format!("rom_phase_drift{suffix}"),
                drift,
                Some(0.0),
                "rad",
                &format!(
                    "arg(q1 + i q2): ROM minus projection at the end of the snapshot window, {what}"
                ),
            )?;
            match long_run(
                rom,
                &proj[0],
                ts[0],
                cfg.long_run_windows * t_window,
                cfg.rom_dt,
            ) {
                Some((f, r)) => {
                    ctx.record(
                        &format!("rom_frequency{suffix}"),
                        f,
                        Some(st.frequency),
                        "-",
                        &format!("q1 of a long ROM run vs the CFD Strouhal number, {what}"),
                    )?;
                    ctx.record(
                        &format!("rom_radius_long_ratio{suffix}"),
                        r / mean_r,
                        Some(1.0),
                        "-",
                        &format!("mean radius of a long ROM run / projected, {what}"),
                    )?;
                }
                None => ctx.note(format!(
                    "the long ROM run ({what}) diverged or did not oscillate"
                )),
            }
            Ok(q)
        };
        let q_rom = portrait(&rom, "", VORT_ROM)?;
        let q_prim = portrait(&rom_prim, "_primitive", PRIM_ROM)?;
        // labelled remedy: modal eddy viscosity from the energy balance on the projected trajectory
        let zeros = vec![(0.0, 0.0); ns];
        let mut rom_ev = rom_prim.clone();
        rom_ev
            .calibrate_modal_eddy_viscosity(&ts, proj, &zeros)
            .map_err(StudyError::model)?;
        let q_ev = rom_ev
            .integrate(&proj[0], ts[0], cfg.rom_dt, &ts, |_| (0.0, 0.0))
            .map_err(StudyError::model)?;
        let (phase_err_ev, drift_ev) = portrait_metrics(&q_ev, proj);
        ctx.record(
            "rom_phase_err_eddy_viscosity",
            phase_err_ev,
            None,
            "-",
            "as rom_phase_err, with a calibrated modal eddy viscosity (not in the dissertation)",
        )?;
        ctx.record(
            "rom_phase_drift_eddy_viscosity",
            drift_ev,
            Some(0.0),
            "rad",
            "as rom_phase_drift, calibrated closure",
        )?;
        if let Some((_, r)) = long_run(
            &rom_ev,
            &proj[0],
            ts[0],
            cfg.long_run_windows * t_window,
            cfg.rom_dt,
        ) {
            ctx.record(
                "rom_radius_long_ratio_eddy_viscosity",
                r / mean_r,
                Some(1.0),
                "-",
                "long calibrated-ROM run / projected",
            )?;
        }
        ctx.note(format!(
            "modal eddy viscosities (calibrated closure): {:?}",
            rom_ev
                .eddy_viscosity
                .iter()
                .map(|x| format!("{x:.2e}"))
                .collect::<Vec<_>>()
        ));
        // second labelled remedy: least-squares calibration of the linear term against dq̃/dt
        let mut rom_cal = rom_prim.clone();
        rom_cal
            .calibrate_linear_term(&ts, proj, &zeros)
            .map_err(StudyError::model)?;
        let q_cal = rom_cal
            .integrate(&proj[0], ts[0], cfg.rom_dt, &ts, |_| (0.0, 0.0))
            .map_err(StudyError::model)?;
        let (phase_err_cal, drift_cal) = portrait_metrics(&q_cal, proj);
        let cal_src = "calibrated linear term (least squares vs dq/dt; not in the dissertation)";
        ctx.record(
            "rom_phase_err_calibrated",
            phase_err_cal,
            None,
            "-",
            &format!("as rom_phase_err, {cal_src}"),
        )?;
        ctx.record(
            "rom_phase_drift_calibrated",
            drift_cal,
            Some(0.0),
            "rad",
            &format!("as rom_phase_drift, {cal_src}"),
        )?;
        if let Some((f, r)) = long_run(
            &rom_cal,
            &proj[0],
            ts[0],
            cfg.long_run_windows * t_window,
            cfg.rom_dt,
        ) {
            ctx.record(
                "rom_frequency_calibrated",
                f,
                Some(st.frequency),
                "-",
                &format!("long run, {cal_src}"),
            )?;
            ctx.record(
                "rom_radius_long_ratio_calibrated",
                r / mean_r,
                Some(1.0),
                "-",
                &format!("long run / projected, {cal_src}"),
            )?;
        }
        ctx.write_csv(
            "fig2_6_phase_portrait.csv",
            &[
                "t",
                "q1_proj",
                "q2_proj",
                "q1_rom",
                "q2_rom",
                "q1_rom_primitive",
                "q2_rom_primitive",
                "q1_rom_eddy",
                "q2_rom_eddy",
                "q1_rom_calibrated",
                "q2_rom_calibrated",
            ],
            &(0..ns)
                .map(|k| {
                    vec![
                        ts[k],
                        proj[k][0],
                        proj[k][1],
                        q_rom[k][0],
                        q_rom[k][1],
                        q_prim[k][0],
                        q_prim[k][1],
                        q_ev[k][0],
                        q_ev[k][1],
                        q_cal[k][0],
                        q_cal[k][1],
                    ]
                })
                .collect::<Vec<_>>(),
        )?;
        let fine: Vec<f64> = {
            let nf = ((t_window / cfg.rom_dt).round() as usize).max(ns);
            (0..=nf)
                .map(|k| ts[0] + t_window * k as f64 / nf as f64)
                .collect()
        };
        let q_fine = rom
            .integrate(&proj[0], ts[0], cfg.rom_dt, &fine, |_| (0.0, 0.0))
            .map_err(StudyError::model)?;
        let q_fine_prim = rom_prim
            .integrate(&proj[0], ts[0], cfg.rom_dt, &fine, |_| (0.0, 0.0))
            .map_err(StudyError::model)?;
        let q_fine_ev = rom_ev
            .integrate(&proj[0], ts[0], cfg.rom_dt, &fine, |_| (0.0, 0.0))
            .map_err(StudyError::model)?;
        let q_fine_cal = rom_cal
            .integrate(&proj[0], ts[0], cfg.rom_dt, &fine, |_| (0.0, 0.0))
            .map_err(StudyError::model)?;
        ctx.plot(
            &LinePlot::new(
                "fig2_6_phase_portrait.png",
                "Phase portrait (q1, q2): ROM vs projected snapshots (Fig. 2.6)",
                "q1",
                "q2",
            )
            .series(Series::line(
                "ROM (discrete vorticity equation)",
                q_fine.iter().map(|c| (c[0], c[1])).collect(),
            ))
            .series(Series::dashed(
                "Eq. 2.5 as printed (primitive operators)",
                q_fine_prim.iter().map(|c| (c[0], c[1])).collect(),
            ))
            .series(Series::dashed(
                "Eq. 2.5 + modal eddy viscosity",
                q_fine_ev.iter().map(|c| (c[0], c[1])).collect(),
            ))
            .series(Series::dashed(
                "Eq. 2.5 + calibrated linear term",
                q_fine_cal.iter().map(|c| (c[0], c[1])).collect(),
            ))
            .series(Series::points(
                "snapshots (Eq. 2.6)",
                proj.iter().map(|c| (c[0], c[1])).collect(),
            ))
            .equal_axes(),
        )?;

        // ---- surface-pressure POD (Section 2.1.6, Figures 2.7–2.8) ----
        let na = cfg.n_pressure_modes;
        let pset = s.surface_pressure_set().map_err(StudyError::model)?;
        let pp = Pod::method_of_snapshots(&pset, na).map_err(StudyError::model)?;
        let pfrac = pp.energy_fractions();
        let pcum = pp.cumulative_energy();
        ctx.record(
            "pressure_mode1_energy",
            pcum[0],
            Some(0.85),
            "-",
            "Figure 2.7 (first pressure mode > 85 %)",
        )?;
        let psv = pp.singular_values();
        ctx.write_csv(
            "fig2_7_pressure_singular_values.csv",
            &[
                "mode",
                "sigma_over_sigma1",
                "energy_fraction",
                "cumulative_energy",
            ],
            &(0..n_show)
                .map(|i| vec![(i + 1) as f64, psv[i] / psv[0], pfrac[i], pcum[i]])
                .collect::<Vec<_>>(),
        )?;
        ctx.plot(
            &LinePlot::new(
                "fig2_7_pressure_energy.png",
                "Pressure POD: sigma_i/sigma_1 and cumulative energy (Fig. 2.7)",
                "mode",
                "",
            )
            .series(Series::points(
                "sigma_i/sigma_1",
                pts(&idx, (0..n_show).map(|i| (psv[i] / psv[0]).max(1e-16))),
            ))
            .series(Series::points(
                "cumulative energy",
                pts(&idx, pcum.iter().take(n_show).copied()),
            ))
            .log_y(),
        )?;
        let theta_deg: Vec<f64> = s.theta.iter().map(|t| t.to_degrees()).collect();
        let n5 = na.min(5);
        let mut hdr = vec!["theta_deg".to_string(), "cp_mean".to_string()];
        hdr.extend((1..=n5).map(|i| format!("psi{i}")));
        let hdr_s: Vec<&str> = hdr.iter().map(|x| x.as_str()).collect();
        ctx.write_csv(
            "fig2_8_pressure_modes.csv",
            &hdr_s,
            &(0..s.theta.len())
                .map(|j| {
                    let mut r = vec![theta_deg[j], pp.mean[j]];
                    r.extend((0..n5).map(|i| pp.modes[i][j]));
                    r
                })
                .collect::<Vec<_>>(),
        )?;
        let mut fig8 = LinePlot::new(
            "fig2_8_pressure_modes.png",
            "Mean C_p and pressure POD modes on the surface (Fig. 2.8); theta from the base point",
            "theta (deg)",
            "",
        )
        .series(Series::line(
            "mean C_p",
            pts(&theta_deg, pp.mean.iter().copied()),
        ));
        for i in 0..n5 {
            fig8 = fig8.series(Series::dashed(
                format!("Psi_{}", i + 1),
                pts(&theta_deg, pp.modes[i].iter().copied()),
            ));
        }
        ctx.plot(&fig8)?;

        // ---- force weights (Eqs. 2.10–2.12), Table 2.1 ----
        let (cf_mean, cf_modes) = pod
            .associated_field("wall_shear.npy", &s.cf)
            .map_err(StudyError::model)?;
        let w = ForceWeights::new(&s.theta, &pp.mean, &pp.modes, &cf_mean, &cf_modes)
            .map_err(StudyError::model)?;
        ctx.record("lp0", w.lift_pressure[0], Some(0.0), "-", TABLE_2_1)?;
        ctx.record("dp0", w.drag_pressure[0], Some(1.0146), "-", TABLE_2_1)?;
        let t21 = "Table 2.1 (depends on the unstated mode normalisation and sign)";
        let at = |v: &[f64], i: usize| v.get(i).copied().unwrap_or(f64::NAN);
        if na >= 4 {
            ctx.record("lp1", at(&w.lift_pressure, 1), Some(-0.314), "-", t21)?;
            ctx.record("lp2", at(&w.lift_pressure, 2), Some(-0.210), "-", t21)?;
            ctx.record("dp3", at(&w.drag_pressure, 3), Some(0.0750), "-", t21)?;
            ctx.record("dp4", at(&w.drag_pressure, 4), Some(0.1315), "-", t21)?;
        }
        let n6 = na.min(6).min(m);
        ctx.write_csv(
            "table2_1_force_weights.csv",
            &["i", "L_p", "D_p", "L_v", "D_v"],
            &(0..=n6)
                .map(|i| {
                    vec![
                        i as f64,
                        w.lift_pressure[i],
                        w.drag_pressure[i],
                        w.lift_viscous[i],
                        w.drag_viscous[i],
                    ]
                })
                .collect::<Vec<_>>(),
        )?;

        // ---- LSE (Eq. 2.8, Section 2.1.7), Figure 2.9; loads by Eq. 2.11, Figure 2.10 ----
        let lse = StochasticEstimator::fit(proj, &pp.coefficients, cfg.quadratic_estimator)
            .map_err(StudyError::model)?;
        let a_proj_lse: Vec<Vec<f64>> = proj
            .iter()
            .map(|q| lse.estimate(q))
            .collect::<Result<_, _>>()
            .map_err(StudyError::model)?;
        let a_rom_lse: Vec<Vec<f64>> = q_rom
            .iter()
            .map(|q| lse.estimate(q))
            .collect::<Result<_, _>>()
            .map_err(StudyError::model)?;
        let n4 = na.min(4);
        let mut hdr = vec!["t".to_string()];
        for i in 1..=n4 {
            hdr.push(format!("a{i}_proj"));
            hdr.push(format!("a{i}_lse"));
        }
        let hdr_s: Vec<&str> = hdr.iter().map(|x| x.as_str()).collect();
        ctx.write_csv(
            "fig2_9_lse.csv",
            &hdr_s,
            &(0..ns)
                .map(|k| {
                    let mut r = vec![ts[k]];
                    for i in 0..n4 {
                        r.push(pp.coefficients[k][i]);
                        r.push(a_proj_lse[k][i]);
                    }
                    r
                })
                .collect::<Vec<_>>(),
        )?;
        let mut fig9 = LinePlot::new(
            "fig2_9_lse.png",
            "Pressure POD coefficients: projection vs LSE (Fig. 2.9)",
            "t U/D",
            "a_i",
        );
        for i in 0..n4.min(2) {
            fig9 = fig9
                .series(Series::points(
                    format!("a_{} projected (Eq. 2.9)", i + 1),
                    pts(&ts, pp.coefficients.iter().map(|c| c[i])),
                ))
                .series(Series::line(
                    format!("a_{} LSE", i + 1),
                    pts(&ts, a_proj_lse.iter().map(|c| c[i])),
                ));
        }
        ctx.plot(&fig9)?;
        let cfd: Vec<(f64, f64)> = ts.iter().map(|&t| s.loads_at(t)).collect();
        let (cl_cfd, cd_cfd): (Vec<f64>, Vec<f64>) = cfd.iter().copied().unzip();
        let rec = |a: &[Vec<f64>], q: &[Vec<f64>]| -> (Vec<f64>, Vec<f64>) {
            a.iter()
                .zip(q)
                .map(|(a, q)| reconstruct_loads(&w, a, q))
                .unzip()
        };
        let (cl_p, cd_p) = rec(&a_proj_lse, proj);
        let (cl_r, cd_r) = rec(&a_rom_lse, &q_rom);
        let a_prim_lse: Vec<Vec<f64>> = q_prim
            .iter()
            .map(|q| lse.estimate(q))
            .collect::<Result<_, _>>()
            .map_err(StudyError::model)?;
        let (cl_pr, cd_pr) = rec(&a_prim_lse, &q_prim);
        let a_cal_lse: Vec<Vec<f64>> = q_cal
            .iter()
            .map(|q| lse.estimate(q))
            .collect::<Result<_, _>>()
            .map_err(StudyError::model)?;
        let (cl_c, cd_c) = rec(&a_cal_lse, &q_cal);
        let src = "Fig. 2.10; issue: <= 0.05. RMS error / RMS CFD fluctuation at the snapshots";
        ctx.record(
            "cl_rms_err_rel",
            rms_rel(&cl_p, &cl_cfd),
            None,
            "-",
            &format!("{src}; q projected (Eq. 2.6), a by LSE"),
        )?;
        ctx.record(
            "cd_rms_err_rel",
            rms_rel(&cd_p, &cd_cfd),
            None,
            "-",
            &format!("{src}; q projected (Eq. 2.6), a by LSE"),
        )?;
        ctx.record(
            "cl_rms_err_rel_rom",
            rms_rel(&cl_r, &cl_cfd),
            None,
            "-",
            &format!("{src}; q from the ROM ({VORT_ROM}), a by LSE"),
        )?;
        ctx.record(
            "cd_rms_err_rel_rom",
            rms_rel(&cd_r, &cd_cfd),
            None,
            "-",
            &format!("{src}; q from the ROM ({VORT_ROM}), a by LSE"),
        )?;
        ctx.record(
            "cl_rms_err_rel_rom_primitive",
            rms_rel(&cl_pr, &cl_cfd),
            None,
            "-",
            &format!("{src}; q from {PRIM_ROM}, a by LSE"),
        )?;
        ctx.record(
            "cd_rms_err_rel_rom_primitive",
            rms_rel(&cd_pr, &cd_cfd),
            None,
            "-",
            &format!("{src}; q from {PRIM_ROM}, a by LSE"),
        )?;
        ctx.record(
            "cl_rms_err_rel_rom_calibrated",
            rms_rel(&cl_c, &cl_cfd),
            None,
            "-",
            &format!("{src}; q from the ROM with the calibrated linear term, a by LSE"),
        )?;
        ctx.record(
            "cd_rms_err_rel_rom_calibrated",
            rms_rel(&cd_c, &cd_cfd),
            None,
            "-",
            &format!("{src}; q from the ROM with the calibrated linear term, a by LSE"),
        )?;
        ctx.write_csv(
            "fig2_10_loads.csv",
            &[
                "t",
                "cl_cfd",
                "cd_cfd",
                "cl_pod_lse",
                "cd_pod_lse",
                "cl_rom_lse",
                "cd_rom_lse",
                "cl_rom_calibrated_lse",
                "cd_rom_calibrated_lse",
            ],
            &(0..ns)
                .map(|k| {
                    vec![
                        ts[k], cl_cfd[k], cd_cfd[k], cl_p[k], cd_p[k], cl_r[k], cd_r[k], cl_c[k],
                        cd_c[k],
                    ]
                })
                .collect::<Vec<_>>(),
        )?;
        let every = (lt.len() / 2000).max(1);
        let lt_s: Vec<f64> = lt.iter().step_by(every).copied().collect();
        for (file, title, yl, cfd_y, p_y, r_y, c_y) in [
            (
                "fig2_10a_lift.png",
                "Lift: Eq. 2.11 vs CFD (Fig. 2.10a)",
                "C_L",
                &lcl,
                &cl_p,
                &cl_r,
                &cl_c,
            ),
            (
                "fig2_10b_drag.png",
                "Drag: Eq. 2.11 vs CFD (Fig. 2.10b)",
                "C_D",
                &lcd,
                &cd_p,
                &cd_r,
                &cd_c,
            ),
        ] {
            ctx.plot(
                &LinePlot::new(file, title, "t U/D", yl)
                    .series(Series::line(
                        "CFD",
                        pts(&lt_s, cfd_y.iter().step_by(every).copied()),
                    ))
                    .series(Series::points(
                        "POD + LSE (q projected)",
                        pts(&ts, p_y.iter().copied()),
                    ))
                    .series(Series::dashed("ROM + LSE", pts(&ts, r_y.iter().copied())))
                    .series(Series::dashed(
                        "ROM, calibrated linear term + LSE",
                        pts(&ts, c_y.iter().copied()),
                    )),
            )?;
        }

        // ---- pulsating inflow (Section 2.1.9, Eqs. 2.13–2.14), Figures 2.11–2.12 ----
        drop(vel); // only one velocity snapshot matrix in memory at a time
        pulsating(
            cfg,
            ctx,
            &puls_dir,
            &s,
            &pod,
            [&rom, &rom_prim, &rom_cal],
            &cf_mean,
            &cf_modes,
        )?;
        Ok(())
    }
}

/// The unsteady-inflow part on the steady basis.
#[allow(clippy::too_many_arguments)]
fn pulsating(
    cfg: &CylinderPodConfig,
    ctx: &mut RunContext,
    dir: &Path,
    steady: &CylinderSnapshots,
    pod: &Pod,
    [rom, rom_prim, rom_cal]: [&GalerkinRom; 3],
    cf_mean: &[f64],
    cf_modes: &[Vec<f64>],
) -> Result<(), StudyError> {
    let mut p = CylinderSnapshots::load(dir).map_err(StudyError::model)?;
    let (gs, gp) = (&steady.description.grid, &p.description.grid);
    if gs.n_r != gp.n_r || gs.n_theta != gp.n_theta || (gs.dxi - gp.dxi).abs() > 1e-12 * gs.dxi {
        return Err(StudyError::Model(format!(
            "{}: grid {} x {} (dxi {}) differs from the steady set's {} x {} (dxi {}); the steady basis \
             of Eq. 2.13 needs the same grid",
            dir.join("description.json").display(),
            gp.n_r,
            gp.n_theta,
            gp.dxi,
            gs.n_r,
            gs.n_theta,
            gs.dxi
        )));
    }
    let ns = p.n_snapshots();
    let m = pod.n_modes();
    if cfg.n_pressure_modes >= ns {
        return Err(StudyError::Config(ConfigError::new(
            "n_pressure_modes",
            format!(
                "{}: must be below the {ns} snapshots of {}",
                cfg.n_pressure_modes,
                dir.display()
            ),
        )));
    }
    let ts = p.time.clone();
    let gam: Vec<(f64, f64)> = ts.iter().map(|&t| p.inflow_perturbation(t)).collect();
    let vel = p.take_velocity_set().map_err(StudyError::model)?;
    // Eq. 2.13 projection: q̃_k = ⟨Φ_k, u − ū(1 + γ)⟩
    let proj: Vec<Vec<f64>> = (0..ns)
        .map(|k| {
            let f: Vec<f64> = vel
                .snapshot(k)
                .iter()
                .zip(&pod.mean)
                .map(|(u, mu)| u - gam[k].0 * mu)
                .collect();
            pod.project(&f)
        })
        .collect::<Result<_, _>>()
        .map_err(StudyError::model)?;
    let inflow = p.description.inflow;
    let forcing = |t: f64| rom_pod::cylinder::inflow_perturbation(&inflow, t);
    let q_rom = rom
        .integrate(&proj[0], ts[0], cfg.rom_dt, &ts, forcing)
        .map_err(StudyError::model)?;
    let q_prim = rom_prim
        .integrate(&proj[0], ts[0], cfg.rom_dt, &ts, forcing)
        .map_err(StudyError::model)?;
    // the steady-calibrated ROM (linear term fitted on the steady set only) under Eq. 2.14
    let q_cal = rom_cal
        .integrate(&proj[0], ts[0], cfg.rom_dt, &ts, forcing)
        .map_err(StudyError::model)?;
    // probe velocity (Figure 2.11)
    let ops = p.operators().map_err(StudyError::model)?;
    let pn = ops.nearest_node(cfg.probe[0], cfg.probe[1]);
    let (px, py) = ops.node(pn);
    let probe = |q: &[f64], g: f64| -> f64 {
        pod.mean[pn] * (1.0 + g) + (0..m).map(|i| q[i] * pod.modes[i][pn]).sum::<f64>()
    };
    let u_cfd: Vec<f64> = (0..ns).map(|k| vel.snapshot(k)[pn]).collect();
    let u_rom: Vec<f64> = (0..ns).map(|k| probe(&q_rom[k], gam[k].0)).collect();
    let u_proj: Vec<f64> = (0..ns).map(|k| probe(&proj[k], gam[k].0)).collect();
    let u_cal: Vec<f64> = (0..ns).map(|k| probe(&q_cal[k], gam[k].0)).collect();
    let u_prim: Vec<f64> = (0..ns).map(|k| probe(&q_prim[k], gam[k].0)).collect();
    let src =
        format!("Fig. 2.11: RMS error / RMS CFD fluctuation of u at the probe ({px:.3}, {py:.3})");
    ctx.record(
        "probe_rms_err_rel_pulsating",
        rms_rel(&u_rom, &u_cfd),
        None,
        "-",
        &format!("{src}; ROM ({VORT_ROM}) with the inflow terms of Eq. 2.14"),
    )?;
    ctx.record(
        "probe_rms_err_rel_pulsating_primitive",
        rms_rel(&u_prim, &u_cfd),
        None,
        "-",
        &format!("{src}; Eq. 2.14 as printed (primitive operators)"),
    )?;
    ctx.record(
        "probe_rms_err_rel_pulsating_calibrated",
        rms_rel(&u_cal, &u_cfd),
        None,
        "-",
        &format!("{src}; Eq. 2.14 with the linear term calibrated on the steady set"),
    )?;
    ctx.record(
        "probe_rms_err_rel_pulsating_projection",
        rms_rel(&u_proj, &u_cfd),
        None,
        "-",
        &format!("{src}; Eq. 2.13 with projected q (truncation floor)"),
    )?;
    let (phase_err_p, _) = portrait_metrics(&q_rom, &proj);
    ctx.record(
        "rom_phase_err_pulsating",
        phase_err_p,
        None,
        "-",
        &format!("as rom_phase_err, pulsating set, {VORT_ROM} with the inflow terms of Eq. 2.14"),
    )?;
    let (phase_err_pp, _) = portrait_metrics(&q_prim, &proj);
    ctx.record(
        "rom_phase_err_pulsating_primitive",
        phase_err_pp,
        None,
        "-",
        "as rom_phase_err, pulsating set, Eq. 2.14 as printed (primitive operators)",
    )?;
    ctx.write_csv(
        "fig2_11_probe.csv",
        &[
            "t",
            "gamma",
            "u_cfd",
            "u_rom",
            "u_rom_primitive",
            "u_rom_calibrated",
            "u_projected",
        ],
        &(0..ns)
            .map(|k| {
                vec![
                    ts[k], gam[k].0, u_cfd[k], u_rom[k], u_prim[k], u_cal[k], u_proj[k],
                ]
            })
            .collect::<Vec<_>>(),
    )?;
    ctx.plot(
        &LinePlot::new(
            "fig2_11_probe.png",
            "Streamwise velocity at the probe, pulsating inflow (Fig. 2.11)",
            "t U/D",
            "u/U",
        )
        .series(Series::points("CFD", pts(&ts, u_cfd.iter().copied())))
        .series(Series::line(
            "ROM (discrete vorticity equation + Eq. 2.14 terms)",
            pts(&ts, u_rom.iter().copied()),
        ))
        .series(Series::dashed(
            "Eq. 2.14 as printed",
            pts(&ts, u_prim.iter().copied()),
        ))
        .series(Series::dashed(
            "Eq. 2.13, projected q",
            pts(&ts, u_proj.iter().copied()),
        ))
        .series(Series::dashed(
            "ROM, calibrated linear term",
            pts(&ts, u_cal.iter().copied()),
        )),
    )?;
    // loads (Figure 2.12): unsteady pressure POD, LSE from (q, γ, γ̇), viscous part from the
    // steady basis: C_f = C̄_f^S (1 + γ) + Σ q_i C_f[Φ_i^S]
    let pp = Pod::method_of_snapshots(
        &p.surface_pressure_set().map_err(StudyError::model)?,
        cfg.n_pressure_modes,
    )
    .map_err(StudyError::model)?;
    let w = ForceWeights::new(&p.theta, &pp.mean, &pp.modes, cf_mean, cf_modes)
        .map_err(StudyError::model)?;
    let inputs = |q: &[Vec<f64>]| -> Vec<Vec<f64>> {
        q.iter()
            .zip(&gam)
            .map(|(q, g)| {
                let mut v = q.clone();
                v.push(g.0);
                v.push(g.1);
                v
            })
            .collect()
    };
    let lse = StochasticEstimator::fit(&inputs(&proj), &pp.coefficients, cfg.quadratic_estimator)
        .map_err(StudyError::model)?;
    let loads = |q: &[Vec<f64>]| -> Result<(Vec<f64>, Vec<f64>), StudyError> {
        let mut cl = Vec::with_capacity(ns);
        let mut cd = Vec::with_capacity(ns);
        for (k, x) in inputs(q).iter().enumerate() {
            let a = lse.estimate(x).map_err(StudyError::model)?;
            let (l, d) = reconstruct_loads(&w, &a, &q[k]);
            cl.push(l + gam[k].0 * w.lift_viscous[0]);
            cd.push(d + gam[k].0 * w.drag_viscous[0]);
        }
        Ok((cl, cd))
    };
    let (cl_r, cd_r) = loads(&q_rom)?;
    let (cl_c, cd_c) = loads(&q_cal)?;
    let (cl_pr, cd_pr) = loads(&q_prim)?;
    let (cl_p, cd_p) = loads(&proj)?;
    let cfd: Vec<(f64, f64)> = ts.iter().map(|&t| p.loads_at(t)).collect();
    let (cl_cfd, cd_cfd): (Vec<f64>, Vec<f64>) = cfd.iter().copied().unzip();
    let src = "Fig. 2.12: RMS error / RMS CFD fluctuation; unsteady pressure POD + LSE from (q, gamma, dgamma/dt)";
    ctx.record(
        "cl_rms_err_rel_pulsating",
        rms_rel(&cl_r, &cl_cfd),
        None,
        "-",
        &format!("{src}; q from the ROM ({VORT_ROM}, Eq. 2.14 terms)"),
    )?;
    ctx.record(
        "cd_rms_err_rel_pulsating",
        rms_rel(&cd_r, &cd_cfd),
        None,
        "-",
        &format!("{src}; q from the ROM ({VORT_ROM}, Eq. 2.14 terms)"),
    )?;
    ctx.record(
        "cl_rms_err_rel_pulsating_primitive",
        rms_rel(&cl_pr, &cl_cfd),
        None,
        "-",
        &format!("{src}; q from Eq. 2.14 as printed (primitive operators)"),
    )?;
    ctx.record(
        "cd_rms_err_rel_pulsating_primitive",
        rms_rel(&cd_pr, &cd_cfd),
        None,
        "-",
        &format!("{src}; q from Eq. 2.14 as printed (primitive operators)"),
    )?;
    ctx.record(
        "cl_rms_err_rel_pulsating_calibrated",
        rms_rel(&cl_c, &cl_cfd),
        None,
        "-",
        &format!("{src}; q from Eq. 2.14 with the steady-calibrated linear term"),
    )?;
    ctx.record(
        "cd_rms_err_rel_pulsating_calibrated",
        rms_rel(&cd_c, &cd_cfd),
        None,
        "-",
        &format!("{src}; q from Eq. 2.14 with the steady-calibrated linear term"),
    )?;
    ctx.record(
        "cl_rms_err_rel_pulsating_projection",
        rms_rel(&cl_p, &cl_cfd),
        None,
        "-",
        &format!("{src}; q projected"),
    )?;
    ctx.record(
        "cd_rms_err_rel_pulsating_projection",
        rms_rel(&cd_p, &cd_cfd),
        None,
        "-",
        &format!("{src}; q projected"),
    )?;
    ctx.write_csv(
        "fig2_12_loads_pulsating.csv",
        &[
            "t",
            "cl_cfd",
            "cd_cfd",
            "cl_rom",
            "cd_rom",
            "cl_projected",
            "cd_projected",
        ],
        &(0..ns)
            .map(|k| {
                vec![
                    ts[k], cl_cfd[k], cd_cfd[k], cl_r[k], cd_r[k], cl_p[k], cd_p[k],
                ]
            })
            .collect::<Vec<_>>(),
    )?;
    for (file, title, yl, c, r, pj) in [
        (
            "fig2_12a_lift_pulsating.png",
            "Lift, pulsating inflow: ROM vs CFD (Fig. 2.12a)",
            "C_L",
            &cl_cfd,
            &cl_r,
            &cl_p,
        ),
        (
            "fig2_12b_drag_pulsating.png",
            "Drag, pulsating inflow: ROM vs CFD (Fig. 2.12b)",
            "C_D",
            &cd_cfd,
            &cd_r,
            &cd_p,
        ),
    ] {
        ctx.plot(
            &LinePlot::new(file, title, "t U/D", yl)
                .series(Series::points("CFD", pts(&ts, c.iter().copied())))
                .series(Series::line(
                    "ROM (Eq. 2.14) + LSE",
                    pts(&ts, r.iter().copied()),
                ))
                .series(Series::dashed(
                    "projected q + LSE",
                    pts(&ts, pj.iter().copied()),
                )),
        )?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_snapshot_dirs_fall_back_to_the_sibling_cfd_output_only() {
        // `reproduce --out DIR` writes the CFD sets to DIR/ch2-cylinder-cfd/<set> and runs this
        // study with out = DIR/ch2-cylinder-pod: the default (cwd-relative) location must then
        // resolve to the sibling; an explicit path is never replaced.
        let root = std::env::temp_dir().join(format!("aerorom-pod-locate-{}", std::process::id()));
        let set = root.join("ch2-cylinder-cfd").join("steady");
        std::fs::create_dir_all(&set).unwrap();
        std::fs::write(set.join("description.json"), "{}").unwrap();
        let out = root.join("ch2-cylinder-pod");
        let d = CylinderPodConfig::default();
        let found = locate(&d.snapshot_dir, &d.snapshot_dir, &out, "steady");
        assert_eq!(PathBuf::from(&found), set);
        // no pulsating set next to it: the default stays (and is then reported as missing)
        let kept = locate(&d.pulsating_dir, &d.pulsating_dir, &out, "pulsating");
        assert_eq!(kept, d.pulsating_dir);
        let explicit = "/nonexistent/steady";
        assert_eq!(locate(explicit, &d.snapshot_dir, &out, "steady"), explicit);
        std::fs::remove_dir_all(&root).unwrap();
    }
}
