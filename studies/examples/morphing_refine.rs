//! Continues a local optimiser of `ch5-morphing-opt` from one of the designs a run reported,
//! with exact (adjoint) gradients and a larger iteration budget: does the reported optimum
//! improve when the local solver is allowed to converge?
//!
//! `cargo run --release -p studies --example morphing_refine -- <run dir> <case> <start column>
//! <sqp|gcmma> <iterations>`, e.g. `results/ch5-morphing-opt case3 sqp_from_direct sqp 40`.
//! Reads `<run dir>/designs_<case>.csv`, uses the study's default model and box (the run must
//! have used the defaults), writes nothing but its checkpoint under `<run dir>/refine/`, and
//! prints the refined η, gain, C̄_L, C̄_T against the baseline, the simulations and the
//! termination.

use std::path::PathBuf;

use studies::morphing_opt::{
    CaseProblem, GcmmaSettings, MorphingOptConfig, SqpSettings, run_gcmma, run_sqp,
};
use uvlm3d::morphing::{DerivativeSource, InputPower, MeansDefinition, MorphingProblem};
use uvlm3d::{Camber, FlappingCase, LoadMethod, WakeModel};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let a: Vec<String> = std::env::args().skip(1).collect();
    let [dir, case, column, solver, iterations] = a.as_slice() else {
        return Err("usage: <run dir> <case> <start column> <sqp|gcmma> <iterations>".into());
    };
    let iterations: usize = iterations.parse()?;
    let cfg = MorphingOptConfig::default();
    let spec = cfg
        .case_specs()
        .into_iter()
        .find(|s| s.name == case)
        .ok_or("unknown case")?;
    let (lower, upper) = cfg.box_of(&spec.parametrisation)?;
    let start = read_column(
        &PathBuf::from(dir).join(format!("designs_{case}.csv")),
        column,
    )?;
    let base = FlappingCase {
        camber: if spec.cambered {
            Camber::naca4(8, 3)?
        } else {
            Camber::Flat
        },
        wake: WakeModel::Prescribed,
        ..FlappingCase::table_5_1()
    };
    let def = MeansDefinition {
        loads: LoadMethod::KuttaJoukowski,
        power: InputPower::ForwardFlight,
    };
    let problem = MorphingProblem::new(base, spec.parametrisation, def)?
        .with_derivatives(DerivativeSource::Adjoint);
    let bl = problem.baseline();
    let cp = CaseProblem::new(spec, problem, lower, upper)?;
    let x0 = cp.unit.to_unit(&start);
    let out = PathBuf::from(dir).join("refine");
    std::fs::create_dir_all(&out)?;
    let (run, m) = match solver.as_str() {
        "sqp" => {
            let s = SqpSettings {
                max_iterations: iterations,
                ..cfg.sqp.clone()
            };
            run_sqp(&cp, &s, x0, &format!("{column}_sqp{iterations}"), &out)?
        }
        "gcmma" => {
            let s = GcmmaSettings {
                max_iterations: iterations,
                ..cfg.gcmma.clone()
            };
            run_gcmma(&cp, &s, x0, iterations, &out)?
        }
        _ => return Err("solver must be sqp or gcmma".into()),
    };
    println!(
        "{case} {solver} from {column}, {iterations} iterations: eta {:.4} gain {:.3} cl {:.4} (bl {:.4}) ct {:.4} (bl {:.4}) simulations {} termination {}",
        m.means.eta,
        m.means.eta / bl.eta,
        m.means.cl,
        bl.cl,
        m.means.ct,
        bl.ct,
        run.simulations,
        run.termination
    );
    Ok(())
}

/// The design rows (those with bounds) of column `name` of a designs CSV (rows: quantity, unit,
/// lower, upper, runs…; the performance rows after the design have no bounds).
fn read_column(path: &PathBuf, name: &str) -> Result<Vec<f64>, Box<dyn std::error::Error>> {
    let text = std::fs::read_to_string(path)?;
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().ok_or("empty CSV")?.split(',').collect();
    let k = header
        .iter()
        .position(|h| *h == name)
        .ok_or("no such column")?;
    lines
        .map(|l| l.split(',').collect::<Vec<_>>())
        .take_while(|f| f.len() > 3 && !f[2].is_empty())
        .map(|f| Ok(f.get(k).ok_or("short row")?.parse::<f64>()?))
        .collect()
}
