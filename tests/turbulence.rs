//! The eddy-viscosity models and k-ε from the command line: every model on every scheme,
//! pinned numbers, the settings, and the errors; k-ε's decay, positivity and restarts in
//! [`rans`], the regularised models in [`regularised`], the vorticity correction in
//! [`vorticity_correction`] and remeshing in [`remeshing`].

mod rans;
mod regularised;
mod remeshing;
mod vorticity_correction;

use clap::Parser;
use sph::cli::{Cli, Command, Study};
use sph::driver::Summary;

fn try_run(line: &str) -> Result<Summary, String> {
    sph::run::simulate_line(line)
}

fn run(line: &str) -> Summary {
    try_run(line).unwrap_or_else(|e| panic!("{line}: {e}"))
}

/// Eight significant digits.
fn sig8(x: f64) -> String {
    format!("{x:.7e}")
}

const MODELS: [&str; 8] =
    ["mixing-length", "smagorinsky", "sps", "wall-smagorinsky", "wale", "sigma", "smag-mcg", "k-epsilon"];

/// `--turbulence MODEL` and what the model needs: the mixing length and the Langevin model's
/// closure their length (a hundredth of the box, 0.16 Δx at nx 16).
fn model_options(model: &str) -> String {
    match model {
        "mixing-length" | "langevin" => format!("--turbulence {model} --mixing-length 0.01"),
        _ => format!("--turbulence {model}"),
    }
}

#[test]
fn twenty_steps_of_every_model_are_pinned() {
    // tgv2d on edac, nx = 16, Re = 10⁴: the mean and largest ν_t of the last evaluation and
    // the kinetic energy after 20 steps, for every eddy-viscosity model, k-ε and δ-LES-SPH's
    // terms.
    let mut pinned = String::new();
    for model in ["none"].into_iter().chain(MODELS).chain(["delta-les", "langevin"]) {
        let options = model_options(model);
        let s = run(&format!("sph run tgv2d --scheme edac --nx 16 --re 10000 --max-steps 20 {options}"));
        assert_eq!(s.steps, 20);
        pinned += &format!(
            "{model}: mean nu_t = {}, max nu_t = {}, kinetic energy = {}\n",
            sig8(s["mean_eddy_viscosity"]),
            sig8(s["max_eddy_viscosity"]),
            sig8(s["kinetic_energy"])
        );
    }
    insta::assert_snapshot!(pinned);
}

#[test]
fn every_scheme_takes_every_model() {
    // Five steps of each pair: ν_t is positive for every model but σ, which is zero in 2D,
    // and the models' dissipation lowers the kinetic energy below the laminar run's.
    for scheme in ["wcsph", "edac", "tvf", "delta-plus"] {
        let laminar = run(&format!("sph run tgv2d --scheme {scheme} --nx 16 --re 10000 --max-steps 5"));
        for model in MODELS {
            let options = model_options(model);
            let s = run(&format!("sph run tgv2d --scheme {scheme} --nx 16 --re 10000 --max-steps 5 {options}"));
            assert_eq!(s.label("turbulence").unwrap(), model);
            if model == "sigma" {
                assert_eq!(s["max_eddy_viscosity"], 0.0, "{scheme}");
                assert_eq!(s["kinetic_energy"], laminar["kinetic_energy"], "{scheme}: σ should change nothing in 2D");
            } else {
                assert!(s["mean_eddy_viscosity"] > 0.0, "{scheme} {model}: ν_t = {}", s["mean_eddy_viscosity"]);
                assert!(
                    s["kinetic_energy"] < laminar["kinetic_energy"],
                    "{scheme} {model}: {} against {}",
                    s["kinetic_energy"],
                    laminar["kinetic_energy"]
                );
            }
        }
    }
}

#[test]
fn the_filter_width_scales_the_eddy_viscosity() {
    // Smagorinsky's ν_t ∝ Δ²: Δx/√2 halves it. After one PEC step the second evaluation
    // sees velocities that differ by the first step's (tiny) difference in ν_t, hence the 1e-5 (measured 3.4e-6).
    let line = "sph run tgv2d --scheme edac --nx 16 --re 10000 --max-steps 1 --turbulence smagorinsky";
    let dx = run(line);
    let dualsphysics = run(&format!("{line} --filter-width dx-sqrt-d"));
    let ratio = dualsphysics["mean_eddy_viscosity"] / dx["mean_eddy_viscosity"];
    assert!((ratio - 0.5).abs() < 1e-5, "ratio {ratio}");
    let h = run(&format!("{line} --filter-width h --hdx 1.5"));
    assert!(h["mean_eddy_viscosity"] > dx["mean_eddy_viscosity"], "Δ = h = 1.5 Δx should give more");
}

