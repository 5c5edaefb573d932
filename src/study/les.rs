//! `sph study les`: the Lagrangian LES family against the schemes and models it is meant to
//! beat (survey §2.3 and ch. 4). δ-LES-SPH, Di Mascio's LES-SPH, δ⁺-SPH without a model, EDAC,
//! EDAC with every eddy-viscosity model and EDAC with δ-LES-SPH's terms, each on the forced 2D
//! Taylor–Green flow at every Reynolds number asked for and on the thin double shear layer.
//!
//! Every run has its own directory, `runs/FLOW/ENTRY/`, with what `sph run` writes there (its
//! summary, diagnostics, last snapshots and figures) and `study-record.json`, the command it
//! ran and how it ended. A run whose record holds the same command is read back, not run
//! again: a study stopped part-way continues where it was, and one that changes only the
//! figures costs no simulation. A run that fails (a blow-up) is recorded as failed, with its
//! message, in the tables; the others go on.
//!
//! Written beside `runs/`: `kinetic_energy.png` and `enstrophy.png` (every run's history, one
//! panel per flow), `spectra.png` (the spectrum of every run's last snapshot, MLS onto the
//! nx² grid, with the k⁻³ line of the 2D enstrophy cascade), `vorticity-FLOW.png` (every run's
//! last vorticity field, tiled), `table.md`, `study.csv` (one line per run) and
//! `histories.csv` (every run's diagnostics).

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};
use std::time::Instant;

use schemes::{SchemeName, TurbulenceModel};
use sph_runtime::io::read_snapshot;

use crate::case::History;
use crate::cases::dissipation::vorticity_points;
use crate::cli::{LesStudyArgs, SpectrumArgs};
use crate::plot::{self, Chart, FieldTile, Mark, Series};
use crate::run::{Request, parse, simulate};

/// The cases the study runs.
const CASES: [&str; 2] = ["forced-tgv2d", "shear-layer"];

/// The snapshots each run writes: the figures read the last.
const SNAPSHOTS: u64 = 4;

/// The forcing's shell, k L/2π = 4 (8π/2π): where the enstrophy cascade's k⁻³ range starts.
const FORCING_SHELL: f64 = 4.0;

/// One run of the study: a scheme, and the model on it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Entry {
    /// The scheme.
    pub scheme: SchemeName,
    /// Its turbulence model.
    pub model: Option<TurbulenceModel>,
}

impl Entry {
    /// `scheme` or `scheme+model`, as `--entries` takes it; the model must be one the scheme
    /// takes.
    pub fn parse(text: &str) -> Result<Entry, String> {
        let (scheme, model) = match text.split_once('+') {
            Some((scheme, model)) => (scheme.trim(), Some(model.trim())),
            None => (text.trim(), None),
        };
        let scheme: SchemeName = scheme.parse().map_err(|e| format!("--entries {text}: {e}"))?;
        let model = match model {
            None | Some("none") => None,
            Some(model) => {
                let model: TurbulenceModel = model.parse().map_err(|e| format!("--entries {text}: {e}"))?;
                if !scheme.turbulence_models().contains(&model) {
                    let takes: Vec<&str> = scheme.turbulence_models().iter().map(|m| m.name()).collect();
                    return Err(format!(
                        "--entries {text}: the scheme `{scheme}` does not take the model `{model}`; it takes {}",
                        if takes.is_empty() {
                            "no model (it is a turbulence model itself)".into()
                        } else {
                            takes.join(", ")
                        }
                    ));
                }
                Some(model)
            }
        };
        Ok(Entry { scheme, model })
    }

    /// The runs of the issue: δ-LES-SPH, LES-SPH, δ⁺-SPH, EDAC, EDAC with every
    /// eddy-viscosity model but σ (identically zero in 2D: its run would be EDAC's) and EDAC
    /// with δ-LES-SPH's terms.
    pub fn defaults() -> Vec<Entry> {
        let bare = |scheme| Entry { scheme, model: None };
        let on_edac = |model| Entry { scheme: SchemeName::Edac, model: Some(model) };
        [bare(SchemeName::DeltaLes), bare(SchemeName::LesSph), bare(SchemeName::DeltaPlus), bare(SchemeName::Edac)]
            .into_iter()
            .chain(TurbulenceModel::EDDY_VISCOSITY.into_iter().filter(|&m| m != TurbulenceModel::Sigma).map(on_edac))
            .chain([on_edac(TurbulenceModel::DeltaLes)])
            .collect()
    }

