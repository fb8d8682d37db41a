//! Runs every registered study and writes `results/REPORT.md` with all comparison tables.
//!
//! `reproduce [--quick] [--out DIR] [--only NAME ...]`

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::Parser;
use studies::cli::RunOptions;
use studies::registry;

#[derive(Debug, Parser)]
#[command(about = "Run every study and write results/REPORT.md")]
struct Args {
    /// Reduced-resolution runs (minutes instead of the full cases).
    #[arg(long)]
    quick: bool,
    /// Root output folder; each study writes into `DIR/<name>/`.
    #[arg(long, value_name = "DIR", default_value = "results")]
    out: PathBuf,
    /// Run only these studies (binary names).
    #[arg(long, value_name = "NAME", num_args = 1..)]
    only: Vec<String>,
}

fn relative(path: &Path, root: &Path) -> String {
    path.strip_prefix(root)
        .unwrap_or(path)
        .to_string_lossy()
        .into_owned()
}

fn main() -> ExitCode {
    let args = Args::parse();
    let entries: Vec<_> = registry::all()
        .into_iter()
        .filter(|e| args.only.is_empty() || args.only.iter().any(|n| n == e.name))
        .collect();
    if let Some(unknown) = args
        .only
        .iter()
        .find(|n| !registry::all().iter().any(|e| e.name == n.as_str()))
    {
        let names: Vec<_> = registry::all().iter().map(|e| e.name).collect();
        eprintln!(
            "error: unknown study `{unknown}`; known: {}",
            names.join(", ")
        );
        return ExitCode::from(2);
    }
    if let Err(e) = std::fs::create_dir_all(&args.out) {
        eprintln!("error: cannot create {}: {e}", args.out.display());
        return ExitCode::FAILURE;
    }
    let mut report = String::from("# aerorom — reproduction report\n\n");
    let _ = writeln!(
        report,
        "Mode: {}. Each table compares this run with the dissertation; relative difference is \
         (this run − dissertation)/|dissertation|.\n",
        if args.quick {
            "`--quick` (reduced resolution: differences can exceed the full-run tolerances)"
        } else {
            "full"
        }
    );
    let mut failures = 0;
    for e in &entries {
        let opts = RunOptions {
            config: None,
            out: Some(args.out.join(e.name)),
            quick: args.quick,
        };
        eprintln!("== {} — {}", e.name, e.title);
        let _ = writeln!(report, "## {} — {}\n", e.name, e.title);
        match (e.run)(&opts) {
            Ok(outcome) => {
                print!("{}\n{}", e.name, outcome.summary.text_table());
                report.push_str(&outcome.summary.markdown_table());
                for n in &outcome.notes {
                    let _ = writeln!(report, "\n> {n}");
                }
                let pngs: Vec<_> = outcome
                    .files
                    .iter()
                    .filter(|f| f.extension().is_some_and(|x| x == "png"))
                    .collect();
                if !pngs.is_empty() {
                    report.push_str("\nFigures: ");
                    let links: Vec<String> = pngs
                        .iter()
                        .map(|p| {
                            let rel = relative(p, &args.out);
                            let name = p.file_name().map(|n| n.to_string_lossy().into_owned());
                            format!("[{}]({rel})", name.unwrap_or(rel.clone()))
                        })
                        .collect();
                    report.push_str(&links.join(" · "));
                    report.push('\n');
                }
                let _ = writeln!(report, "\nRun time: {:.1} s.\n", outcome.seconds);
            }
            Err(err) => {
                failures += 1;
                eprintln!("error in {}: {err}", e.name);
                let _ = writeln!(report, "**FAILED**: {err}\n");
            }
        }
    }
    if entries.is_empty() {
        report.push_str("No study is registered yet.\n");
    }
    let path = args.out.join("REPORT.md");
    if let Err(e) = std::fs::write(&path, report) {
        eprintln!("error: cannot write {}: {e}", path.display());
        return ExitCode::FAILURE;
    }
    println!("wrote {}", path.display());
    if failures > 0 {
        eprintln!(
            "{failures} stud{} failed",
            if failures == 1 { "y" } else { "ies" }
        );
        ExitCode::FAILURE
    } else {
        ExitCode::SUCCESS
    }
}
