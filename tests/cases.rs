//! Every case of `sph cases`, the same way: its command line, 20 pinned steps, a restart
//! that ends bit-identical, and the same particles on 1, 2 and 4 threads.

use crate::common;

use std::path::Path;

use common::snapshots;
use sph::cases::ALL;
use sph::run::{ParseError, parse, simulate_line};
use sph_runtime::Particles;
use sph_runtime::io::read_snapshot;

/// For every case, the options of a run of well under a second: small, few steps.
const QUICK: &[(&str, &str)] = &[
    ("tgv2d", "--nx 16"),
    ("poiseuille", "--nx 10"),
    ("channel", "--ny 10 --tf 0.01 --turbulence k-epsilon"),
    ("hydrostatic-tank", "--nx 8"),
    ("cavity", "--nx 10"),
    ("dam-break", "--nx 8"),
    ("driven-box", "--nx 20"),
    ("shear-layer", "--nx 16"),
    ("forced-tgv2d", "--nx 16"),
    ("homogeneous", "--nx 8 --turbulence k-epsilon --initial-k 0.01 --initial-epsilon 0.01"),
    ("tgv3d", "--nx 8"),
    ("beltrami", "--nx 8"),
    ("isotropic3d", "--nx 8"),
];

fn quick(case: &str) -> &'static str {
    QUICK
        .iter()
        .find(|(name, _)| *name == case)
        .map(|(_, options)| *options)
        .unwrap_or_else(|| panic!("tests/cases.rs: give the case `{case}` its quick options in QUICK"))
}

fn last<const D: usize>(dir: &Path) -> Particles<D> {
    read_snapshot::<D>(snapshots(dir).last().unwrap()).unwrap().0
}

/// Runs `line` with `--out` a fresh directory, on `threads` threads when given.
fn run_into(line: &str, threads: Option<usize>) -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let line = format!("{line} --quiet --out {}", dir.path().display());
    let run = || simulate_line(&line).unwrap_or_else(|e| panic!("{line}: {e}"));
    match threads {
        Some(n) => rayon::ThreadPoolBuilder::new().num_threads(n).build().unwrap().install(run),
        None => run(),
    };
    dir
}

fn same_particles(dimension: usize, a: &Path, b: &Path) -> bool {
    match dimension {
        2 => last::<2>(a) == last::<2>(b),
        3 => last::<3>(a) == last::<3>(b),
        d => panic!("a {d}D case"),
    }
}

#[test]
fn every_case_has_quick_options_and_a_command_line() {
    let names: Vec<&str> = ALL.iter().map(|c| c.name).collect();
    assert_eq!(QUICK.iter().map(|(n, _)| *n).collect::<Vec<_>>(), names, "QUICK lists the cases in order");
    let listing = sph::cases::list();
    for case in ALL {
        sph::run::command(case).debug_assert();
        assert!(listing.lines().any(|l| l.starts_with(case.name) && l.contains(case.about)), "{listing}");
        let help = sph::run::command(case).render_long_help().to_string();
        for parameter in case.parameters {
            assert!(help.contains(&format!("--{}", parameter.flag())), "{}: --{}", case.name, parameter.flag());
            if let Some(default) = parameter.default {
                assert!(help.contains(&format!("[default: {default}]")), "{}: {default}", case.name);
            }
        }
    }
    assert!(matches!(parse(&[]), Err(ParseError::Help(text)) if text.contains("tgv2d")));
    let words = |line: &str| line.split_whitespace().map(String::from).collect::<Vec<_>>();
    assert!(matches!(parse(&words("tgv2d --help")), Err(ParseError::Clap(_))));
    assert_eq!(
        parse(&words("cavity9")).err().unwrap().to_string(),
        format!("unknown case `cavity9`: the cases are {}", ALL.iter().map(|c| c.name).collect::<Vec<_>>().join(", "))
    );
}

#[test]
fn twenty_steps_of_every_case_are_pinned() {
    let mut pinned = String::new();
    for case in ALL {
        let s = simulate_line(&format!("sph run {} {} --max-steps 20 --quiet", case.name, quick(case.name))).unwrap();
        assert_eq!(s.steps, 20, "{}", case.name);
        pinned += &format!("{} ({}): t = {:.7e}", case.name, s.scheme, s.t_final);
        for (name, value) in &s.results {
            pinned += &format!(", {name} = {value:.7e}");
        }
        pinned += "\n";
    }
    insta::assert_snapshot!(pinned);
}

#[test]
fn every_case_restarts_bit_identical() {
    for case in ALL {
        let line = format!("sph run {} {} --max-steps 12 --outputs 1000", case.name, quick(case.name));
        let whole = run_into(&line, None);
        let files = snapshots(whole.path());
        let middle = &files[files.len() / 2];
        let done = sph_runtime::io::read_layout(middle).unwrap().1.count;
        let rest = 12 - done;
        let resumed = run_into(
            &format!(
                "sph run {} {} --max-steps {rest} --outputs 1000 --restart {}",
                case.name,
                quick(case.name),
                middle.display()
            ),
            None,
        );
        assert!(same_particles(case.dimension, whole.path(), resumed.path()), "{}: the restart differs", case.name);
    }
}

#[test]
fn every_case_is_bit_identical_on_1_2_and_4_threads() {
    for case in ALL {
        let line = format!("sph run {} {} --max-steps 10 --outputs 1", case.name, quick(case.name));
        let one = run_into(&line, Some(1));
        for threads in [2, 4] {
            let other = run_into(&line, Some(threads));
            assert!(
                same_particles(case.dimension, one.path(), other.path()),
                "{}: {threads} threads differ",
                case.name
            );
        }
    }
}