    /// The name in the tables, the legends and `--entries`: `edac+smagorinsky`.
    pub fn name(&self) -> String {
        match self.model {
            Some(model) => format!("{}+{model}", self.scheme),
            None => self.scheme.to_string(),
        }
    }

    /// The words of `sph run` that choose it.
    fn flags(&self) -> String {
        format!("--scheme {} --turbulence {}", self.scheme, self.model.map_or("none", |m| m.name()))
    }
}

/// A case of the study at one Reynolds number.
#[derive(Debug, Clone, PartialEq)]
struct Flow {
    case: &'static str,
    /// forced-tgv2d's Reynolds number; the shear layer keeps its own (Brown & Minion's 10⁴).
    re: Option<f64>,
}

impl Flow {
    /// The directory name and the file-name suffix: `forced-tgv2d-re1e5`, `shear-layer`.
    fn tag(&self) -> String {
        match self.re {
            Some(re) => format!("{}-re{re:e}", self.case),
            None => self.case.into(),
        }
    }

    fn title(&self) -> String {
        match self.re {
            Some(re) => format!("{}, Re = {re:e}", self.case),
            None => self.case.into(),
        }
    }

    fn is_forced(&self) -> bool {
        self.case == "forced-tgv2d"
    }
}

/// What the figures and tables need from a finished run.
struct Measured {
    /// The numbers of its `summary.json`, by name.
    results: BTreeMap<String, f64>,
    history: History,
    /// (log₁₀ k, log₁₀ E(k)) of the last snapshot, the complete shells.
    spectrum: Vec<(f64, f64)>,
    /// The spectrum's slope fitted beyond the forcing shell (forced) or over the default range.
    slope: f64,
    /// (x, y, ω) of the last snapshot.
    vorticity: Vec<(f64, f64, f64)>,
}

impl Measured {
    fn get(&self, name: &str) -> f64 {
        self.results.get(name).copied().unwrap_or(f64::NAN)
    }
}

/// One run: where it is, and how it ended.
struct Run {
    flow: usize,
    entry: Entry,
    outcome: Result<Measured, String>,
}

/// Runs `sph study les`.
pub fn run(args: &LesStudyArgs) -> Result<(), String> {
    let started = Instant::now();
    let (flows, entries) = plan(args)?;
    fs::create_dir_all(&args.out).map_err(|e| format!("--out {}: cannot write there: {e}", args.out.display()))?;
    // Every command is parsed before the first runs, so that a wrong value fails in a second,
    // not an hour in.
    let mut jobs = Vec::new();
    for (f, flow) in flows.iter().enumerate() {
        for entry in &entries {
            let dir = args.out.join("runs").join(flow.tag()).join(entry.name());
            let words = command(args, flow, entry, &dir);
            let request = parse(&words).map_err(|e| format!("{}, {}: {e}", flow.title(), entry.name()))?;
            jobs.push((f, *entry, dir, words, request));
        }
    }
    let mut runs = Vec::new();
    for (k, (flow, entry, dir, words, request)) in jobs.into_iter().enumerate() {
        let title = format!("[{}/{}] {}, {}", k + 1, flows.len() * entries.len(), flows[flow].title(), entry.name());
        let outcome = one_run(&flows[flow], &dir, (&words, &request), &title, args.nx as usize);
        if let Err(e) = &outcome {
            eprintln!("{title}: failed: {e}");
        }
        runs.push(Run { flow, entry, outcome });
    }
    write_figures(&args.out, &flows, &runs, args)?;
    let table = tables(&flows, &runs, args, started.elapsed().as_secs_f64());
    let write = |name: &str, text: &str| {
        fs::write(args.out.join(name), text).map_err(|e| format!("cannot write {}: {e}", args.out.join(name).display()))
    };
    write("table.md", &table)?;
    write("study.csv", &csv(&flows, &runs))?;
    write("histories.csv", &histories(&flows, &runs))?;
    println!("{table}");
    Ok(())
}

