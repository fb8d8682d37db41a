//! Configuration of `ch5-morphing-opt`: the Table 5.1 wing, the printed boxes of Tables 5.3
//! and 5.6, the optimiser budgets and the robustness sample counts.
//!
//! Defaults are the dissertation case with the run design of `docs/chapter5-optimisation.md`
//! ("Design of the runs (fixed before running)"); `[quick]` lists what `--quick` reduces.

use serde::{Deserialize, Serialize};
use uvlm3d::morphing::{Mode, MorphingParametrisation, TimeLawFamily, VariableKind};

use crate::plumbing::{ConfigError, Validate, check};

/// The five optimisation cases of the issue, in the order they run.
pub const CASE_NAMES: [&str; 5] = ["case1", "trig8_naca83", "trig8_naca00", "case2", "case3"];

/// One optimisation case: summary-key name, camber, parametrisation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CaseSpec {
    /// Key prefix (`case1`, `trig8_naca83`, …).
    pub name: &'static str,
    /// NACA 83XX (`true`) or 00XX (`false`).
    pub cambered: bool,
    /// Modes and time law.
    pub parametrisation: MorphingParametrisation,
}

impl CaseSpec {
    /// The case called `name` with `breakpoints` spline breakpoints per mode.
    pub fn named(name: &str, breakpoints: usize) -> Option<Self> {
        let spline = |all: bool| {
            let mut p = if all {
                MorphingParametrisation::case_3()
            } else {
                MorphingParametrisation::case_2()
            };
            p.law = TimeLawFamily::PeriodicSpline { breakpoints };
            p
        };
        let (name, cambered, parametrisation) = match name {
            "case1" => ("case1", true, MorphingParametrisation::case_1()),
            "trig8_naca83" => (
                "trig8_naca83",
                true,
                MorphingParametrisation::trigonometric_all(),
            ),
            "trig8_naca00" => (
                "trig8_naca00",
                false,
                MorphingParametrisation::trigonometric_all(),
            ),
            "case2" => ("case2", true, spline(false)),
            "case3" => ("case3", true, spline(true)),
            _ => return None,
        };
        Some(Self {
            name,
            cambered,
            parametrisation,
        })
    }
}

/// The Table 5.1 wing and the resolution of one simulation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WingSettings {
    /// Chordwise panels.
    pub chordwise: usize,
    /// Spanwise panels per half wing.
    pub spanwise: usize,
    /// Time steps per flapping cycle.
    pub steps_per_cycle: usize,
    /// Cycles simulated; means over the last one.
    pub cycles: usize,
    /// Root angle of attack (deg): the 5° of `ch5-validation`'s Table 5.2 keys.
    pub alpha_deg: f64,
    /// Aspect ratio (Table 5.1 wing: 6).
    pub aspect_ratio: f64,
    /// Flapping amplitude `A_φ` (deg, Table 5.1: 45).
    pub flap_deg: f64,
    /// Reduced frequency `k` (Table 5.1: 0.1).
    pub k: f64,
    /// Load method: `"kj"` (Kutta–Joukowski, `ch5-validation`'s keys) or `"kp"`.
    pub load_method: String,
    /// Input power of `C̄_P` and η: `"flight"` (Eq. 5.21 with forward flight, the
    /// `ch5-validation` keys) or `"motion"`.
    pub power: String,
    /// Wake inside the optimisation loop: `"prescribed"` (default, for speed, as the issue
    /// allows) or `"free"`. Optima are always re-simulated with the free wake as well.
    pub optimisation_wake: String,
    /// Derivatives of GCMMA and SQP: `"finite-differences"` (the core's forward differences
    /// with `gcmma.fd_step`, `sqp.fd_step`; the committed run design) or `"adjoint"` (exact,
    /// one simulation and one adjoint sweep per gradient, `uvlm3d::sensitivity`).
    pub derivatives: String,
}

impl Default for WingSettings {
    fn default() -> Self {
        let c = uvlm3d::FlappingCase::table_5_1();
        Self {
            chordwise: c.chordwise,
            spanwise: c.spanwise,
            steps_per_cycle: c.steps_per_cycle,
            cycles: c.cycles,
            alpha_deg: c.alpha_deg,
            aspect_ratio: c.aspect_ratio,
            flap_deg: c.flap_deg,
            k: c.k,
            load_method: "kj".into(),
            power: "flight".into(),
            optimisation_wake: "prescribed".into(),
            derivatives: "finite-differences".into(),
        }
    }
}

