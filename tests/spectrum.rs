//! End-to-end: `sph spectrum` on a short Taylor-Green run.

use clap::Parser;
use sph::cli::{Cli, Command};
use sph::spectrum::spectrum;

fn spectrum_of(line: &str) -> Result<sph::spectrum::SpectrumSummary, String> {
    let Command::Spectrum(args) = Cli::try_parse_from(line.split_whitespace()).unwrap().command else {
        panic!("not a spectrum command")
    };
    spectrum(&args)
}

#[test]
fn the_taylor_green_vortex_has_its_energy_in_the_first_shell() {
    let dir = tempfile::tempdir().unwrap();
    let summary = sph::run::simulate_line(&format!(
        "sph run tgv2d --scheme edac --nx 24 --tf 0.05 --outputs 1 --out {}",
        dir.path().display()
    ))
    .unwrap();
    for method in ["sph", "shepard", "mls", "m4"] {
        let s = spectrum_of(&format!("sph spectrum {} --method {method} --grid 32", dir.path().display())).unwrap();
        // The vortex is the mode (1, 1): |k| = √2 Δk, shell 1. Its energy is ½⟨|u|²⟩.
        let csv = std::fs::read_to_string(&s.csv).unwrap();
        let first: f64 = csv.lines().nth(2).unwrap().split(',').nth(2).unwrap().parse().unwrap();
        assert!(first > 0.99 * s.total_energy, "{method}: shell 1 holds {first} of {}", s.total_energy);
        // Against the particles' own mean kinetic energy (unit box, unit density).
        // M4' on a grid as fine as the particles keeps it (measured +0.8 %); the kernel rules
        // smooth the vortex with the kernel, support 3h = 1.1 / |k| here, and lose a few
        // per cent of its energy (measured −6.4 % for SPH, Shepard and MLS alike).
        let ratio = s.total_energy / summary["kinetic_energy"];
        if method == "m4" {
            assert!((ratio - 1.0).abs() < 0.02, "{method}: {ratio}");
        } else {
            assert!((0.9..1.0).contains(&ratio), "{method}: {ratio}");
        }
        assert!(std::path::Path::new(&s.png).is_file());
    }
    // A grid beyond the machine's memory, and a box far beyond the particles, are refused
    // before anything is allocated.
    let err = spectrum_of(&format!("sph spectrum {} --grid 100000", dir.path().display())).unwrap_err();
    assert!(err.starts_with("--grid 100000: 100000^2 nodes need about"), "{err}");
    let err = spectrum_of(&format!("sph spectrum {} --lo -1e308 --hi 1e308", dir.path().display())).unwrap_err();
    assert_eq!(err, "--lo -1e308 --hi 1e308: the box must be of finite size, its upper corner above the lower");
    let err = spectrum_of(&format!("sph spectrum {} --lo -1e6 --hi 1e6", dir.path().display())).unwrap_err();
    assert!(err.contains("a periodic box is about the extent of its particles"), "{err}");
}

/// A directory with the snapshots of two runs (one copied in by hand) is refused by the
/// analysis commands, naming the files and a setting that differs; a file of it still works.
#[test]
fn the_snapshots_of_two_runs_are_not_mixed() {
    let (a, b) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    for (dir, nx) in [(&a, 16), (&b, 20)] {
        sph::run::simulate_line(&format!(
            "sph run tgv2d --scheme edac --nx {nx} --tf 0.02 --outputs 2 --out {}",
            dir.path().display()
        ))
        .unwrap();
    }
    let stray = a.path().join("tgv2d_99.hdf5");
    std::fs::copy(b.path().join("tgv2d_0.hdf5"), &stray).unwrap();
    let err = spectrum_of(&format!("sph spectrum {} --grid 16", a.path().display())).unwrap_err();
    assert_eq!(
        err,
        format!(
            "{} holds the snapshots of more than one run ({} and {} differ in nx: 16 against 20): give one snapshot \
             file, or keep each run in its own --out",
            a.path().display(),
            a.path().join("tgv2d_0.hdf5").display(),
            stray.display()
        )
    );
    let Command::Ftle(args) =
        Cli::try_parse_from(format!("sph ftle {} --from 0 --to 0.02", a.path().display()).split_whitespace())
            .unwrap()
            .command
    else {
        unreachable!()
    };
    assert_eq!(sph::ftle::ftle(&args).unwrap_err(), err);
    assert!(spectrum_of(&format!("sph spectrum {} --grid 16", stray.display())).is_ok());
    // A snapshot with a NaN velocity (of a run that blew up) is refused, naming it.
    let (mut particles, info) = sph_runtime::io::read_snapshot::<2>(&stray).unwrap();
    particles.get_mut("fluid").unwrap().vector_mut("v").unwrap()[3].x = f64::NAN;
    let blown = b.path().join("blown_7.hdf5");
    sph_runtime::io::write_snapshot(&blown, &particles, &info).unwrap();
    assert_eq!(
        spectrum_of(&format!("sph spectrum {} --grid 16", blown.display())).unwrap_err(),
        format!(
            "{}: property `v` of set `fluid` is NaN at particle 3: the snapshot is of a run that blew up; take an \
             earlier one",
            blown.display()
        )
    );
}

#[test]
fn bad_input_is_a_one_line_error() {
    let err = spectrum_of("sph spectrum /no/such/dir").unwrap_err();
    assert!(err.starts_with("/no/such/dir: cannot read it:"), "{err}");
    let err = spectrum_of("sph spectrum . --method fft").unwrap_err();
    assert_eq!(err, "unknown interpolation `fft`: the methods are sph, shepard, mls, m4");
    let err = spectrum_of("sph spectrum . --grid 2").unwrap_err();
    assert_eq!(err, "--grid 2: at least 4 nodes per axis are needed");
    let dir = tempfile::tempdir().unwrap();
    let err = spectrum_of(&format!("sph spectrum {}", dir.path().display())).unwrap_err();
    assert!(err.ends_with("no snapshot (*_N.hdf5) in this directory"), "{err}");
}