/// The flows and entries of the arguments, checked.
fn plan(args: &LesStudyArgs) -> Result<(Vec<Flow>, Vec<Entry>), String> {
    let mut reynolds = Vec::new();
    for word in args.re.split(',').map(str::trim) {
        match word.parse::<f64>() {
            Ok(re) if re.is_finite() && re > 0.0 => reynolds.push(re),
            _ => return Err(format!("--re {}: `{word}` is not a positive Reynolds number", args.re)),
        }
    }
    let mut flows = Vec::new();
    for case in args.cases.split(',').map(str::trim) {
        match CASES.iter().find(|c| **c == case) {
            Some(&"forced-tgv2d") => {
                flows.extend(reynolds.iter().map(|&re| Flow { case: "forced-tgv2d", re: Some(re) }))
            }
            Some(&case) => flows.push(Flow { case, re: None }),
            None => {
                return Err(format!(
                    "--cases {}: unknown case `{case}`: the study runs {}",
                    args.cases,
                    CASES.join(", ")
                ));
            }
        }
    }
    let entries = match &args.entries {
        Some(list) => list.split(',').map(Entry::parse).collect::<Result<Vec<_>, _>>()?,
        None => Entry::defaults(),
    };
    if let Some(tf) = args.tf
        && !(tf.is_finite() && tf > 0.0)
    {
        return Err(format!("--tf {tf}: must be a positive time"));
    }
    if args.rows == 0 {
        return Err("--rows 0: at least one diagnostics row is needed".into());
    }
    Ok((flows, entries))
}

/// The words after `sph run` of one run (the directory one word, whatever it holds).
fn command(args: &LesStudyArgs, flow: &Flow, entry: &Entry, dir: &Path) -> Vec<String> {
    let re = flow.re.map(|re| format!(" --re {re:e}")).unwrap_or_default();
    let tf = args.tf.map(|tf| format!(" --tf {tf}")).unwrap_or_default();
    let options = format!(
        "{} {} --nx {}{re}{tf} --outputs {SNAPSHOTS} --rows-per-output {} --quiet --out",
        flow.case,
        entry.flags(),
        args.nx,
        args.rows.div_ceil(SNAPSHOTS)
    );
    options.split_whitespace().map(str::to_owned).chain([dir.display().to_string()]).collect()
}

/// The record of a run in its directory: the command, and the summary or the error.
fn record_path(dir: &Path) -> PathBuf {
    dir.join("study-record.json")
}

/// Runs `sph run WORDS` (parsed: `request`) into `dir`, or reads back the run its record says
/// was this command.
fn one_run(
    flow: &Flow,
    dir: &Path,
    (words, request): (&[String], &Request),
    title: &str,
    nx: usize,
) -> Result<Measured, String> {
    let line = format!("sph run {}", words.join(" "));
    let recorded = fs::read_to_string(record_path(dir))
        .ok()
        .and_then(|text| serde_json::from_str::<serde_json::Value>(&text).ok())
        .filter(|record| record["command"] == line);
    let record = match recorded {
        Some(record) => {
            eprintln!("{title}: read back from {}", dir.display());
            record
        }
        None => {
            // A directory of an earlier, different command: its snapshots would be mixed up
            // with this run's.
            if dir.exists() {
                fs::remove_dir_all(dir).map_err(|e| format!("cannot clear {}: {e}", dir.display()))?;
            }
            eprintln!("{title} ...");
            let record = match simulate(request) {
                Ok(outcome) => serde_json::json!({
                    "command": line,
                    "summary": serde_json::from_str::<serde_json::Value>(&outcome.summary.to_json()).expect("JSON"),
                }),
                Err(error) => serde_json::json!({ "command": line, "error": error }),
            };
            fs::create_dir_all(dir).map_err(|e| format!("cannot write {}: {e}", dir.display()))?;
            let text = serde_json::to_string_pretty(&record).expect("a record serialises");
            fs::write(record_path(dir), text)
                .map_err(|e| format!("cannot write the record in {}: {e}", dir.display()))?;
            record
        }
    };
    if let Some(error) = record["error"].as_str() {
        return Err(error.to_string());
    }
    let results: BTreeMap<String, f64> = record["summary"]
        .as_object()
        .map(|o| o.iter().filter_map(|(k, v)| Some((k.clone(), v.as_f64()?))).collect())
        .unwrap_or_default();
    let history = History::read(&dir.join("diagnostics.csv"))
        .ok_or_else(|| format!("{}: no readable diagnostics.csv", dir.display()))?;
    let kernel = record["summary"]["kernel"].as_str().unwrap_or("quintic").to_string();
    let fit = flow.is_forced().then(|| vec![FORCING_SHELL, (nx as f64 / 4.0).max(FORCING_SHELL + 2.0)]);
    let spectrum = crate::spectrum::spectrum(&SpectrumArgs {
        path: dir.to_path_buf(),
        method: "mls".into(),
        grid: nx,
        kernel,
        set: "fluid".into(),
        property: "v".into(),
        lo: None,
        hi: None,
        fit,
        out: None,
    })?;
    let top = spectrum.shells.iter().map(|s| s.1).fold(0.0, f64::max);
    let shells = spectrum
        .shells
        .iter()
        .filter(|(k, e)| *k >= 1.0 && *k < nx as f64 / 2.0 && *e > 1e-14 * top)
        .map(|(k, e)| (k.log10(), e.log10()))
        .collect();
    let snapshot = crate::spectrum::snapshot_of(dir)?;
    let (particles, _) = read_snapshot::<2>(&snapshot).map_err(|e| e.to_string())?;
    let domain = crate::driver::domain::stored(particles.get("fluid").map_err(|e| e.to_string())?)
        .ok_or_else(|| format!("{}: the snapshot does not say its domain", snapshot.display()))?;
    let vorticity = vorticity_points(&domain, &particles).map_err(|e| e.to_string())?;
    Ok(Measured { results, history, spectrum: shells, slope: spectrum.slope, vorticity })
}