impl WingSettings {
    fn validate(&self) -> Result<(), ConfigError> {
        check::int_range("wing.chordwise", self.chordwise, 1, 64)?;
        check::int_range("wing.spanwise", self.spanwise, 1, 200)?;
        check::int_range("wing.steps_per_cycle", self.steps_per_cycle, 8, 2000)?;
        check::int_range("wing.cycles", self.cycles, 1, 20)?;
        check::in_range("wing.alpha_deg", self.alpha_deg, -20.0, 20.0)?;
        check::in_range("wing.aspect_ratio", self.aspect_ratio, 0.5, 40.0)?;
        check::in_range("wing.flap_deg", self.flap_deg, 0.0, 80.0)?;
        check::in_range("wing.k", self.k, 1e-3, 5.0)?;
        one_of("wing.load_method", &self.load_method, &["kj", "kp"])?;
        one_of("wing.power", &self.power, &["flight", "motion"])?;
        one_of(
            "wing.optimisation_wake",
            &self.optimisation_wake,
            &["prescribed", "free"],
        )?;
        one_of(
            "wing.derivatives",
            &self.derivatives,
            &["finite-differences", "adjoint"],
        )
    }
}

fn one_of(field: &str, value: &str, allowed: &[&str]) -> Result<(), ConfigError> {
    if allowed.contains(&value) {
        Ok(())
    } else {
        Err(ConfigError::new(
            field,
            format!("must be one of {allowed:?}, got {value:?}"),
        ))
    }
}

/// Table 5.3 (trigonometric laws) as printed: amplitude ranges per mode, one phase range.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrigBounds {
    /// `A_β1` (deg): [0, 45].
    pub twist1_amplitude: [f64; 2],
    /// `A_β2` (deg): [0, 20].
    pub twist2_amplitude: [f64; 2],
    /// `A_γb1` (chords): [0, 0.7].
    pub bending1_amplitude: [f64; 2],
    /// `A_γb2` (chords): [0, 0.3].
    pub bending2_amplitude: [f64; 2],
    /// Every phase `ψ` (deg): [−180, 180].
    pub phase_deg: [f64; 2],
}

impl Default for TrigBounds {
    fn default() -> Self {
        Self {
            twist1_amplitude: [0.0, 45.0],
            twist2_amplitude: [0.0, 20.0],
            bending1_amplitude: [0.0, 0.7],
            bending2_amplitude: [0.0, 0.3],
            phase_deg: [-180.0, 180.0],
        }
    }
}

/// Table 5.6 (spline laws) as printed: one range per mode for every breakpoint value.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SplineBounds {
    /// Breakpoints per mode `m`, the repeated last one included (Section 5.5.4: 8).
    pub breakpoints: usize,
    /// `K_β1` (deg): [−45, 45].
    pub twist1: [f64; 2],
    /// `K_β2` (deg): [−20, 20].
    pub twist2: [f64; 2],
    /// `K_γb1` (chords): [−0.7, 0.7].
    pub bending1: [f64; 2],
    /// `K_γb2` (chords): [−0.3, 0.3].
    pub bending2: [f64; 2],
}

impl Default for SplineBounds {
    fn default() -> Self {
        Self {
            breakpoints: 8,
            twist1: [-45.0, 45.0],
            twist2: [-20.0, 20.0],
            bending1: [-0.7, 0.7],
            bending2: [-0.3, 0.3],
        }
    }
}

/// DIRECT (VTDIRECT stopping rules) on the exterior-penalty problem.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DirectSettings {
    /// Penalty parameters α_L = α_T (Section 5.5.1: 1000).
    pub penalty: f64,
    /// Evaluation budget per case.
    pub max_evaluations: usize,
    /// Iteration budget per case.
    pub max_iterations: usize,
    /// Minimal relative change of the best value ...
    pub min_relative_change: f64,
    /// ... over this many iterations.
    pub change_iterations: usize,
}

