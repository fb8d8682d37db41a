//! `ch5-validation`: input validation and a `--quick` run (every key and figure written). The
//! numerical acceptance points (PteraSoftware agreement, symmetry, tip shedding, convergence)
//! are tested in `crates/uvlm3d/tests`; the full case runs in `reproduce`.

use std::path::PathBuf;

use studies::prelude::*;
use studies::uvlm3d_validation::{Ch5ValidationConfig, Ch5ValidationStudy};

fn temp_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("aerorom-ch5-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

#[test]
fn bad_input_names_the_field() {
    let base = Ch5ValidationConfig::default();
    assert!(base.validate().is_ok());
    for (c, field) in [
        (
            Ch5ValidationConfig {
                chordwise: 0,
                ..base.clone()
            },
            "chordwise",
        ),
        (
            Ch5ValidationConfig {
                wake: "rolling".into(),
                ..base.clone()
            },
            "wake",
        ),
        (
            Ch5ValidationConfig {
                plunge_k: vec![0.1, f64::NAN],
                ..base.clone()
            },
            "plunge_k",
        ),
        (
            Ch5ValidationConfig {
                collocation: "vertex".into(),
                ..base.clone()
            },
            "collocation",
        ),
    ] {
        let e = c.validate().unwrap_err().to_string();
        assert!(e.contains(field), "{e}");
    }
}

#[test]
fn quick_free_wake_run_writes_every_key_and_figure() {
    // --quick with a free wake, so that the PteraSoftware-case keys are written too.
    let out = temp_dir("quick");
    let cfg = Ch5ValidationConfig {
        wake: "free".into(),
        ..<Ch5ValidationStudy as Study>::quick_config()
    };
    let s = studies::cli::run_study::<Ch5ValidationStudy>(&cfg, &out, true)
        .unwrap()
        .summary;
    let mut keys: Vec<String> = [
        "cl_alpha_ar6",
        "ptera_case_cl",
        "ptera_case_ct",
        "ptera_case_seconds",
        "ptera_case_default_cores_cl",
        "ptera_case_default_cores_ct",
        "fig58_alpha0_mean_ct",
        "fig58_alpha4_tip_mean_ct",
        "fig59_mean_cl",
    ]
    .iter()
    .map(|k| k.to_string())
    .collect();
    for w in ["83", "00"] {
        for q in ["cl", "ct", "cp", "eta", "cp_flapping", "eta_flapping"] {
            keys.push(format!("baseline{w}_{q}"));
        }
    }
    for k in &cfg.plunge_k {
        keys.push(format!("plunge_ct_k{k}"));
        keys.push(format!("plunge_ct_tip_k{k}"));
    }
    for k in &keys {
        let v = s.value(k).unwrap_or_else(|| panic!("missing {k}"));
        assert!(v.is_finite(), "{k} = {v}");
    }
    // Eq. 5.21 with forward flight adds the normal forces' streamwise work U·ΣF_n n_x, which is
    // positive (pressure drag without leading-edge suction) for both wings at α = 5°.
    for w in ["83", "00"] {
        let (pf, pm) = (
            s.value(&format!("baseline{w}_cp")).unwrap(),
            s.value(&format!("baseline{w}_cp_flapping")).unwrap(),
        );
        assert!(pf > pm && pm > 0.0, "{w}: {pf} vs {pm}");
    }
    // PteraSoftware's cores regularise the bound lattice, which raises C_L (docs: +3.5 % on
    // the full case); the quick lattice must show the same sign.
    assert!(s.value("ptera_case_cl").unwrap() > s.value("ptera_case_default_cores_cl").unwrap());
    for f in [
        "summary.json",
        "table5_2.csv",
        "fig5_6_plunge_ct.csv",
        "fig5_6_plunge_ct.png",
        "fig5_8_alpha0.csv",
        "fig5_8_alpha4.png",
        "fig5_9.csv",
    ] {
        assert!(out.join(f).exists(), "{f} missing");
    }
    std::fs::remove_dir_all(&out).unwrap();
}
