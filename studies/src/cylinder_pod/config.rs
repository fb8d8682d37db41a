//! Configuration of `ch2-cylinder-pod`.

use crate::prelude::*;

/// Coarse snapshot sets generated when a directory is missing (`generate_if_missing`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GenerateCase {
    /// Reynolds number (Section 2.1.1: 180).
    pub re: f64,
    /// Radial points.
    pub n_r: usize,
    /// Azimuthal points (even).
    pub n_theta: usize,
    /// Far-field radius R/D.
    pub r_far: f64,
    /// Time step (D/U∞).
    pub dt: f64,
    /// Steady inflow: time from the impulsive start to the first snapshot.
    pub t_transient: f64,
    /// Snapshots per set.
    pub n_snapshots: usize,
    /// Snapshot spacing.
    pub snapshot_interval: f64,
    /// Pulsating set: settling time after the pulsation is switched on.
    pub t_settle: f64,
}

impl Default for GenerateCase {
    /// The coarse CI case (97 × 128 points, R = 30 D: the test grid of `cfd-cylinder`, whose
    /// Re = 180 shedding is checked there), 84 snapshots every 0.25 (≈ 4 shedding periods).
    fn default() -> Self {
        GenerateCase {
            re: 180.0,
            n_r: 97,
            n_theta: 128,
            r_far: 30.0,
            dt: 0.01,
            t_transient: 100.0,
            n_snapshots: 84,
            snapshot_interval: 0.25,
            t_settle: 20.0,
        }
    }
}

/// Parameters of `ch2-cylinder-pod`; the default is the dissertation case.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CylinderPodConfig {
    /// Steady-inflow snapshot directory (`ch2-cylinder-cfd` writes `<out>/steady`). The default
    /// `results/ch2-cylinder-cfd/steady`, when it holds no set, falls back to
    /// `<this study's out>/../ch2-cylinder-cfd/steady` (the layout of `reproduce --out DIR`).
    pub snapshot_dir: String,
    /// Pulsating-inflow snapshot directory; empty string: skip the unsteady-inflow part.
    pub pulsating_dir: String,
    /// Generate a missing set with [`GenerateCase`] (into `<out>/snapshots/`).
    pub generate_if_missing: bool,
    /// The coarse case used by `generate_if_missing`.
    pub generate: GenerateCase,
    /// Velocity POD modes in the ROM and in Eq. 2.11 (dissertation: 10).
    pub n_modes: usize,
    /// Surface-pressure POD modes (dissertation: 8).
    pub n_pressure_modes: usize,
    /// RK4 step of the ROM integration (D/U∞).
    pub rom_dt: f64,
    /// Length of the long ROM run used for the ROM frequency and limit-cycle radius, in units of
    /// the snapshot window.
    pub long_run_windows: f64,
    /// Probe point (x/D, y/D) for Figure 2.11 (the node nearest to it is used).
    pub probe: [f64; 2],
    /// Use the quadratic estimator (QSE) instead of LSE.
    pub quadratic_estimator: bool,
}

impl Default for CylinderPodConfig {
    fn default() -> Self {
        CylinderPodConfig {
            snapshot_dir: "results/ch2-cylinder-cfd/steady".into(),
            pulsating_dir: "results/ch2-cylinder-cfd/pulsating".into(),
            generate_if_missing: false,
            generate: GenerateCase::default(),
            n_modes: 10,
            n_pressure_modes: 8,
            rom_dt: 0.01,
            long_run_windows: 10.0,
            probe: [2.0, 0.5],
            quadratic_estimator: false,
        }
    }
}

impl CylinderPodConfig {
    /// `--quick`: generated coarse sets in `<out>/snapshots/` (directories that do not exist).
    pub fn quick() -> Self {
        CylinderPodConfig {
            snapshot_dir: String::new(),
            pulsating_dir: String::new(),
            generate_if_missing: true,
            long_run_windows: 4.0,
            ..Self::default()
        }
    }
}

impl Validate for CylinderPodConfig {
    fn validate(&self) -> Result<(), ConfigError> {
        check::int_range("n_modes", self.n_modes, 2, 200)?;
        check::int_range("n_pressure_modes", self.n_pressure_modes, 1, 200)?;
        check::in_range("rom_dt", self.rom_dt, 1e-5, 0.1)?;
        check::in_range("long_run_windows", self.long_run_windows, 1.0, 1000.0)?;
        check::finite("probe[0]", self.probe[0])?;
        check::finite("probe[1]", self.probe[1])?;
        let g = &self.generate;
        check::in_range("generate.re", g.re, 1.0, 1000.0)?;
        check::int_range("generate.n_r", g.n_r, cfd_cylinder::config::MIN_N_R, 4097)?;
        check::int_range(
            "generate.n_theta",
            g.n_theta,
            cfd_cylinder::config::MIN_N_THETA,
            8192,
        )?;
        if !g.n_theta.is_multiple_of(2) {
            return Err(ConfigError::new(
                "generate.n_theta",
                format!("{}: must be even", g.n_theta),
            ));
        }
        check::in_range("generate.r_far", g.r_far, 5.0, 1e4)?;
        check::positive("generate.dt", g.dt)?;
        check::positive("generate.t_transient", g.t_transient)?;
        check::int_range("generate.n_snapshots", g.n_snapshots, 3, 100_000)?;
        check::positive("generate.snapshot_interval", g.snapshot_interval)?;
        check::positive("generate.t_settle", g.t_settle)?;
        if self.n_modes >= g.n_snapshots && self.generate_if_missing {
            return Err(ConfigError::new(
                "n_modes",
                format!(
                    "{}: must be below generate.n_snapshots = {} (the mean removes one dimension)",
                    self.n_modes, g.n_snapshots
                ),
            ));
        }
        Ok(())
    }
}