#[test]
fn the_model_constant_scales_the_eddy_viscosity() {
    // ν_t ∝ C_s² for Smagorinsky's model (default 0.12): 0.24 gives 4 times; WALE's C_w likewise.
    // After one PEC step the second evaluation sees velocities that the first's different ν_t
    // changed a little, hence 1e-4 (measured 4.1e-5).
    let line = "sph run tgv2d --scheme edac --nx 16 --re 10000 --max-steps 1";
    for (model, default) in [("smagorinsky", 0.12), ("wale", 0.325)] {
        let base = run(&format!("{line} --turbulence {model}"));
        let doubled = run(&format!("{line} --turbulence {model} --model-constant {}", 2.0 * default));
        let ratio = doubled["mean_eddy_viscosity"] / base["mean_eddy_viscosity"];
        assert!((ratio / 4.0 - 1.0).abs() < 1e-4, "{model}: ratio {ratio}");
    }
    let err = |words: &str| try_run(&format!("{line} {words}")).unwrap_err();
    assert_eq!(
        err("--turbulence k-epsilon --model-constant 0.2"),
        "--model-constant 0.2: `k-epsilon` has no constant to set (the models with one: smagorinsky, sps, \
         wall-smagorinsky, wale, sigma, smag-mcg)"
    );
    assert_eq!(
        err("--turbulence smagorinsky --model-constant -1"),
        "--model-constant -1: C_s of `smagorinsky` must be positive (default 0.12)"
    );
    assert!(err("--model-constant 0.2").starts_with("--model-constant is a setting of a turbulence model"));
}

#[test]
fn the_corrected_gradient_and_the_mixing_length_are_settings() {
    let line = "sph run tgv2d --scheme edac --nx 16 --re 10000 --max-steps 2";
    let plain = run(&format!("{line} --turbulence smagorinsky"));
    let corrected = run(&format!("{line} --turbulence smagorinsky --gradient-correction"));
    // On the periodic lattice the correction changes the gradient only a little.
    let change = (corrected["mean_eddy_viscosity"] / plain["mean_eddy_viscosity"] - 1.0).abs();
    assert!(change > 0.0 && change < 0.05, "relative change {change}");
    // ν_t = L_m² |S|: doubling L_m multiplies ν_t by 4 at the first evaluation.
    let one = run(
        "sph run tgv2d --scheme edac --nx 16 --re 10000 --max-steps 1 --turbulence mixing-length --mixing-length 0.001",
    );
    let two = run(
        "sph run tgv2d --scheme edac --nx 16 --re 10000 --max-steps 1 --turbulence mixing-length --mixing-length 0.002",
    );
    let ratio = two["mean_eddy_viscosity"] / one["mean_eddy_viscosity"];
    assert!((ratio - 4.0).abs() < 1e-5, "ratio {ratio}");
}

#[test]
fn bad_turbulence_settings_are_one_line_errors() {
    let line = "sph run tgv2d --nx 16 --max-steps 1";
    for (extra, expected) in [
        (
            "--turbulence k-omega",
            "unknown turbulence model `k-omega`: the models are none, mixing-length, smagorinsky, sps, wall-smagorinsky, wale, sigma, smag-mcg, delta-les, sph-eps, sph-alpha, k-epsilon, langevin",
        ),
        (
            "--scheme wcsph --turbulence delta-les",
            "the scheme `wcsph` cannot take the turbulence model `delta-les`: it takes mixing-length, smagorinsky, sps, \
             wall-smagorinsky, wale, sigma, smag-mcg, sph-eps, sph-alpha, k-epsilon, langevin (δ-LES-SPH's terms diffuse \
             the pressure EDAC evolves: `--scheme edac`; δ-LES-SPH itself is `--scheme delta-les`)",
        ),
        (
            "--turbulence mixing-length",
            "`--turbulence mixing-length` needs its mixing length: give --mixing-length L_m, a length of the flow \
             (Prandtl's κ y near a wall, about 0.09 of a shear layer's width; Violeau et al. 2002 take it from the flow, \
             not from the particle spacing)",
        ),
        ("--turbulence wale --filter-width 2dx", "unknown filter width `2dx`: the widths are dx, dx-sqrt-d, h"),
        (
            "--turbulence wale --mixing-length 0.1",
            "--mixing-length is a setting of `--turbulence mixing-length` and `langevin`, not of `wale`",
        ),
        ("--turbulence mixing-length --mixing-length -1", "--mixing-length -1: must be a positive length"),
    ] {
        let e = try_run(&format!("{line} {extra}")).unwrap_err();
        assert_eq!(e, expected);
        assert!(!e.contains('\n'));
    }
}

