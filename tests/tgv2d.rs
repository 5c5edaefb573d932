//! End-to-end: `sph run tgv2d` as the command line runs it, on small resolutions.

use crate::common;

use std::path::Path;

use common::{last_snapshot, snapshot_at};
use sph::run::simulate_line as simulate;
use sph_runtime::io::read_snapshot;

#[test]
fn a_restarted_run_ends_bit_identical_to_an_uninterrupted_one() {
    let whole = tempfile::tempdir().unwrap();
    let base = "sph run tgv2d --scheme wcsph --nx 16 --re 100 --tf 0.02 --outputs 2";
    let uninterrupted = simulate(&format!("{base} --out {}", whole.path().display())).unwrap();
    let middle = snapshot_at(whole.path(), 0.01);
    let resumed = tempfile::tempdir().unwrap();
    let summary =
        simulate(&format!("{base} --out {} --restart {}", resumed.path().display(), middle.display())).unwrap();
    let (a, info_a) = read_snapshot::<2>(last_snapshot(whole.path())).unwrap();
    let (b, info_b) = read_snapshot::<2>(last_snapshot(resumed.path())).unwrap();
    // The time, the step and the rebuilds counted over the whole run.
    assert_eq!(info_a, info_b);
    assert!(a == b, "the restarted run differs from the uninterrupted one");
    assert_eq!((summary.steps, summary.rebuilds), (uninterrupted.steps, uninterrupted.rebuilds));
    // With the default neighbour skin the lists are kept over several steps, so the restart
    // took up lists built before the snapshot (from `x_nnps`) and not only fresh ones.
    let before = read_snapshot::<2>(&middle).unwrap().1;
    let steps = info_b.count - before.count;
    assert!(summary.rebuilds - before.rebuilds < steps, "{} rebuilds in {steps} steps", summary.rebuilds);
    assert!(a.get("fluid").unwrap().has("x_nnps"));
}

/// Without a skin, and restarted in place: the run's directory ends as the uninterrupted
/// run's, its XDMF series listing every snapshot.
#[test]
fn a_restarted_run_without_a_skin_ends_bit_identical_too() {
    let whole = tempfile::tempdir().unwrap();
    let base = "sph run tgv2d --scheme edac --nx 16 --re 100 --skin 0";
    simulate(&format!("{base} --tf 0.02 --outputs 2 --out {}", whole.path().display())).unwrap();
    let parts = tempfile::tempdir().unwrap();
    simulate(&format!("{base} --tf 0.01 --outputs 1 --out {}", parts.path().display())).unwrap();
    let middle = snapshot_at(parts.path(), 0.01);
    let restart = format!("--restart {} --tf 0.02 --outputs 2", middle.display());
    simulate(&format!("sph run tgv2d {restart} --out {}", parts.path().display())).unwrap();
    let (a, _) = read_snapshot::<2>(last_snapshot(whole.path())).unwrap();
    let (b, _) = read_snapshot::<2>(last_snapshot(parts.path())).unwrap();
    assert!(a == b, "the restarted run differs from the uninterrupted one");
    assert!(!a.get("fluid").unwrap().has("x_nnps"));
    let series = |dir: &Path| {
        let xdmf = std::fs::read_to_string(dir.join("tgv2d.xdmf")).unwrap();
        xdmf.lines().filter(|l| l.contains("<Time ")).map(str::trim).map(String::from).collect::<Vec<_>>()
    };
    assert_eq!(series(parts.path()).len(), 3);
    assert_eq!(series(parts.path()), series(whole.path()));
}