/// The runs of flow `f` that finished.
fn finished(runs: &[Run], f: usize) -> impl Iterator<Item = (&Run, &Measured)> {
    runs.iter().filter(move |r| r.flow == f).filter_map(|r| r.outcome.as_ref().ok().map(|o| (r, o)))
}

fn write_figures(dir: &Path, flows: &[Flow], runs: &[Run], args: &LesStudyArgs) -> Result<(), String> {
    let along = |o: &Measured, column: &str, scale: f64| -> Vec<(f64, f64)> {
        o.history.times().into_iter().zip(o.history.column(column)).map(|(t, v)| (t, v / scale)).collect()
    };
    let shown: Vec<usize> = (0..flows.len()).filter(|&f| finished(runs, f).next().is_some()).collect();
    if shown.is_empty() {
        return Ok(());
    }
    let history_charts = |column: &str, y_label: &str, relative_in_shear: bool| -> Vec<Chart> {
        shown
            .iter()
            .map(|&f| Chart {
                title: format!("{}, nx = {}", flows[f].title(), args.nx),
                x_label: "t U/L".into(),
                y_label: if relative_in_shear && !flows[f].is_forced() {
                    format!("{y_label} / {y_label}(0)")
                } else {
                    y_label.into()
                },
                series: finished(runs, f)
                    .map(|(r, o)| {
                        let scale = if relative_in_shear && !flows[f].is_forced() {
                            o.history.column(column).first().copied().unwrap_or(1.0)
                        } else {
                            1.0
                        };
                        Series::new(r.entry.name(), along(o, column, scale), Mark::Line)
                    })
                    .collect(),
            })
            .collect()
    };
    plot::charts(&dir.join("kinetic_energy.png"), &history_charts("kinetic_energy", "E_k", true))?;
    plot::charts(&dir.join("enstrophy.png"), &history_charts("enstrophy", "Z", false))?;
    let spectra: Vec<Chart> = shown
        .iter()
        .map(|&f| {
            let mut series: Vec<Series> =
                finished(runs, f).map(|(r, o)| Series::new(r.entry.name(), o.spectrum.clone(), Mark::Line)).collect();
            // The k⁻³ line through the runs' mean log E at the forcing shell, to the last shell.
            let at_forcing: Vec<f64> = finished(runs, f)
                .filter_map(|(_, o)| {
                    o.spectrum.iter().find(|p| (p.0 - FORCING_SHELL.log10()).abs() < 1e-9).map(|p| p.1)
                })
                .collect();
            if !at_forcing.is_empty() {
                let anchor = at_forcing.iter().sum::<f64>() / at_forcing.len() as f64;
                let last = (args.nx as f64 / 2.0 - 1.0).max(FORCING_SHELL + 1.0);
                let line = [FORCING_SHELL, last].map(|k| (k.log10(), anchor - 3.0 * (k / FORCING_SHELL).log10()));
                series.insert(0, Series::new("exact: k⁻³ (enstrophy cascade)", line.to_vec(), Mark::Line));
            }
            let t = finished(runs, f).map(|(_, o)| o.get("t_final")).fold(f64::NAN, f64::max);
            Chart {
                title: format!("{}, t = {t:.2}: spectra", flows[f].title()),
                x_label: "log₁₀ k L/2π".into(),
                y_label: "log₁₀ E(k)".into(),
                series,
            }
        })
        .collect();
    plot::charts(&dir.join("spectra.png"), &spectra)?;
    for &f in &shown {
        let tiles: Vec<FieldTile> = finished(runs, f)
            .map(|(r, o)| FieldTile {
                title: format!("ω, {}, t = {:.2}", r.entry.name(), o.get("t_final")),
                points: o.vorticity.clone(),
            })
            .collect();
        plot::scalar_fields(&dir.join(format!("vorticity-{}.png", flows[f].tag())), &tiles, 4, (0.0, 1.0), (0.0, 1.0))?;
    }
    Ok(())
}

