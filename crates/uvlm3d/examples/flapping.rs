//! Runs one flapping-wing case and prints its last-cycle means by both load methods.
//!
//! `cargo run --release -p uvlm3d --example flapping -- [naca83|naca43|naca00] [alpha_deg] [free|prescribed] [steps_per_cycle] [nc] [ns] [cycles]`
//!
//! With `HISTORY=file.csv` every step's coefficients are written to `file.csv`; `PTERA_CORES=1`
//! uses PteraSoftware's vortex cores ([`FlappingCase::with_ptera_cores`]), `QUARTER_PANEL=1` the
//! fixed quarter-panel trailing row ([`uvlm3d::TrailingEdgeRow::QuarterPanel`]), `TIP=1` tip
//! shedding, `FLAP=deg` the flapping amplitude,
//! `PTERA_COLLOCATION=1` PteraSoftware's collocation rule ([`uvlm3d::Collocation`]).

use uvlm3d::{Camber, FlappingCase, WakeModel, steady_vlm};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let a: Vec<String> = std::env::args().collect();
    let mut c = FlappingCase::table_5_1();
    if let Some(s) = a.get(1) {
        // `nacaMP`: NACA 4-digit mean line with camber M % at P/10 of the chord (`naca00` flat)
        let d: Vec<u8> = s
            .bytes()
            .skip(4)
            .filter(u8::is_ascii_digit)
            .map(|b| b - b'0')
            .collect();
        c.camber = match d.as_slice() {
            [m, p] if *m > 0 => Camber::naca4(*m, *p)?,
            _ => Camber::Flat,
        };
    }
    if let Some(s) = a.get(2) {
        c.alpha_deg = s.parse()?;
    }
    if let Some(s) = a.get(3) {
        c.wake = if s == "prescribed" {
            WakeModel::Prescribed
        } else {
            WakeModel::Free
        };
    }
    if let Some(s) = a.get(4) {
        c.steps_per_cycle = s.parse()?;
    }
    if let Some(s) = a.get(5) {
        c.chordwise = s.parse()?;
    }
    if let Some(s) = a.get(6) {
        c.spanwise = s.parse()?;
    }
    if let Some(s) = a.get(7) {
        c.cycles = s.parse()?;
    }
    if let Ok(f) = std::env::var("FLAP") {
        c.flap_deg = f.parse()?;
    }
    if std::env::var("INCIDENCE").is_ok() {
        c.root_pitch = kinematics::wing3d::RootPitch::Incidence;
    }
    if std::env::var("PTERA_CORES").is_ok() {
        c = c.with_ptera_cores();
    }
    if std::env::var("PTERA_COLLOCATION").is_ok() {
        c.collocation = uvlm3d::Collocation::PanelThreeQuarter;
    }
    if std::env::var("TIP").is_ok() {
        c.tip_shedding = true;
    }
    if std::env::var("QUARTER_PANEL").is_ok() {
        c.trailing_edge_row = Some(uvlm3d::TrailingEdgeRow::QuarterPanel);
    }
    if std::env::var("COSINE").is_ok() {
        c.chordwise_spacing = uvlm3d::Spacing::Cosine;
    }
    if a.get(1).map(|s| s == "steady").unwrap_or(false) {
        let g = c.build()?.geometry().clone();
        let s = steady_vlm(&g, 1f64.to_radians(), 1000.0)?;
        println!("steady CL/alpha = {}", s.cl / 1f64.to_radians());
        return Ok(());
    }
    let r = c.run()?;
    if let Ok(path) = std::env::var("HISTORY") {
        // every step's Kutta–Joukowski and Katz–Plotkin coefficients (whole planform)
        let mut out = String::from("step,t,kj_cl,kj_ct,kj_cp,kp_cl,kp_ct,kp_cp\n");
        for (i, h) in r.history.iter().enumerate() {
            let (j, k) = (h.kutta_joukowski, h.katz_plotkin);
            out.push_str(&format!(
                "{i},{},{},{},{},{},{},{}\n",
                h.t, j.cl, j.ct, j.cp, k.cl, k.ct, k.cp
            ));
        }
        std::fs::write(path, out)?;
    }
    println!(
        "KP: CL {:.4} CT {:.4} CP {:.4} eta {:.4} | KJ: CL {:.4} CT {:.4} CP {:.4} eta {:.4} | {:.3} s, {} interactions, {} wake rings",
        r.katz_plotkin.cl,
        r.katz_plotkin.ct,
        r.katz_plotkin.cp,
        r.katz_plotkin_eta,
        r.kutta_joukowski.cl,
        r.kutta_joukowski.ct,
        r.kutta_joukowski.cp,
        r.kutta_joukowski_eta,
        r.seconds,
        r.interactions,
        r.wake_rings
    );
    Ok(())
}