/// A restart is the run it continues: the options left out come from the snapshot (here the
/// resolution, the scheme and the Reynolds number), one that contradicts it is refused with
/// both values, and only the free ones (tf, outputs, out, threads, ...) may change.
#[test]
fn a_restart_takes_its_settings_from_the_snapshot_and_refuses_others() {
    let whole = tempfile::tempdir().unwrap();
    let base = "sph run tgv2d --scheme edac --nx 16 --re 100 --tf 0.02 --outputs 2 --kernel wendland-c2";
    simulate(&format!("{base} --out {}", whole.path().display())).unwrap();
    let middle = snapshot_at(whole.path(), 0.01);
    let settings = sph_runtime::io::read_run_settings(&middle).unwrap().unwrap();
    for (name, value) in [("case", "tgv2d"), ("nx", "16"), ("re", "100"), ("scheme", "edac"), ("integrator", "pec")] {
        assert!(settings.contains(&(name.into(), value.into())), "{name} = {value} in {settings:?}");
    }
    assert!(!settings.iter().any(|(name, _)| name == "tf" || name == "out"), "tf and out are free: {settings:?}");

    // Nothing but the snapshot, another directory and thread count: the same run.
    let resumed = tempfile::tempdir().unwrap();
    let shown = middle.display();
    let summary = simulate(&format!(
        "sph run tgv2d --tf 0.02 --outputs 2 --threads 1 --out {} --restart {shown}",
        resumed.path().display()
    ))
    .unwrap();
    assert_eq!(
        (summary.get("nx"), summary.scheme.as_str(), summary.kernel.as_str()),
        (Some(16.0), "edac", "wendland-c2")
    );
    let (a, _) = read_snapshot::<2>(last_snapshot(whole.path())).unwrap();
    let (b, _) = read_snapshot::<2>(last_snapshot(resumed.path())).unwrap();
    assert!(a == b, "the restart differs from the uninterrupted run");
    // The same values spelt otherwise are the same values.
    let again = tempfile::tempdir().unwrap();
    simulate(&format!("sph run tgv2d --re 1e2 --nx 16 --out {} --restart {shown}", again.path().display())).unwrap();

    let refused = |flags: &str| {
        let line = format!("sph run tgv2d {flags} --restart {shown}");
        simulate(&line).expect_err(&line)
    };
    let continues = "a restart continues its run (leave the option out, or start a new run without --restart)";
    assert_eq!(refused("--nx 24"), format!("--nx 24: the snapshot {shown} is of a run with --nx 16; {continues}"));
    assert_eq!(
        refused("--scheme wcsph"),
        format!("--scheme wcsph: the snapshot {shown} is of a run with --scheme edac; {continues}")
    );
    assert!(refused("--re 400").starts_with("--re 400: the snapshot"));
    assert!(refused("--kernel quintic").contains("is of a run with --kernel wendland-c2"));
    assert!(refused("--integrator rk4").contains("is of a run with --integrator pec"));
    assert!(refused("--turbulence smagorinsky").contains("is of a run with --turbulence none"));
    assert_eq!(
        refused("--dt 0.001"),
        format!("--dt 0.001: the snapshot {shown} is of a run without --dt; {continues}")
    );
    let other = simulate(&format!("sph run cavity --restart {shown}")).unwrap_err();
    assert_eq!(other, format!("--restart {shown}: the snapshot is of a `tgv2d` run, not of `cavity`"));
}

/// A second run into a directory with a run's files is refused, unless it continues that run
/// or `--overwrite` replaces it; either way the directory then holds one run's snapshots.
#[test]
fn two_runs_cannot_share_a_directory() {
    let dir = tempfile::tempdir().unwrap();
    let shown = dir.path().display();
    let base = "sph run tgv2d --scheme edac --re 100 --tf 0.02 --outputs 2";
    simulate(&format!("{base} --nx 16 --out {shown}")).unwrap();
    let e = simulate(&format!("{base} --nx 20 --out {shown}")).unwrap_err();
    assert!(e.starts_with(&format!("--out {shown} holds the files of another run (")), "{e}");
    assert!(e.ends_with("or replace it with --overwrite"), "{e}");
    let snapshot = last_snapshot(dir.path());
    simulate(&format!("sph run tgv2d --tf 0.03 --outputs 3 --out {shown} --restart {}", snapshot.display())).unwrap();
    simulate(&format!("{base} --nx 20 --out {shown} --overwrite")).unwrap();
    let (particles, _) = read_snapshot::<2>(last_snapshot(dir.path())).unwrap();
    assert_eq!(particles.get("fluid").unwrap().len(), 400, "the new run's snapshots");
    let snapshots = std::fs::read_dir(dir.path())
        .unwrap()
        .filter(|e| e.as_ref().unwrap().path().extension().is_some_and(|x| x == "hdf5"));
    assert_eq!(snapshots.count(), 3, "t = 0, 0.01 and 0.02 of the new run alone");
    assert!(!dir.path().join(".sph-run.lock").exists());
}