/// GCMMA on the constrained problem in unit-box coordinates.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GcmmaSettings {
    /// Outer-iteration cap per run.
    pub max_iterations: usize,
    /// KKT residual tolerance.
    pub kkt_tolerance: f64,
    /// Forward-difference step in unit-box coordinates (fraction of each variable's range).
    pub fd_step: f64,
    /// Conservativeness allowance (`optim_mma::MmaSettings::conservative_tolerance`).
    pub conservative_tolerance: f64,
    /// Starts besides the no-morphing point: deterministic points `0.25 + 0.5·LHS` of the
    /// unit box (Latin hypercube, seed `start_seed`).
    pub extra_starts: usize,
    /// Seed of the extra starts.
    pub start_seed: u64,
}

/// SQP (SLSQP, `fmincon`'s counterpart) on the constrained problem in unit-box coordinates,
/// from the no-morphing point and from DIRECT's optimum.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SqpSettings {
    /// Iteration cap per run.
    pub max_iterations: usize,
    /// Forward-difference step in unit-box coordinates.
    pub fd_step: f64,
}

/// Robustness sampling of Section 5.7 around each GCMMA optimum.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RobustSettings {
    /// Run the robustness study.
    pub enabled: bool,
    /// Half-width of the uniform perturbation, as a fraction of each variable's box range
    /// (0.05: ±5 % of `u_j − l_j`); perturbed points are clipped into the box.
    pub perturbation: f64,
    /// Samples per case (Figure 5.18: 200).
    pub samples: usize,
    /// Further sample counts for Case 3 (Table 5.9: 1000, 4000).
    pub case3_samples: Vec<usize>,
    /// Samples with only Case 3's first-mode variables perturbed (200).
    pub first_modes_samples: usize,
    /// "Near-optimal" band: within this fraction of the optimal η (1.5 %).
    pub band: f64,
    /// Latin-hypercube seed.
    pub seed: u64,
}

/// Figures and extra outputs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutputSettings {
    /// Re-simulate every optimum with the free wake and report it beside the prescribed one.
    pub free_wake_check: bool,
    /// Instants of the last cycle written as VTK (Figure 5.12) for each case's DIRECT and
    /// GCMMA optimum; 0 writes none.
    pub vtk_snapshots: usize,
}

/// Parameters of `ch5-morphing-opt`. `Default` is the dissertation case.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MorphingOptConfig {
    /// Cases to run, a subset of [`CASE_NAMES`] in any order.
    pub cases: Vec<String>,
    /// Wing and resolution.
    pub wing: WingSettings,
    /// Table 5.3.
    pub trig_bounds: TrigBounds,
    /// Table 5.6.
    pub spline_bounds: SplineBounds,
    /// DIRECT.
    pub direct: DirectSettings,
    /// GCMMA.
    pub gcmma: GcmmaSettings,
    /// SQP.
    pub sqp: SqpSettings,
    /// Robustness.
    pub robust: RobustSettings,
    /// Outputs.
    pub output: OutputSettings,
}

impl Default for MorphingOptConfig {
    fn default() -> Self {
        // Budgets: docs/chapter5-optimisation.md, "Design of the runs (fixed before running)".
        Self {
            cases: CASE_NAMES.iter().map(|s| s.to_string()).collect(),
            wing: WingSettings::default(),
            trig_bounds: TrigBounds::default(),
            spline_bounds: SplineBounds::default(),
            direct: DirectSettings {
                penalty: 1000.0,
                max_evaluations: 600,
                max_iterations: 100,
                min_relative_change: 1e-4,
                change_iterations: 10,
            },
            gcmma: GcmmaSettings {
                max_iterations: 10,
                kkt_tolerance: 1e-3,
                fd_step: 1e-3,
                conservative_tolerance: 1e-6,
                extra_starts: 2,
                start_seed: 5,
            },
            sqp: SqpSettings {
                max_iterations: 10,
                fd_step: 1e-3,
            },
            robust: RobustSettings {
                enabled: true,
                perturbation: 0.05,
                samples: 200,
                case3_samples: vec![1000, 4000],
                first_modes_samples: 200,
                band: 0.015,
                seed: 7,
            },
            output: OutputSettings {
                free_wake_check: true,
                vtk_snapshots: 8,
            },
        }
    }
}

