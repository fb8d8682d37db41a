//! Ready-made set-ups of Chapter 5: rectangular flapping / plunging / twisting wings driven by
//! reduced frequency, with cycle means of the last cycle.

use kinematics::morphing::ModeShape;
use kinematics::spline::{TimeLaw, frequency_from_reduced};
use kinematics::wing3d::{RootPitch, WingKinematics3d};

use crate::error::{Uvlm3dError, count, finite, positive};
use crate::geometry::{
    Camber, Collocation, LatticeSpec, Planform, Spacing, Symmetry, WingGeometry,
};
use crate::loads::{Coefficients, cycle_mean};
use crate::solver::{SimulationConfig, StepRecord, TrailingEdgeRow, UnsteadyVlm, WakeModel};
use uvlm_core::Core3d;

/// Chord of every [`FlappingCase`] wing: lengths are in chords, times in `c/U`.
const CHORD: f64 = 1.0;

/// A rectangular (or straight-tapered, swept) wing in forward flight with sinusoidal flapping (Eq. 5.26), plunging, and an
/// optional first twist mode `β₁(t) F₁` (Section 5.4.2). Angles in degrees; the reduced
/// frequency is `k = ωc/(2U)` with `ω` the angular frequency, shared by all motions.
#[derive(Debug, Clone, PartialEq)]
pub struct FlappingCase {
    /// Aspect ratio `b²/S = b/c̄` (> 0), `c̄` the mean chord (1).
    pub aspect_ratio: f64,
    /// Taper ratio `c_tip/c_root` of a straight-tapered planform (> 0; 1: rectangular). The
    /// mean chord stays 1 (root chord `2/(1 + λ)`), so the span, area and aspect ratio do not
    /// change with it.
    pub taper_ratio: f64,
    /// Leading-edge sweep angle (deg, |Λ| < 60; 0: unswept). The twist modes turn each section
    /// about the root leading edge's spanwise axis (`y`), as in Eq. 5.25, not about its own
    /// leading edge.
    pub sweep_le_deg: f64,
    /// Camber line.
    pub camber: Camber,
    /// Chordwise panels.
    pub chordwise: usize,
    /// Spanwise panels per half wing.
    pub spanwise: usize,
    /// Root angle of attack α (deg).
    pub alpha_deg: f64,
    /// Flapping amplitude `A_φ` (deg).
    pub flap_deg: f64,
    /// Plunge amplitude `A_γz` (in chords).
    pub plunge_chords: f64,
    /// Twist amplitude at the tip `A_β` of mode `F₁` (deg).
    pub twist_deg: f64,
    /// Twist phase `ψ_β` (deg) relative to the flapping.
    pub twist_phase_deg: f64,
    /// Reduced frequency `k` (> 0).
    pub k: f64,
    /// Time steps per cycle.
    pub steps_per_cycle: usize,
    /// Cycles simulated (means are over the last one).
    pub cycles: usize,
    /// Wake model.
    pub wake: WakeModel,
    /// Half wing with image or full wing.
    pub symmetry: Symmetry,
    /// Chordwise panel spacing.
    pub chordwise_spacing: Spacing,
    /// Where the root angle acts (printed stroke-plane tilt, or wing incidence).
    pub root_pitch: RootPitch,
    /// Core of the bound segments (`None`: [`SimulationConfig::new`]'s cut-off).
    pub bound_core: Option<Core3d>,
    /// Core of the wake segments (`None`: [`SimulationConfig::new`]'s Vatistas core).
    pub wake_core: Option<Core3d>,
    /// Placement of the trailing ring row (`None`: [`SimulationConfig::new`]'s
    /// [`TrailingEdgeRow::StepFraction`]`(0.25)`).
    pub trailing_edge_row: Option<TrailingEdgeRow>,
    /// Shed wake from the tip(s) as well ([`SimulationConfig::tip_shedding`]).
    pub tip_shedding: bool,
    /// Collocation rule ([`Collocation::RingCentroid`] by default; PteraSoftware's
    /// [`Collocation::PanelThreeQuarter`] for peer comparisons).
    pub collocation: Collocation,
}