#[test]
fn bad_arguments_are_one_line_errors() {
    let cases = [
        (
            "sph run tgv2d --scheme sph",
            "unknown scheme `sph`: the schemes are wcsph, edac, tvf, delta-plus, delta-les, les-sph, isph",
        ),
        ("sph run tgv2d --nx 1", "--nx 1: the resolution must be at least 2 particles per side"),
        ("sph run tgv2d --re -100", "--re -100: must be a positive number"),
        ("sph run tgv2d --tf 0", "--tf 0: must be a positive number"),
        ("sph run tgv2d --hdx 1e300", "--hdx 1e300: the smoothing length h / Δx must be in [0.5, 4)"),
        ("sph run tgv3d --hdx 0.1", "--hdx 0.1: the smoothing length h / Δx must be in [0.5, 4)"),
        (
            "sph run tgv2d --kernel spline",
            "kernel: unknown kernel `spline`; the kernels are: cubic, quintic, wendland-c2, wendland-c4, wendland-c6, gaussian",
        ),
        (
            "sph run tgv2d --outputs 18446744073709551615",
            "--outputs 18446744073709551615 with --rows-per-output 1: more than 10000000 diagnostics rows",
        ),
        (
            "sph run tgv2d --rows-per-output 0",
            "--rows-per-output 0: every snapshot has its diagnostics row, so at least 1",
        ),
        ("sph run tgv2d --skin -0.1", "--skin -0.1: the neighbour skin is a fraction of h in [0, 1]"),
        (
            "sph run tgv2d --integrator leapfrog",
            "unknown integrator `leapfrog`: the integrators are euler, pec, epec, rk2, rk4, verlet",
        ),
        ("sph run tgv2d --max-steps 0", "--max-steps 0: at least one step (leave the option out to run to --tf)"),
        (
            "sph run tgv2d --gradient-correction",
            "--gradient-correction is a setting of a turbulence model, and the run has none: give --turbulence MODEL \
             (`sph run CASE --help` lists them)",
        ),
        (
            "sph run tgv2d --filter-width bogus",
            "--filter-width is a setting of a turbulence model, and the run has none: give --turbulence MODEL \
             (`sph run CASE --help` lists them)",
        ),
        (
            "sph run tgv2d --mixing-length 0.1",
            "--mixing-length is a setting of a turbulence model, and the run has none: give --turbulence MODEL \
             (`sph run CASE --help` lists them)",
        ),
        (
            "sph run tgv2d --scheme delta-les --filter-width h",
            "--filter-width: the scheme `delta-les` has its own length, l = 2h",
        ),
        (
            "sph run tgv2d --scheme edac --turbulence delta-les --filter-width h",
            "--filter-width h: δ-LES-SPH's terms have their own length, l = 2h",
        ),
    ];
    // Values clap refuses: its message, with what the option takes.
    for (line, message) in [
        (
            "sph run tgv2d --outputs -1",
            "invalid value '-1' for '--outputs <OUTPUTS>': must be a whole number ≥ 0, not `-1`",
        ),
        (
            "sph run tgv2d --max-steps -5",
            "invalid value '-5' for '--max-steps <MAX_STEPS>': must be a whole number ≥ 0",
        ),
        ("sph run tgv2d --threads 0", "invalid value '0' for '--threads <THREADS>': at least one thread is needed"),
        ("sph run tgv2d --threads -2", "invalid value '-2' for '--threads <THREADS>': must be a whole number ≥ 1"),
    ] {
        let err = simulate(line).unwrap_err();
        assert!(err.contains(message), "{line}: {err}");
    }
    let names: Vec<&str> = sph::cases::ALL.iter().map(|c| c.name).collect();
    let unknown = format!("unknown case `tgv4d`: the cases are {}", names.join(", "));
    assert_eq!(simulate("sph run tgv4d").unwrap_err(), unknown);
    for (line, message) in cases {
        let err = simulate(line).unwrap_err();
        assert_eq!(err, message, "{line}");
        assert!(!err.contains('\n'));
    }
    // A run refused after its --out was made leaves no directory behind.
    let parent = tempfile::tempdir().unwrap();
    let out = parent.path().join("new/run");
    let err = simulate(&format!("sph run tgv2d --nx 100000 --out {}", out.display())).unwrap_err();
    assert!(err.contains("more than the") && err.ends_with("lower the resolution"), "{err}");
    assert!(!parent.path().join("new").exists(), "the refused run left its directory");
    let err = simulate("sph run tgv2d --out /proc/no-such-dir/out").unwrap_err();
    assert!(err.starts_with("--out /proc/no-such-dir/out: cannot write there:"), "{err}");
}

