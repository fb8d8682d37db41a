//! Exact design derivatives of the morphing problem by the UVLM adjoint
//! ([`crate::sensitivity`]): the motion-parameter gradients mapped onto the design vector.

use std::sync::atomic::Ordering;

use kinematics::spline::LawParameter;
use kinematics::wing3d::MotionParameter;
use serde::{Deserialize, Serialize};

use super::parametrisation::{Mode, VariableKind};
use super::{CycleMeans, InputPower, MorphingError, MorphingProblem, MorphingRun};
use crate::sensitivity::{MeanCoefficient, cycle_mean_gradients};

/// Where [`MorphingProblem`]'s derivatives come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum DerivativeSource {
    /// Exact, from one simulation and one adjoint sweep ([`crate::sensitivity`]).
    Adjoint,
    /// None from the problem: the optimisation core differences it.
    FiniteDifferences,
}

/// Gradients of the means with respect to the design vector (its units: per degree, per
/// chord).
#[derive(Debug, Clone, PartialEq)]
pub struct DesignGradients {
    /// `∂C̄_L/∂x`.
    pub cl: Vec<f64>,
    /// `∂C̄_T/∂x`.
    pub ct: Vec<f64>,
    /// `∂C̄_P/∂x` (the problem's input power).
    pub cp: Vec<f64>,
    /// `∂η/∂x`.
    pub eta: Vec<f64>,
}

impl MorphingProblem {
    /// Validates design `x`, runs it and its adjoint: the run of [`Self::simulate`] (the same
    /// history and means, bit for bit; the run's interaction and wake-ring counts are not
    /// recorded) and the exact gradients of `C̄_L`, `C̄_T`, `C̄_P` and `η`.
    ///
    /// # Errors
    /// As [`Self::simulate`].
    pub fn simulate_with_gradients(
        &self,
        x: &[f64],
    ) -> Result<(MorphingRun, DesignGradients), MorphingError> {
        let laws = self.laws(x)?;
        self.simulations.fetch_add(1, Ordering::Relaxed);
        let (geom, kin, cfg) = self.case.parts_with_all_modes(&laws.twist, &laws.bending)?;
        let dt = cfg.dt;
        let t0 = std::time::Instant::now();
        let power = match self.definition.power {
            InputPower::Motion => MeanCoefficient::Cp,
            InputPower::ForwardFlight => MeanCoefficient::CpFlight,
        };
        let mut mg = cycle_mean_gradients(
            geom,
            kin,
            cfg,
            self.definition.loads,
            self.case.mean_window(),
            &[MeanCoefficient::Cl, MeanCoefficient::Ct, power],
        )?;
        let result = self.case.summarise_history(
            std::mem::take(&mut mg.history),
            dt,
            t0.elapsed().as_secs_f64(),
            0,
            0,
        )?;
        let means = CycleMeans::of(&result, self.definition);
        let dcp = match self.definition.power {
            InputPower::Motion => &mg.d_mean[2],
            InputPower::ForwardFlight => &mg.d_mean[3],
        };
        let deta: Vec<f64> = mg.d_mean[1]
            .iter()
            .zip(dcp)
            .map(|(dt, dp)| dt / means.cp - means.ct * dp / (means.cp * means.cp))
            .collect();
        let map = self.design_map();
        let pick = |g: &[f64]| -> Vec<f64> {
            map.iter()
                .map(|(p, scale)| {
                    mg.parameters
                        .iter()
                        .position(|q| q == p)
                        .map_or(0.0, |k| g[k] * scale)
                })
                .collect()
        };
        let gradients = DesignGradients {
            cl: pick(&mg.d_mean[0]),
            ct: pick(&mg.d_mean[1]),
            cp: pick(dcp),
            eta: pick(&deta),
        };
        Ok((
            MorphingRun {
                means,
                definition: self.definition,
                laws,
                result,
            },
            gradients,
        ))
    }

    /// Per design variable, the motion parameter it sets and the solver units per design unit
    /// (twist and phases in degrees → radians, bending in chords = solver lengths).
    fn design_map(&self) -> Vec<(MotionParameter, f64)> {
        let used = self.parametrisation.modes.used();
        let index = |m: Mode| {
            used.iter()
                .filter(|u| u.is_twist() == m.is_twist())
                .position(|u| *u == m)
                .unwrap_or(0)
        };
        self.variables
            .iter()
            .map(|v| {
                let mode = index(v.mode);
                let (law, scale) = match v.kind {
                    VariableKind::Amplitude if v.mode.is_twist() => {
                        (LawParameter::Amplitude, 1f64.to_radians())
                    }
                    VariableKind::Amplitude => (LawParameter::Amplitude, 1.0),
                    VariableKind::Phase => (LawParameter::Phase, 1f64.to_radians()),
                    VariableKind::Breakpoint(j) => (
                        LawParameter::Breakpoint(j - 1),
                        if v.mode.is_twist() {
                            1f64.to_radians()
                        } else {
                            1.0
                        },
                    ),
                };
                let p = if v.mode.is_twist() {
                    MotionParameter::Twist { mode, law }
                } else {
                    MotionParameter::Bending { mode, law }
                };
                (p, scale)
            })
            .collect()
    }
}