/// Table 5.2 of the dissertation, NACA 83XX wing on the [`FlappingCase::table_5_1`] kinematics:
/// cycle means `[C̄_L, C̄_T, C̄_P, η]` (reference values for validation; the definitions behind
/// them are not stated, docs/chapter5-uvlm3d.md).
pub const TABLE_5_2_NACA83XX: [f64; 4] = [0.695, 0.033, 0.171, 0.191];
/// Table 5.2, NACA 00XX (flat plate): `[C̄_L, C̄_T, C̄_P, η]` as [`TABLE_5_2_NACA83XX`].
pub const TABLE_5_2_NACA00XX: [f64; 4] = [0.29, 0.0631, 0.131, 0.479];

impl FlappingCase {
    /// Table 5.1 baseline: AR 6, 6 × 20 panels per half, 45° flapping, k = 0.1, 40 steps per
    /// cycle, 3 cycles, flat plate at α = 5° (NOTES.md), free wake.
    pub fn table_5_1() -> Self {
        Self {
            aspect_ratio: 6.0,
            taper_ratio: 1.0,
            sweep_le_deg: 0.0,
            camber: Camber::Flat,
            chordwise: 6,
            spanwise: 20,
            alpha_deg: 5.0,
            flap_deg: 45.0,
            plunge_chords: 0.0,
            twist_deg: 0.0,
            twist_phase_deg: 0.0,
            k: 0.1,
            steps_per_cycle: 40,
            cycles: 3,
            wake: WakeModel::Free,
            symmetry: Symmetry::HalfWithImage,
            root_pitch: RootPitch::StrokePlane,
            chordwise_spacing: Spacing::Uniform,
            bound_core: None,
            wake_core: None,
            trailing_edge_row: None,
            tip_shedding: false,
            collocation: Collocation::RingCentroid,
        }
    }

    /// PteraSoftware 5.1's vortex cores (`_initialize_panel_vortices`, `_collapse_geometry`):
    /// a Scully-type core `h²/(h² + r_c²)` of radius 3 % of the mean chord on every bound and
    /// wake segment (its growth with wake age, Lamb–Oseen with Squire's eddy viscosity, is
    /// left out: it changes PteraSoftware's own C̄_L/C̄_T of issue 6's case by 0.3 %/0.1 %).
    pub fn with_ptera_cores(self) -> Self {
        let core = Some(Core3d::Scully { rc: 0.03 });
        Self {
            bound_core: core,
            wake_core: core,
            ..self
        }
    }

    /// Builds the solver (chord 1, `U = 1`, `ρ = 1`).
    pub fn build(&self) -> Result<UnsteadyVlm, Uvlm3dError> {
        self.build_with_modes(&[], &[])
    }

    /// Builds the solver with extra morphing modes (Eq. 5.28): `twist` laws in radians,
    /// `bending` laws in chords (= lengths, chord 1), each at the given mode shape of Eq. 5.29.
    /// They are added after the case's own first twist ([`Self::twist_deg`]); laws that are
    /// identically zero ([`TimeLaw::is_zero`]) are left out, so a zero law builds exactly
    /// [`Self::build`]'s solver. This is the one constructor of the solver:
    /// [`crate::morphing::MorphingProblem`] builds its designs through it.
    pub fn build_with_modes(
        &self,
        twist: &[(ModeShape, TimeLaw)],
        bending: &[(ModeShape, TimeLaw)],
    ) -> Result<UnsteadyVlm, Uvlm3dError> {
        let (geom, kin, cfg) = self.parts(twist, bending, false)?;
        UnsteadyVlm::new(geom, kin, cfg)
    }

    /// The geometry, kinematics (every mode kept, also identically zero ones, so that their
    /// parameters have derivatives) and configuration of the case with `twist` and
    /// `bending` modes, for the adjoint (`crate::sensitivity`). A zero mode changes no bit of
    /// the simulation (`R_y(0)` is the identity, a zero bending slope gives a zero
    /// length correction).
    pub(crate) fn parts_with_all_modes(
        &self,
        twist: &[(ModeShape, TimeLaw)],
        bending: &[(ModeShape, TimeLaw)],
    ) -> Result<(WingGeometry, WingKinematics3d, SimulationConfig), Uvlm3dError> {
        self.parts(twist, bending, true)
    }