/// The tables of the study page: one per flow.
fn tables(flows: &[Flow], runs: &[Run], args: &LesStudyArgs, seconds: f64) -> String {
    let mut out = String::new();
    let run_seconds: f64 = runs.iter().filter_map(|r| r.outcome.as_ref().ok()).map(|o| o.get("wall_seconds")).sum();
    let _ = writeln!(
        out,
        "nx = {}, {} runs; the runs took {:.0} s of wall time, this invocation {:.0} s \
         (`sph study les --nx {} --re {} --cases {}{}`)\n",
        args.nx,
        runs.len(),
        run_seconds,
        seconds,
        args.nx,
        args.re,
        args.cases,
        args.tf.map(|tf| format!(" --tf {tf}")).unwrap_or_default()
    );
    for (f, flow) in flows.iter().enumerate() {
        let _ = writeln!(out, "### {}\n", flow.title());
        if flow.is_forced() {
            let _ = writeln!(
                out,
                "| run | E_k peak | at t | E_k(tf) | Z(tf) | work of the force | viscous | model | numerical (share of the work) | slope k ≥ {FORCING_SHELL} | wall s |"
            );
            let _ = writeln!(out, "|---|---|---|---|---|---|---|---|---|---|---|");
        } else {
            let _ = writeln!(
                out,
                "| run | E_k(tf)/E_k(0) | Z(tf)/Z(0) | max\\|ω\\| | balance error | with the model | spectrum slope | wall s |"
            );
            let _ = writeln!(out, "|---|---|---|---|---|---|---|---|");
        }
        for r in runs.iter().filter(|r| r.flow == f) {
            let o = match &r.outcome {
                Ok(o) => o,
                Err(e) => {
                    let columns = if flow.is_forced() { 10 } else { 7 };
                    let _ = writeln!(
                        out,
                        "| {} | failed: {}{} |",
                        r.entry.name(),
                        e.replace('|', "\\|"),
                        " |".repeat(columns - 1)
                    );
                    continue;
                }
            };
            let first = |c: &str| o.history.column(c).first().copied().unwrap_or(f64::NAN);
            if flow.is_forced() {
                let _ = writeln!(
                    out,
                    "| {} | {} | {:.2} | {} | {} | {} | {} | {} | {} ({:.1} %) | {:.2} | {:.0} |",
                    r.entry.name(),
                    number(o.get("kinetic_energy_peak")),
                    o.get("kinetic_energy_peak_time"),
                    number(o.get("kinetic_energy")),
                    number(o.get("enstrophy")),
                    number(o.get("forcing_work")),
                    number(o.get("viscous_dissipation")),
                    number(o.get("model_dissipation")),
                    number(o.get("numerical_dissipation")),
                    100.0 * o.get("numerical_dissipation_fraction"),
                    o.slope,
                    o.get("wall_seconds")
                );
            } else {
                let with_model = o.results.get("dissipation_balance_error_with_model");
                let _ = writeln!(
                    out,
                    "| {} | {:.4} | {:.3} | {:.1} | {} | {} | {:.2} | {:.0} |",
                    r.entry.name(),
                    o.get("kinetic_energy") / first("kinetic_energy"),
                    o.get("enstrophy") / first("enstrophy"),
                    o.history.last("max_vorticity").unwrap_or(f64::NAN),
                    number(o.get("dissipation_balance_error")),
                    with_model.map_or("—".into(), |&b| number(b)),
                    o.slope,
                    o.get("wall_seconds")
                );
            }
        }
        let _ = writeln!(out);
    }
    out
}