impl MorphingOptConfig {
    /// The `--quick` configuration: coarser lattice and time step, smaller budgets and sample
    /// counts; every code path of the default run.
    pub fn quick() -> Self {
        let d = Self::default();
        Self {
            wing: WingSettings {
                chordwise: 2,
                spanwise: 4,
                steps_per_cycle: 16,
                cycles: 2,
                ..d.wing.clone()
            },
            direct: DirectSettings {
                max_evaluations: 60,
                max_iterations: 6,
                ..d.direct.clone()
            },
            gcmma: GcmmaSettings {
                max_iterations: 3,
                ..d.gcmma.clone()
            },
            sqp: SqpSettings {
                max_iterations: 3,
                ..d.sqp.clone()
            },
            robust: RobustSettings {
                samples: 20,
                case3_samples: vec![40, 80],
                first_modes_samples: 20,
                ..d.robust.clone()
            },
            ..d
        }
    }

    /// The cases to run, in configuration order.
    pub fn case_specs(&self) -> Vec<CaseSpec> {
        self.cases
            .iter()
            .filter_map(|c| CaseSpec::named(c, self.spline_bounds.breakpoints))
            .collect()
    }

    /// The box of `p` from Tables 5.3 / 5.6: `(lower, upper)` in design units.
    pub fn box_of(&self, p: &MorphingParametrisation) -> Result<(Vec<f64>, Vec<f64>), ConfigError> {
        let vars = p
            .variables()
            .map_err(|e| ConfigError::new("spline_bounds.breakpoints", e.to_string()))?;
        let (t, s) = (&self.trig_bounds, &self.spline_bounds);
        let range = |mode: Mode, kind: VariableKind| match kind {
            VariableKind::Phase => t.phase_deg,
            VariableKind::Amplitude => match mode {
                Mode::Twist1 => t.twist1_amplitude,
                Mode::Twist2 => t.twist2_amplitude,
                Mode::Bending1 => t.bending1_amplitude,
                Mode::Bending2 => t.bending2_amplitude,
            },
            VariableKind::Breakpoint(_) => match mode {
                Mode::Twist1 => s.twist1,
                Mode::Twist2 => s.twist2,
                Mode::Bending1 => s.bending1,
                Mode::Bending2 => s.bending2,
            },
        };
        Ok(vars
            .iter()
            .map(|v| {
                let [lo, hi] = range(v.mode, v.kind);
                (lo, hi)
            })
            .unzip())
    }
}

fn check_range(field: &str, r: [f64; 2]) -> Result<(), ConfigError> {
    check::ordered(field, r[0], r[1])
}