    /// The validated case's geometry, kinematics (zero modes kept when `keep_zero`) and
    /// configuration.
    fn parts(
        &self,
        twist: &[(ModeShape, TimeLaw)],
        bending: &[(ModeShape, TimeLaw)],
        keep_zero: bool,
    ) -> Result<(WingGeometry, WingKinematics3d, SimulationConfig), Uvlm3dError> {
        self.validate()?;
        Ok((
            self.geometry()?,
            self.kinematics(twist, bending, keep_zero)?,
            self.config(),
        ))
    }

    /// The averaging window of the means: the last cycle of the run, `[t_N − T, t_N)`.
    pub(crate) fn mean_window(&self) -> (f64, f64) {
        let dt = self.config().dt;
        let n = self.steps_per_cycle * self.cycles;
        ((n - self.steps_per_cycle) as f64 * dt, n as f64 * dt)
    }

    fn validate(&self) -> Result<(), Uvlm3dError> {
        positive("aspect_ratio", self.aspect_ratio)?;
        positive("taper_ratio", self.taper_ratio)?;
        if !(self.sweep_le_deg.is_finite() && self.sweep_le_deg.abs() < 60.0) {
            return Err(Uvlm3dError::OutOfRange {
                field: "sweep_le_deg",
                value: self.sweep_le_deg,
                range: "(−60, 60)",
            });
        }
        positive("k", self.k)?;
        finite("alpha_deg", self.alpha_deg)?;
        finite("flap_deg", self.flap_deg)?;
        finite("plunge_chords", self.plunge_chords)?;
        finite("twist_deg", self.twist_deg)?;
        finite("twist_phase_deg", self.twist_phase_deg)?;
        count("steps_per_cycle", self.steps_per_cycle, 2)?;
        count("cycles", self.cycles, 1)?;
        Ok(())
    }

    fn geometry(&self) -> Result<WingGeometry, Uvlm3dError> {
        let semi = 0.5 * self.span();
        let plan = if self.taper_ratio == 1.0 && self.sweep_le_deg == 0.0 {
            Planform::rectangular(CHORD, semi)?
        } else {
            let root = 2.0 * CHORD / (1.0 + self.taper_ratio);
            Planform::swept_tapered(
                root,
                self.taper_ratio * root,
                semi,
                self.sweep_le_deg.to_radians(),
            )?
        };
        WingGeometry::new(
            &plan,
            self.camber,
            LatticeSpec {
                chordwise: self.chordwise,
                spanwise: self.spanwise,
                spacing: Spacing::Uniform,
                chordwise_spacing: self.chordwise_spacing,
                symmetry: self.symmetry,
                collocation: self.collocation,
            },
        )
    }

    /// Flapping and plunging of Eq. 5.26 (zero mean and phase, Table 5.1), the case's own
    /// first twist, then the extra modes of [`Self::build_with_modes`].
    fn kinematics(
        &self,
        twist: &[(ModeShape, TimeLaw)],
        bending: &[(ModeShape, TimeLaw)],
        keep_zero: bool,
    ) -> Result<WingKinematics3d, Uvlm3dError> {
        let f = self.frequency();
        let flap = TimeLaw::trig(0.0, self.flap_deg.to_radians(), f, 0.0)?;
        let plunge = TimeLaw::trig(0.0, self.plunge_chords * CHORD, f, 0.0)?;
        let mut kin =
            WingKinematics3d::new(self.span(), self.alpha_deg.to_radians(), flap, plunge)?
                .with_root_pitch(self.root_pitch);
        if self.twist_deg != 0.0 {
            kin = kin.with_twist(
                ModeShape::F1,
                TimeLaw::trig(
                    0.0,
                    self.twist_deg.to_radians(),
                    f,
                    self.twist_phase_deg.to_radians(),
                )?,
            );
        }
        for (shape, law) in twist.iter().filter(|(_, l)| keep_zero || !l.is_zero()) {
            kin = kin.with_twist(*shape, law.clone());
        }
        for (shape, law) in bending.iter().filter(|(_, l)| keep_zero || !l.is_zero()) {
            kin = kin.with_bending(*shape, law.clone());
        }
        Ok(kin)
    }