/// A time step a few times the stable one: the kinetic energy grows (warned), then the run
/// blows up, naming the step, the time, the set and the last good snapshot, and leaving a
/// summary marked failed.
#[test]
fn a_blow_up_is_warned_of_names_where_it_happened_and_keeps_the_last_snapshot_and_a_summary() {
    let dir = tempfile::tempdir().unwrap();
    let err = simulate(&format!(
        "sph run tgv2d --scheme wcsph --nx 16 --tf 3 --dt 0.006 --outputs 30 --out {}",
        dir.path().display()
    ))
    .unwrap_err();
    assert!(err.starts_with("step "), "{err}");
    assert!(err.contains("of set `fluid` moved") && err.contains("the run has blown up"), "{err}");
    let last = err.split("the last good snapshot is ").nth(1).expect("names the last snapshot");
    assert!(Path::new(last).is_file(), "{last}");
    read_snapshot::<2>(last).unwrap();
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.path().join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["failed"].as_str(), Some(err.as_str()));
    assert_eq!(summary["stopped_early"], true);
    let warnings: Vec<&str> = summary["warnings"].as_array().unwrap().iter().map(|w| w.as_str().unwrap()).collect();
    assert!(
        warnings.iter().any(|w| w.starts_with("the kinetic energy grew to ") && w.contains("nothing puts energy")),
        "{warnings:?}"
    );
    assert!(warnings.iter().any(|w| w.contains("a weakly compressible fluid is not nearly incompressible")));
}

/// A file system of 300 kB (a tmpfs, which needs root to mount; skipped with a message
/// otherwise) takes the first snapshots of an nx 16 run and then is full: the run stops with one
/// line that says so and names the last good snapshot, which reads back.
#[test]
fn a_full_disk_is_one_line_naming_the_last_good_snapshot() {
    let mount = tempfile::tempdir().unwrap();
    let mounted = std::process::Command::new("mount")
        .args(["-t", "tmpfs", "-o", "size=300k", "tmpfs"])
        .arg(mount.path())
        .stderr(std::process::Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    if !mounted {
        eprintln!("skipped: cannot mount a small tmpfs here (needs root), so no full disk to write to");
        return;
    }
    struct Unmount<'a>(&'a Path);
    impl Drop for Unmount<'_> {
        fn drop(&mut self) {
            let _ = std::process::Command::new("umount").arg(self.0).status();
        }
    }
    let _unmount = Unmount(mount.path());
    let out = mount.path().join("run");
    let err =
        simulate(&format!("sph run tgv2d --nx 16 --tf 1 --outputs 20 --quiet --out {}", out.display())).unwrap_err();
    assert!(!err.contains('\n'), "{err}");
    assert!(err.contains("the disk is full (no space left on device)"), "{err}");
    let last = err.split("the last good snapshot is ").nth(1).expect("names the last snapshot");
    read_snapshot::<2>(last).unwrap();
    assert!(!out.join(".sph-run.lock").exists());
}

/// SIGTERM (what a batch system sends at the end of a job's time) stops a run as Ctrl-C does:
/// a last snapshot, the summary marked `stopped_early`, an error line naming the snapshot.
#[test]
fn sigterm_stops_a_run_with_its_last_snapshot_and_summary() {
    let dir = tempfile::tempdir().unwrap();
    let child = std::process::Command::new(env!("CARGO_BIN_EXE_sph"))
        .args(["run", "tgv2d", "--scheme", "edac", "--nx", "24", "--tf", "1000", "--outputs", "100000", "--quiet"])
        .arg("--out")
        .arg(dir.path())
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // Running: the snapshot at t = 0 and the first ones after it are written.
    let started = std::time::Instant::now();
    while common::snapshots(dir.path()).len() < 3 {
        assert!(started.elapsed().as_secs() < 120, "the run wrote no snapshots");
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    let killed = std::process::Command::new("kill").args(["-TERM", &child.id().to_string()]).status().unwrap();
    assert!(killed.success());
    let output = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(!output.status.success(), "a stopped run is not a finished one");
    assert!(stderr.contains("error: stopped at t = ") && stderr.contains("the last snapshot is"), "{stderr}");
    let summary = std::fs::read_to_string(dir.path().join("summary.json")).unwrap();
    assert!(summary.contains("\"stopped_early\": true"), "{summary}");
    assert!(!dir.path().join(".sph-run.lock").exists(), "the claim ends with the run");
}