impl Validate for MorphingOptConfig {
    fn validate(&self) -> Result<(), ConfigError> {
        if self.cases.is_empty() {
            return Err(ConfigError::new("cases", "needs at least one case"));
        }
        for (k, c) in self.cases.iter().enumerate() {
            if !CASE_NAMES.contains(&c.as_str()) {
                return Err(ConfigError::new(
                    format!("cases[{k}]"),
                    format!("must be one of {CASE_NAMES:?}, got {c:?}"),
                ));
            }
            if self.cases[..k].contains(c) {
                return Err(ConfigError::new(
                    format!("cases[{k}]"),
                    format!("{c:?} is listed twice"),
                ));
            }
        }
        self.wing.validate()?;
        let t = &self.trig_bounds;
        check_range("trig_bounds.twist1_amplitude", t.twist1_amplitude)?;
        check_range("trig_bounds.twist2_amplitude", t.twist2_amplitude)?;
        check_range("trig_bounds.bending1_amplitude", t.bending1_amplitude)?;
        check_range("trig_bounds.bending2_amplitude", t.bending2_amplitude)?;
        check_range("trig_bounds.phase_deg", t.phase_deg)?;
        let s = &self.spline_bounds;
        TimeLawFamily::PeriodicSpline {
            breakpoints: s.breakpoints,
        }
        .per_mode()
        .map_err(|e| ConfigError::new("spline_bounds.breakpoints", e.to_string()))?;
        check::int_range("spline_bounds.breakpoints", s.breakpoints, 4, 64)?;
        check_range("spline_bounds.twist1", s.twist1)?;
        check_range("spline_bounds.twist2", s.twist2)?;
        check_range("spline_bounds.bending1", s.bending1)?;
        check_range("spline_bounds.bending2", s.bending2)?;
        self.check_physical_limits()?;
        let d = &self.direct;
        check::in_range("direct.penalty", d.penalty, 0.0, 1e9)?;
        check::int_range("direct.max_evaluations", d.max_evaluations, 10, 1_000_000)?;
        check::int_range("direct.max_iterations", d.max_iterations, 1, 100_000)?;
        check::in_range(
            "direct.min_relative_change",
            d.min_relative_change,
            0.0,
            1.0,
        )?;
        check::int_range("direct.change_iterations", d.change_iterations, 1, 10_000)?;
        let g = &self.gcmma;
        check::int_range("gcmma.max_iterations", g.max_iterations, 1, 10_000)?;
        check::in_range("gcmma.kkt_tolerance", g.kkt_tolerance, 0.0, 1e3)?;
        check::in_range("gcmma.fd_step", g.fd_step, 1e-8, 0.1)?;
        check::in_range(
            "gcmma.conservative_tolerance",
            g.conservative_tolerance,
            0.0,
            0.5,
        )?;
        check::int_range("gcmma.extra_starts", g.extra_starts, 0, 20)?;
        check::int_range("sqp.max_iterations", self.sqp.max_iterations, 1, 10_000)?;
        check::in_range("sqp.fd_step", self.sqp.fd_step, 1e-8, 0.1)?;
        let r = &self.robust;
        check::in_range("robust.perturbation", r.perturbation, 1e-6, 0.5)?;
        check::int_range("robust.samples", r.samples, 2, 100_000)?;
        for (k, &n) in r.case3_samples.iter().enumerate() {
            check::int_range(&format!("robust.case3_samples[{k}]"), n, 2, 100_000)?;
        }
        check::int_range(
            "robust.first_modes_samples",
            r.first_modes_samples,
            2,
            100_000,
        )?;
        check::in_range("robust.band", r.band, 0.0, 1.0)?;
        check::int_range(
            "output.vtk_snapshots",
            self.output.vtk_snapshots,
            0,
            self.wing.steps_per_cycle,
        )
    }
}

impl MorphingOptConfig {
    /// Every mode's range on its own must pass the morphing problem's physical limits
    /// (`MorphingParametrisation::check_bounds`: twist below 90°, bending slope below 1):
    /// checked mode by mode on a one-mode parametrisation, so a bound such as a twist of 90°
    /// or a bending amplitude whose slope alone reaches 1 is a named error before anything
    /// runs. A combination of modes that reaches a slope of 1 only in part of the box (Table
    /// 5.6's Case 3 box does: 1.13 at its worst corner, `uvlm3d::morphing` docs) is kept as
    /// printed; such designs are failed evaluations, and the study notes it.
    fn check_physical_limits(&self) -> Result<(), ConfigError> {
        let span = self.wing.aspect_ratio;
        for spec in CASE_NAMES
            .iter()
            .filter_map(|c| CaseSpec::named(c, self.spline_bounds.breakpoints))
        {
            for mode in spec.parametrisation.modes.used() {
                let key = match mode {
                    Mode::Twist1 => "twist1",
                    Mode::Twist2 => "twist2",
                    Mode::Bending1 => "bending1",
                    Mode::Bending2 => "bending2",
                };
                let field = match spec.parametrisation.law {
                    TimeLawFamily::Trigonometric => format!("trig_bounds.{key}_amplitude"),
                    TimeLawFamily::PeriodicSpline { .. } => format!("spline_bounds.{key}"),
                };
                let single = MorphingParametrisation {
                    modes: only(mode),
                    law: spec.parametrisation.law,
                };
                let (lo, hi) = self.box_of(&single)?;
                single
                    .check_bounds(span, &lo, &hi)
                    .map_err(|e| ConfigError::new(field, e.to_string()))?;
            }
        }
        Ok(())
    }
}

fn only(mode: Mode) -> uvlm3d::morphing::Modes {
    uvlm3d::morphing::Modes {
        twist1: mode == Mode::Twist1,
        twist2: mode == Mode::Twist2,
        bending1: mode == Mode::Bending1,
        bending2: mode == Mode::Bending2,
    }
}