    fn config(&self) -> SimulationConfig {
        let dt = self.period() / self.steps_per_cycle as f64;
        let mut cfg = SimulationConfig::new(
            CHORD,
            self.chordwise,
            dt,
            self.steps_per_cycle * self.cycles,
        );
        cfg.wake = self.wake;
        if let Some(c) = self.bound_core {
            cfg.bound_core = c;
        }
        if let Some(c) = self.wake_core {
            cfg.wake_core = c;
        }
        if let Some(r) = self.trailing_edge_row {
            cfg.trailing_edge_row = r;
        }
        cfg.tip_shedding = self.tip_shedding;
        cfg
    }

    /// Full span `s = AR · c` (in chords).
    pub fn span(&self) -> f64 {
        self.aspect_ratio * CHORD
    }

    /// Frequency `f` of every motion (cycles per unit time `c/U`), from the reduced frequency
    /// `k = ωc/(2U)`, `ω = 2πf`.
    pub fn frequency(&self) -> f64 {
        frequency_from_reduced(self.k, CHORD, 1.0)
    }

    /// Period of the motion.
    pub fn period(&self) -> f64 {
        1.0 / self.frequency()
    }

    /// Runs the case.
    pub fn run(&self) -> Result<CaseResult, Uvlm3dError> {
        self.run_with_modes(&[], &[])
    }

    /// Runs the case with extra morphing modes, built by [`Self::build_with_modes`].
    pub fn run_with_modes(
        &self,
        twist: &[(ModeShape, TimeLaw)],
        bending: &[(ModeShape, TimeLaw)],
    ) -> Result<CaseResult, Uvlm3dError> {
        let mut sim = self.build_with_modes(twist, bending)?;
        let t0 = std::time::Instant::now();
        sim.run()?;
        let seconds = t0.elapsed().as_secs_f64();
        self.summarise(&sim, seconds)
    }

    /// Cycle means of the last cycle of a finished run.
    fn summarise(&self, sim: &UnsteadyVlm, seconds: f64) -> Result<CaseResult, Uvlm3dError> {
        self.summarise_history(
            sim.history().to_vec(),
            sim.config().dt,
            seconds,
            sim.interactions(),
            sim.wake().rings(),
        )
    }

    /// The case result of a load history (last-cycle means of both methods).
    pub(crate) fn summarise_history(
        &self,
        history: Vec<StepRecord>,
        dt: f64,
        seconds: f64,
        interactions: u64,
        wake_rings: usize,
    ) -> Result<CaseResult, Uvlm3dError> {
        let n = history.len();
        let t_start = (n - self.steps_per_cycle) as f64 * dt;
        let t_end = n as f64 * dt;
        let mean = |pick: fn(&StepRecord) -> Coefficients| {
            let series: Vec<(f64, Coefficients)> = history.iter().map(|r| (r.t, pick(r))).collect();
            cycle_mean(&series, t_start, t_end).ok_or(Uvlm3dError::Diverged {
                step: n,
                what: "empty averaging window",
            })
        };
        let (kp_mean, kp_eta) = mean(|r| r.katz_plotkin)?;
        let (kj_mean, kj_eta) = mean(|r| r.kutta_joukowski)?;
        Ok(CaseResult {
            katz_plotkin: kp_mean,
            katz_plotkin_eta: kp_eta,
            kutta_joukowski: kj_mean,
            kutta_joukowski_eta: kj_eta,
            seconds,
            interactions,
            wake_rings,
            history,
        })
    }
}

/// Outcome of a [`FlappingCase`].
#[derive(Debug, Clone, PartialEq)]
pub struct CaseResult {
    /// Every step's loads.
    pub history: Vec<StepRecord>,
    /// Last-cycle means, Katz & Plotkin.
    pub katz_plotkin: Coefficients,
    /// `η = C̄_T/C̄_P`, Katz & Plotkin.
    pub katz_plotkin_eta: f64,
    /// Last-cycle means, Kutta–Joukowski.
    pub kutta_joukowski: Coefficients,
    /// `η`, Kutta–Joukowski.
    pub kutta_joukowski_eta: f64,
    /// Wall time of the time march (s).
    pub seconds: f64,
    /// Segment–point interactions evaluated.
    pub interactions: u64,
    /// Wake rings at the end (half wing if imaged).
    pub wake_rings: usize,
}
