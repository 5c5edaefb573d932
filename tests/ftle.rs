//! End-to-end: `sph ftle` between snapshots of a short Taylor-Green run.

use crate::common;

use clap::Parser;
use sph::cli::{Cli, Command};

fn command(line: &str) -> Command {
    Cli::try_parse_from(line.split_whitespace()).unwrap().command
}

#[test]
fn forward_and_backward_ftle_of_the_taylor_green_vortex() {
    let dir = tempfile::tempdir().unwrap();
    sph::run::simulate_line(&format!(
        "sph run tgv2d --scheme edac --nx 24 --tf 0.2 --outputs 2 --out {}",
        dir.path().display()
    ))
    .unwrap();
    for (from, to, direction) in [(0.0, 0.2, "forward"), (0.2, 0.0, "backward")] {
        let Command::Ftle(args) = command(&format!("sph ftle {} --from {from} --to {to}", dir.path().display())) else {
            unreachable!()
        };
        let s = sph::ftle::ftle(&args).unwrap();
        assert_eq!(s.direction, direction);
        assert_eq!(s.undefined, 0);
        // An incompressible flow keeps det F = 1, so λ_max(C) ≥ 1 and the FTLE is ≥ 0 (to the
        // SPH estimate's error); the vortex's strain along its separatrices is of order 2πU
        // at most, and at t ≤ 0.2 the exponent is well below it.
        let (_, info) = sph_runtime::io::read_snapshot::<2>(&s.hdf5).unwrap();
        let (field, _) = sph_runtime::io::read_snapshot::<2>(&s.hdf5).unwrap();
        let values = field.get("ftle").unwrap().scalar("ftle").unwrap();
        assert!(
            values.iter().all(|v| v.is_finite() && *v > -0.05 && *v < 2.0 * std::f64::consts::PI),
            "{direction}: {:?}",
            s
        );
        assert!(s.max > 0.5 && s.mean > 0.0, "{direction}: the vortex stretches: {s:?}");
        assert_eq!(info.t, from);
        assert!(std::path::Path::new(&s.png).is_file());
    }
    let Command::Ftle(args) = command(&format!("sph ftle {} --from 0.05 --to 0.2", dir.path().display())) else {
        unreachable!()
    };
    assert_eq!(sph::ftle::ftle(&args).unwrap_err(), "no snapshot at t = 0.05: the snapshots are at t = 0, 0.1, 0.2");
    let Command::Ftle(args) = command(&format!("sph ftle {} --from nan --to 0.2", dir.path().display())) else {
        unreachable!()
    };
    assert_eq!(sph::ftle::ftle(&args).unwrap_err(), "--from NaN: must be a finite time");
    let Command::Ftle(args) = command("sph ftle /no/such/run --from 0 --to 1") else { unreachable!() };
    assert!(sph::ftle::ftle(&args).unwrap_err().starts_with("/no/such/run: cannot read it:"));
}

#[test]
fn across_a_remeshing_there_is_no_flow_map_to_follow() {
    // Remeshed every 10 steps: the particles at t = 0.05 are not those at t = 0, and the
    // new particles' ids are their lattice order, not an average of the old ones.
    let dir = tempfile::tempdir().unwrap();
    sph::run::simulate_line(&format!(
        "sph run tgv2d --scheme wcsph --nx 16 --tf 0.05 --outputs 1 --remesh-every 10 --out {}",
        dir.path().display()
    ))
    .unwrap();
    let Command::Ftle(args) = command(&format!("sph ftle {} --from 0 --to 0.05", dir.path().display())) else {
        unreachable!()
    };
    let e = sph::ftle::ftle(&args).unwrap_err();
    assert!(e.starts_with("set `fluid` was remeshed between t = 0 and t = 0.05"), "{e}");
    let last = common::last_snapshot(dir.path());
    let (particles, _) = sph_runtime::io::read_snapshot::<2>(&last).unwrap();
    let ids = particles.get("fluid").unwrap().scalar("id").unwrap().to_vec();
    let mut sorted = ids.clone();
    sorted.sort_by(f64::total_cmp);
    assert!(sorted.iter().enumerate().all(|(k, id)| *id == k as f64), "ids {ids:?}");
}
