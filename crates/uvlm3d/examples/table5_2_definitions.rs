//! Table 5.2 under every combination of the definitions the dissertation leaves open (issue 6:
//! "find and document the definitions that reproduce them"): root angle, lattice, steps per
//! cycle, averaging window, load method, power definition and collocation rule. One CSV row per
//! combination.
//!
//! `cargo run --release -p uvlm3d --example table5_2_definitions -- [out.csv] [free|prescribed]`
//!
//! Columns: wing, collocation (`ring`/`panel`, [`uvlm3d::Collocation`]), alpha_deg, nc, ns, steps, wake, window (`last` = last of 3 cycles,
//! `last2` = cycles 2–3, `all` = all 3 cycles), method (`KJ`/`KP`), cl, ct, cp_flapping,
//! cp_flight, eta_flapping, eta_flight, and `within` = every Table 5.2 tolerance of issue 6
//! met (C̄_L, C̄_P 3 %, C̄_T 5 %, η ±0.01 for 83XX / ±0.015 for 00XX) with the flight power
//! (`within_flap` with the flapping-only power). Nothing here feeds a default: the scan is
//! evidence for docs/chapter5-uvlm3d.md.

use uvlm3d::{
    Camber, Coefficients, Collocation, FlappingCase, TABLE_5_2_NACA00XX, TABLE_5_2_NACA83XX,
    WakeModel, cycle_mean,
};

/// Every Table 5.2 tolerance of issue 6 met by `c` with power `cp`: C̄_L and C̄_P within 3 %,
/// C̄_T within 5 %, η within `eta_tol` (absolute) of `t` = `[C̄_L, C̄_T, C̄_P, η]`.
fn within(c: &Coefficients, cp: f64, t: &[f64; 4], eta_tol: f64) -> bool {
    let rel = |v: f64, r: f64| ((v - r) / r).abs();
    rel(c.cl, t[0]) <= 0.03
        && rel(c.ct, t[1]) <= 0.05
        && rel(cp, t[2]) <= 0.03
        && (c.ct / cp - t[3]).abs() <= eta_tol
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    let out = args
        .get(1)
        .cloned()
        .unwrap_or_else(|| "table5_2_definitions.csv".into());
    let wake = if args.get(2).map(|s| s == "free").unwrap_or(false) {
        WakeModel::Free
    } else {
        WakeModel::Prescribed
    };
    let mut csv = String::from(
        "wing,collocation,alpha_deg,nc,ns,steps,wake,window,method,cl,ct,cp_flapping,cp_flight,eta_flapping,eta_flight,within,within_flap\n",
    );
    let mut hits = 0;
    for (wing, camber, table, eta_tol) in [
        ("83XX", Camber::naca4(8, 3)?, TABLE_5_2_NACA83XX, 0.01),
        ("00XX", Camber::Flat, TABLE_5_2_NACA00XX, 0.015),
    ] {
        for (col_name, collocation) in [
            ("ring", Collocation::RingCentroid),
            ("panel", Collocation::PanelThreeQuarter),
        ] {
            for alpha in [4.0, 5.0] {
                for (nc, ns) in [(4, 10), (4, 20), (6, 10), (6, 20), (8, 20), (8, 28)] {
                    for steps in [20, 40, 80] {
                        let mut c = FlappingCase::table_5_1();
                        c.camber = camber;
                        c.alpha_deg = alpha;
                        c.chordwise = nc;
                        c.spanwise = ns;
                        c.steps_per_cycle = steps;
                        c.wake = wake;
                        c.collocation = collocation;
                        let r = c.run()?;
                        let dt = c.period() / steps as f64;
                        let t_end = r.history.len() as f64 * dt;
                        for (window, cycles) in [("last", 1.0), ("last2", 2.0), ("all", 3.0)] {
                            let t0 = t_end - cycles * c.period();
                            for (method, series) in [
                                (
                                    "KJ",
                                    r.history
                                        .iter()
                                        .map(|h| (h.t, h.kutta_joukowski))
                                        .collect::<Vec<_>>(),
                                ),
                                (
                                    "KP",
                                    r.history.iter().map(|h| (h.t, h.katz_plotkin)).collect(),
                                ),
                            ] {
                                let (m, _) = cycle_mean(&series, t0, t_end + 0.5 * dt)
                                    .ok_or("empty averaging window")?;
                                let ok = within(&m, m.cp_flight, &table, eta_tol);
                                let ok_flap = within(&m, m.cp, &table, eta_tol);
                                hits += usize::from(ok || ok_flap);
                                csv.push_str(&format!(
                                "{wing},{col_name},{alpha},{nc},{ns},{steps},{wake:?},{window},{method},{:.5},{:.5},{:.5},{:.5},{:.4},{:.4},{ok},{ok_flap}\n",
                                m.cl,
                                m.ct,
                                m.cp,
                                m.cp_flight,
                                m.eta(),
                                m.eta_flight()
                            ));
                            }
                        }
                        eprintln!("{wing} {col_name} {alpha} {nc}x{ns} {steps}: done");
                    }
                }
            }
        }
    }
    std::fs::write(&out, csv)?;
    println!("{out}: {hits} rows within every Table 5.2 tolerance");
    Ok(())
}