#[test]
fn the_study_writes_its_plots_and_tables() {
    let dir = std::env::temp_dir().join(format!("sph-study-test-{}", std::process::id()));
    let line = format!("sph study eddy-viscosity --nx 8 --tf 0.02 --outputs 2 --schemes edac --out {}", dir.display());
    let Command::Study(Study::EddyViscosity(args)) = Cli::try_parse_from(line.split_whitespace()).unwrap().command
    else {
        panic!("not the eddy-viscosity study")
    };
    sph::study::eddy_viscosity::run(&args).unwrap();
    for file in ["kinetic_energy.png", "eddy_viscosity.png", "table.md", "study.csv", "histories.csv"] {
        assert!(dir.join(file).is_file(), "{file} is missing");
    }
    let table = std::fs::read_to_string(dir.join("table.md")).unwrap();
    // The study's models are the LES eddy-viscosity models; k-ε is not among them.
    for model in ["none"].into_iter().chain(MODELS).filter(|&m| m != "k-epsilon") {
        assert_eq!(table.matches(&format!("| edac | {model} |")).count(), 2, "{model}: one row per Reynolds number");
    }
    let csv = std::fs::read_to_string(dir.join("study.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 2 * 8);
    std::fs::remove_dir_all(&dir).unwrap();

    let unknown = Cli::try_parse_from("sph study k-epsilon".split_whitespace()).unwrap_err().to_string();
    assert!(unknown.contains("unrecognized subcommand 'k-epsilon'"), "{unknown}");
    let mut bad = args.clone();
    bad.schemes = "edac,sph".into();
    assert!(sph::study::eddy_viscosity::run(&bad).unwrap_err().starts_with("unknown scheme `sph`"));
    bad.threads = Some(0);
    assert_eq!(
        sph::study::run(&Study::EddyViscosity(bad.clone())).unwrap_err(),
        "--threads 0: at least one thread is needed"
    );
    bad.threads = None;
    bad.schemes = "edac,delta-les".into();
    assert_eq!(
        sph::study::eddy_viscosity::run(&bad).unwrap_err(),
        "--schemes delta-les: the scheme `delta-les` takes no eddy-viscosity model (it has its own closure); \
         the study compares the models on wcsph, edac, tvf, delta-plus, isph"
    );
}

/// `sph study les` on a tiny box: every figure and table, one row per run and flow, a run
/// read back (not run again) when its record holds the same command, a recorded failure in
/// the table, and the wrong arguments refused before any run.
#[test]
fn the_les_study_writes_its_figures_reads_back_its_runs_and_reports_failures() {
    let dir = std::env::temp_dir().join(format!("sph-les-study-test-{}", std::process::id()));
    let line = format!(
        "sph study les --nx 16 --tf 0.02 --rows 4 --re 1e4,1e6 --entries delta-les,edac,edac+smagorinsky --out {}",
        dir.display()
    );
    let Command::Study(Study::Les(args)) = Cli::try_parse_from(line.split_whitespace()).unwrap().command else {
        panic!("not the LES study")
    };
    sph::study::les::run(&args).unwrap();
    let files = ["kinetic_energy.png", "enstrophy.png", "spectra.png", "table.md", "study.csv", "histories.csv"];
    for file in files.iter().chain(&["vorticity-shear-layer-nx16.png", "vorticity-forced-tgv2d-re1e4-nx16.png"]) {
        assert!(dir.join(file).is_file(), "{file} is missing");
    }
    let table = std::fs::read_to_string(dir.join("table.md")).unwrap();
    for flow in
        ["### forced-tgv2d, Re = 1e4, nx = 16", "### forced-tgv2d, Re = 1e6, nx = 16", "### shear-layer, nx = 16"]
    {
        assert!(table.contains(flow), "{flow}: {table}");
    }
    for run in ["delta-les", "edac", "edac+smagorinsky"] {
        assert_eq!(table.matches(&format!("\n| {run} | ")).count(), 3, "{run}: one row per flow");
    }
    let csv = std::fs::read_to_string(dir.join("study.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 3 * 3);
    // The forced flow starts at rest and takes work from the force; the shear layer loses energy.
    let row = csv.lines().find(|l| l.starts_with("forced-tgv2d-re1e4-nx16,edac,")).unwrap();
    let cells: Vec<f64> = row.split(',').skip(2).take(7).map(|c| c.parse().unwrap()).collect();
    assert!(cells[0] > 0.0 && cells[6] > 0.0, "E_k and the work of the force: {row}");

    // A second study with the same commands runs nothing: the records and figures stay.
    let record = dir.join("runs/shear-layer-nx16/edac/study-record.json");
    let written = std::fs::metadata(&record).unwrap().modified().unwrap();
    sph::study::les::run(&args).unwrap();
    assert_eq!(std::fs::metadata(&record).unwrap().modified().unwrap(), written);
    assert_eq!(std::fs::read_to_string(dir.join("study.csv")).unwrap(), csv);

    // A run recorded as failed (a blow-up, say) is a row that says so, and the rest go on.
    let text = std::fs::read_to_string(&record).unwrap();
    let command = serde_json::from_str::<serde_json::Value>(&text).unwrap()["command"].clone();
    let failed = serde_json::json!({ "command": command, "error": "a non-finite value at t = 0.01" });
    std::fs::write(&record, failed.to_string()).unwrap();
    sph::study::les::run(&args).unwrap();
    let table = std::fs::read_to_string(dir.join("table.md")).unwrap();
    assert!(table.contains("| edac | failed: a non-finite value at t = 0.01 |"), "{table}");
    assert_eq!(table.matches("\n| edac | ").count(), 3);
    std::fs::remove_dir_all(&dir).unwrap();

    let refused = |change: &dyn Fn(&mut sph::cli::LesStudyArgs)| {
        let mut bad = args.clone();
        bad.out = dir.join("never");
        change(&mut bad);
        let e = sph::study::les::run(&bad).unwrap_err();
        assert!(!dir.join("never").join("runs").exists(), "{e}: nothing is run");
        e
    };
    assert_eq!(
        refused(&|a| a.cases = "forced-tgv2d,cavity".into()),
        "--cases forced-tgv2d,cavity: unknown case `cavity`: the study runs forced-tgv2d, shear-layer"
    );
    assert_eq!(refused(&|a| a.re = "1e4,-5".into()), "--re 1e4,-5: `-5` is not a positive Reynolds number");
    assert!(
        refused(&|a| a.runs.entries = Some("edac,tvf+delta-les".into()))
            .contains("does not take the model `delta-les`")
    );
    assert!(refused(&|a| a.nx = "8".into()).contains("at least 16 particles per side"));
    assert_eq!(refused(&|a| a.nx = "16,0".into()), "--nx 16,0: `0` is not a positive number of particles");
    assert_eq!(refused(&|a| a.runs.tf = Some(0.0)), "--tf 0: must be a positive time");
    assert!(refused(&|a| a.runs.entries = Some("edac@epsilon=0.5".into())).contains("epsilon"));
    std::fs::remove_dir_all(&dir).unwrap();
}

/// `sph study regularised` at two resolutions: the options of an entry reach its run, a run
/// that its case refuses (a scheme without walls in the walled box) is a row that says why,
/// remeshing runs around the driven box's cylinder, and the
/// resolution comparison sets every run at the coarse resolution against the reference (the
/// first entry) at the fine one.
#[test]
fn the_regularised_study_compares_two_resolutions_and_reports_refusals() {
    let dir = std::env::temp_dir().join(format!("sph-regularised-study-test-{}", std::process::id()));
    let line = format!(
        "sph study regularised --nx 32,16 --tf 0.02 --rows 4 --cases tgv2d,driven-box \
         --entries delta-plus,delta-plus+sph-eps@epsilon=0.5,wcsph@remesh-every=1,les-sph --out {}",
        dir.display()
    );
    let Command::Study(Study::Regularised(args)) = Cli::try_parse_from(line.split_whitespace()).unwrap().command else {
        panic!("not the regularised study")
    };
    sph::study::regularised::run(&args).unwrap();
    for file in
        ["kinetic_energy.png", "enstrophy.png", "spectra.png", "resolution.png", "vorticity-tgv2d-re1e4-nx16.png"]
    {
        assert!(dir.join(file).is_file(), "{file} is missing");
    }
    let summary = |run: &str| {
        let text = std::fs::read_to_string(dir.join("runs").join(run).join("summary.json")).unwrap();
        serde_json::from_str::<serde_json::Value>(&text).unwrap()
    };
    assert_eq!(summary("tgv2d-re1e4-nx32/delta-plus+sph-eps@epsilon=0.5")["epsilon"], "0.5");
    let table = std::fs::read_to_string(dir.join("table.md")).unwrap();
    assert!(table.contains("| les-sph | failed: the scheme `les-sph` cannot run a flow with walls yet"), "{table}");
    assert!(!table.contains("| wcsph@remesh-every=1 | failed"), "{table}");
    assert!(table.contains("### tgv2d, Re = 1e4: every run at nx = 16 against delta-plus at nx = 32"), "{table}");
    assert!(table.contains("### driven-box: every run at nx = 16 against delta-plus at nx = 32"), "{table}");
    // The reference at the coarse resolution against itself at the fine one: the ratios are
    // those of two resolutions of one scheme, near one at t = 0.02.
    let row = table.lines().filter(|l| l.starts_with("| delta-plus | ")).nth(4).expect("the comparison's rows");
    let cells: Vec<f64> = row.split('|').skip(2).take(3).map(|c| c.trim().parse().unwrap()).collect();
    assert!((cells[0] - 1.0).abs() < 0.05 && cells[2] < 0.5, "{row}");
    std::fs::remove_dir_all(&dir).unwrap();
}
