//! `ch5-morphing-opt`: named configuration errors before any simulation, and a `--quick` run
//! (every summary key of the issue that this version computes, feasibility of every reported
//! DIRECT and GCMMA optimum re-simulated, gains above 1, resumption from the checkpoint logs).
//!
//! Not asserted from a quick run: the printed gain order Case 3 > Case 2 > Case 1 and "GCMMA at
//! least DIRECT on Cases 2 and 3" (budgets of a few iterations on a 2 × 4 lattice decide them by
//! how far each run got, not by the problem) and an active lift constraint (the quick GCMMA runs
//! stop at their 3-iteration cap before reaching the constraint).

use std::path::PathBuf;

use studies::morphing_opt::{MorphingOptConfig, MorphingOptStudy};
use studies::plumbing::config::merge_toml;
use studies::prelude::*;

fn temp_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("aerorom-morphing-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn merged(text: &str) -> Result<MorphingOptConfig, StudyError> {
    merge_toml(
        &MorphingOptConfig::default(),
        text,
        std::path::Path::new("case.toml"),
    )
}

#[test]
fn bad_configs_are_named_errors() {
    assert!(MorphingOptConfig::default().validate().is_ok());
    assert!(MorphingOptConfig::quick().validate().is_ok());
    for (text, field) in [
        (
            "[trig_bounds]\ntwist1_amplitude = [0.0, 95.0]\n",
            "trig_bounds.twist1_amplitude",
        ),
        (
            "[spline_bounds]\ntwist1 = [-90.0, 90.0]\n",
            "spline_bounds.twist1",
        ),
        (
            "[spline_bounds]\nbending2 = [-1.0, 1.0]\n",
            "spline_bounds.bending2",
        ),
        (
            "[spline_bounds]\nbreakpoints = 0\n",
            "spline_bounds.breakpoints",
        ),
        ("[wing]\nchordwise = 0\n", "wing.chordwise"),
        (
            "[wing]\noptimisation_wake = \"rolling\"\n",
            "wing.optimisation_wake",
        ),
        ("cases = [\"case9\"]\n", "cases[0]"),
        ("[direct]\nmax_evaluations = 0\n", "direct.max_evaluations"),
        ("[robust]\nperturbation = -0.05\n", "robust.perturbation"),
        ("[gcmma]\nbogus = 1\n", "bogus"),
    ] {
        let e = merged(text).unwrap_err();
        assert!(e.is_input_error(), "{text}: {e}");
        assert!(e.to_string().contains(field), "{text}: {e}");
    }
    let e = merged("[spline_bounds]\nbreakpoints = 0\n").unwrap_err();
    assert!(e.to_string().contains("breakpoints = 0"), "{e}");
}

#[test]
fn quick_run_writes_the_keys_with_feasible_optima_and_gains_above_one() {
    let out = temp_dir("quick");
    let cfg = <MorphingOptStudy as Study>::quick_config();
    let s = studies::cli::run_study::<MorphingOptStudy>(&cfg, &out, true)
        .unwrap()
        .summary;
    let mut keys: Vec<String> = Vec::new();
    for w in ["83", "00"] {
        for q in ["cl", "ct", "eta"] {
            keys.push(format!("baseline{w}_{q}"));
        }
    }
    let cases = ["case1", "trig8_naca83", "trig8_naca00", "case2", "case3"];
    for c in cases {
        for solver in ["direct", "gcmma", "sqp"] {
            for q in ["eta", "cl", "ct", "cp", "simulations", "gain"] {
                keys.push(format!("{c}_{solver}_{q}"));
            }
        }
    }
    for c in ["case1", "case2", "case3"] {
        keys.push(format!("robust_{c}_feasible_share"));
    }
    for n in &cfg.robust.case3_samples {
        keys.push(format!("robust_case3_feasible_share_{n}"));
    }
    keys.push("robust_case3_first_modes_feasible_share".into());
    keys.push("case3_sqp_from_baseline_eta".into());
    keys.push("case3_sqp_from_direct_eta".into());
    for k in &keys {
        assert!(s.get(k).is_some(), "missing key {k}");
    }
    // the summary says which gradients the local optimisers used (the default: differences)
    assert_eq!(s.value("gradients_adjoint"), Some(0.0));
    for c in cases {
        for solver in ["direct", "gcmma"] {
            let v = |q: &str| s.value(&format!("{c}_{solver}_{q}")).unwrap();
            assert_eq!(v("feasible"), 1.0, "{c} {solver} optimum infeasible");
            assert!(v("gain") > 1.0, "{c} {solver} gain {}", v("gain"));
            assert!(v("simulations") >= 1.0);
        }
        // SQP (SLSQP) is an infeasible-path method: after the quick run's 3 iterations its
        // iterates need not be feasible yet (measured: trig8_naca00 misses C̄_T by 0.3 %), so
        // only its keys and a finite gain are asserted here; `_feasible` reports it.
        let v = |q: &str| s.value(&format!("{c}_sqp_{q}")).unwrap();
        assert!(v("gain").is_finite() && v("simulations") >= 1.0, "{c} sqp");
        assert!([0.0, 1.0].contains(&v("feasible")));
    }
    for (k, q) in s.iter().filter(|(k, _)| k.contains("_share")) {
        assert!((0.0..=1.0).contains(&q.value), "{k} = {}", q.value);
    }
    for f in [
        "summary.json",
        "config.toml",
        "table5_8.csv",
        "fig5_16_case3.png",
        "cl_ct_case1.png",
        "laws_twist_case2.png",
        "designs_case3.csv",
        "robust_case3.csv",
        "fig5_18_case1.png",
    ] {
        assert!(out.join(f).exists(), "missing {f}");
    }
    let logs: Vec<_> = std::fs::read_dir(out.join("checkpoints"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    assert_eq!(logs.len(), 1, "one checkpoint folder per configuration");
    assert!(logs[0].join("case3_direct.jsonl").exists());
    // A second run on the same folder replays every checkpoint log: the same numbers.
    let again = studies::cli::run_study::<MorphingOptStudy>(&cfg, &out, true)
        .unwrap()
        .summary;
    for (k, q) in s.iter() {
        assert_eq!(again.value(k), Some(q.value), "{k} changed on resumption");
    }
    let _ = std::fs::remove_dir_all(&out);
}