/// Four decimals, or four significant digits for a small number.
fn number(x: f64) -> String {
    if x == 0.0 || x.abs() >= 0.01 || !x.is_finite() { format!("{x:.4}") } else { format!("{x:.3e}") }
}

/// One line per run: the numbers of the tables.
fn csv(flows: &[Flow], runs: &[Run]) -> String {
    const RESULTS: [&str; 13] = [
        "kinetic_energy",
        "enstrophy",
        "max_vorticity",
        "kinetic_energy_peak",
        "kinetic_energy_peak_time",
        "forcing_work",
        "viscous_dissipation",
        "model_dissipation",
        "numerical_dissipation",
        "numerical_dissipation_fraction",
        "dissipation_balance_error",
        "dissipation_balance_error_with_model",
        "wall_seconds",
    ];
    let mut out = format!("flow,run,{},spectrum_slope,error\n", RESULTS.join(","));
    for r in runs {
        let flow = flows[r.flow].tag();
        match &r.outcome {
            Ok(o) => {
                let value = |c: &str| o.results.get(c).copied().or_else(|| o.history.last(c)).unwrap_or(f64::NAN);
                let cells: Vec<String> = RESULTS.iter().map(|c| format!("{:e}", value(c))).collect();
                let _ = writeln!(out, "{flow},{},{},{:e},", r.entry.name(), cells.join(","), o.slope);
            }
            Err(e) => {
                let empty = vec![""; RESULTS.len() + 1].join(",");
                let _ = writeln!(out, "{flow},{},{empty},\"{}\"", r.entry.name(), e.replace('"', "'"));
            }
        }
    }
    out
}

/// Every finished run's diagnostics at every row.
fn histories(flows: &[Flow], runs: &[Run]) -> String {
    const COLUMNS: [&str; 6] =
        ["t", "kinetic_energy", "enstrophy", "max_vorticity", "model_dissipation", "mean_eddy_viscosity"];
    let mut out = format!("flow,run,{}\n", COLUMNS.join(","));
    for r in runs {
        let Ok(o) = &r.outcome else { continue };
        let columns: Vec<Vec<f64>> = COLUMNS.iter().map(|c| o.history.column(c)).collect();
        for k in 0..o.history.len() {
            let cells: Vec<String> =
                columns.iter().map(|c| format!("{:e}", c.get(k).copied().unwrap_or(f64::NAN))).collect();
            let _ = writeln!(out, "{},{},{}", flows[r.flow].tag(), r.entry.name(), cells.join(","));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_entries_are_the_issues_runs_and_parse_back() {
        let names: Vec<String> = Entry::defaults().iter().map(Entry::name).collect();
        assert_eq!(
            names,
            [
                "delta-les",
                "les-sph",
                "delta-plus",
                "edac",
                "edac+mixing-length",
                "edac+smagorinsky",
                "edac+sps",
                "edac+wall-smagorinsky",
                "edac+wale",
                "edac+smag-mcg",
                "edac+delta-les"
            ]
        );
        for entry in Entry::defaults() {
            assert_eq!(Entry::parse(&entry.name()), Ok(entry));
        }
        assert_eq!(Entry::parse("edac+none"), Ok(Entry { scheme: SchemeName::Edac, model: None }));
        assert_eq!(
            Entry::parse("delta-les+smagorinsky").unwrap_err(),
            "--entries delta-les+smagorinsky: the scheme `delta-les` does not take the model `smagorinsky`; it takes \
             no model (it is a turbulence model itself)"
        );
        assert!(Entry::parse("wcsph+delta-les").unwrap_err().contains("it takes mixing-length, smagorinsky"));
        assert!(
            Entry::parse("edac+k-epsilon")
                .unwrap_err()
                .starts_with("--entries edac+k-epsilon: unknown turbulence model")
        );
    }
}
