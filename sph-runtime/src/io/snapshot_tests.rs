//! Tests of the snapshot files: bit-identical round trips in 1, 2 and 3 dimensions, a
//! restart that continues bit for bit, the on-disk layout read with the hdf5 crate directly,
//! and the error messages for missing, foreign, damaged and mismatched files.

use std::fs;

use hdf5::types::VarLenUnicode;
use hdf5::{File, Group, Location};

use crate::SphError;
use crate::io::test_support::{assert_bit_identical, info, sample};
use crate::io::{
    SnapshotLayout, SolverInfo, read_layout, read_run_settings, read_snapshot, write_snapshot, write_snapshot_of_run,
};
use crate::particles::{Particles, PropertyKind};

fn round_trip<const D: usize>() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("run_7.hdf5");
    let particles = sample::<D>();
    write_snapshot(&path, &particles, &info()).unwrap();
    let (back, back_info) = read_snapshot::<D>(&path).unwrap();
    assert_bit_identical(&particles, &back);
    assert_eq!(back, particles);
    assert_eq!(back_info.t.to_bits(), info().t.to_bits());
    assert_eq!(back_info.dt.to_bits(), info().dt.to_bits());
    assert_eq!(back_info.count, info().count);
    assert_eq!(back_info.rebuilds, info().rebuilds);
    assert!(!dir.path().join("run_7.hdf5.partial").exists(), "the partial file is renamed");
}

/// The run's settings come back as written, in order; a file written without them has none,
/// and its particles are the same either way.
#[test]
fn the_run_settings_travel_with_the_snapshot() {
    let dir = tempfile::tempdir().unwrap();
    let (with, without) = (dir.path().join("with_1.hdf5"), dir.path().join("without_1.hdf5"));
    let particles = sample::<2>();
    let run: Vec<(String, String)> = [("case", "tgv2d"), ("nx", "32"), ("scheme", "edac"), ("kernel", "quintic")]
        .map(|(n, v)| (n.into(), v.into()))
        .to_vec();
    write_snapshot_of_run(&with, &particles, &info(), &run).unwrap();
    write_snapshot(&without, &particles, &info()).unwrap();
    assert_eq!(read_run_settings(&with).unwrap(), Some(run));
    assert_eq!(read_run_settings(&without).unwrap(), None);
    assert_eq!(read_snapshot::<2>(&with).unwrap().0, read_snapshot::<2>(&without).unwrap().0);
    assert!(message(read_run_settings(dir.path().join("none_1.hdf5")).unwrap_err()).contains("none_1.hdf5"));
}

#[test]
fn round_trip_2d_is_bit_identical() {
    round_trip::<2>();
}

#[test]
fn round_trip_3d_is_bit_identical() {
    round_trip::<3>();
}

#[test]
fn round_trip_1d_is_bit_identical() {
    round_trip::<1>();
}

/// A toy deterministic step (x += v dt, v += a dt, rho *= 1 + dt), run 10 steps straight
/// and 4 + restart from a snapshot + 6: the two end states have the same bits.
#[test]
fn a_restarted_run_continues_bit_identically() {
    fn step(p: &mut Particles<3>, dt: f64) {
        let set = p.get_mut("fluid").unwrap();
        let v = set.vector("v").unwrap().to_vec();
        let a = set.vector("a").unwrap().to_vec();
        for (x, v) in set.vector_mut("x").unwrap().iter_mut().zip(&v) {
            *x += v * dt;
        }
        for (v, a) in set.vector_mut("v").unwrap().iter_mut().zip(&a) {
            *v += a * dt;
        }
        for rho in set.scalar_mut("rho").unwrap() {
            *rho *= 1.0 + dt;
        }
    }
    let dt = 1.0e-3 / 3.0;
    let mut straight = sample::<3>();
    for _ in 0..10 {
        step(&mut straight, dt);
    }

    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("run_4.hdf5");
    let mut first = sample::<3>();
    let mut t = 0.0;
    for _ in 0..4 {
        step(&mut first, dt);
        t += dt;
    }
    let snapshot = SolverInfo { t, dt, count: 4, rebuilds: 3 };
    write_snapshot(&path, &first, &snapshot).unwrap();
    drop(first);
    let (mut restarted, at) = read_snapshot::<3>(&path).unwrap();
    assert_eq!(at, snapshot);
    for _ in at.count..10 {
        step(&mut restarted, at.dt);
    }
    assert_bit_identical(&straight, &restarted);
}

fn str_attr(loc: &Location, name: &str) -> String {
    loc.attr(name).unwrap().read_scalar::<VarLenUnicode>().unwrap().as_str().to_string()
}

/// The datasets of `arrays` with PySPH's attributes: (name, type, stride, stored).
fn pysph_attrs(arrays: &Group, name: &str) -> (String, String, i64, bool) {
    let ds = arrays.dataset(name).unwrap();
    (
        str_attr(&ds, "name"),
        str_attr(&ds, "type"),
        ds.attr("stride").unwrap().read_scalar::<i64>().unwrap(),
        ds.attr("stored").unwrap().read_scalar::<bool>().unwrap(),
    )
}

#[test]
fn the_file_has_pysph_layout() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("tgv_3.hdf5");
    write_snapshot(&path, &sample::<3>(), &info()).unwrap();

    let f = File::open(&path).unwrap();
    let mut groups = f.member_names().unwrap();
    groups.sort();
    assert_eq!(groups, ["particles", "solver_data"]);
    let solver = f.group("solver_data").unwrap();
    assert_eq!(solver.attr("t").unwrap().read_scalar::<f64>().unwrap(), info().t);
    assert_eq!(solver.attr("dt").unwrap().read_scalar::<f64>().unwrap(), info().dt);
    assert_eq!(solver.attr("count").unwrap().read_scalar::<i64>().unwrap(), 1 << 40);
    assert_eq!(f.attr("dimension").unwrap().read_scalar::<i64>().unwrap(), 3);

    let mut sets = f.group("particles").unwrap().member_names().unwrap();
    sets.sort();
    assert_eq!(sets, ["fluid", "probe", "wall"]);
    let fluid = f.group("particles/fluid").unwrap();
    let mut children = fluid.member_names().unwrap();
    children.sort();
    // PySPH's two groups, and the position and velocity again as len × 3, for XDMF readers.
    assert_eq!(children, ["arrays", "constants", "xdmf"]);
    let copies = fluid.group("xdmf").unwrap();
    assert_eq!(copies.member_names().unwrap(), ["v", "x"]);
    let x = copies.dataset("x").unwrap();
    assert_eq!(x.shape(), [fluid.group("arrays").unwrap().dataset("x").unwrap().size(), 3]);
    let z: Vec<f64> = fluid.group("arrays").unwrap().dataset("z").unwrap().read_raw().unwrap();
    let rows: Vec<f64> = x.read_raw().unwrap();
    assert!(z.iter().zip(rows.chunks(3)).all(|(z, row)| z.to_bits() == row[2].to_bits()));

    let arrays = fluid.group("arrays").unwrap();
    let mut datasets = arrays.member_names().unwrap();
    datasets.sort();
    assert_eq!(datasets, ["a", "gid", "gradv", "p", "pid", "rho", "tag", "u", "v", "w", "x", "y", "z"]);
    for c in ["x", "y", "z", "u", "v", "w", "rho", "p"] {
        assert_eq!(pysph_attrs(&arrays, c), (c.to_string(), "double".into(), 1, true), "{c}");
        let ds = arrays.dataset(c).unwrap();
        assert_eq!(ds.shape(), [7]);
        assert!(ds.dtype().unwrap().is::<f64>());
        assert_eq!(ds.attr("default").unwrap().read_scalar::<f64>().unwrap(), 0.0);
    }
    assert_eq!(pysph_attrs(&arrays, "a"), ("a".into(), "double".into(), 3, true));
    assert_eq!(pysph_attrs(&arrays, "gradv"), ("gradv".into(), "double".into(), 9, true));
    assert_eq!(arrays.dataset("gradv").unwrap().shape(), [63]);
    assert_eq!(pysph_attrs(&arrays, "tag"), ("tag".into(), "int".into(), 1, true));
    assert_eq!(pysph_attrs(&arrays, "pid"), ("pid".into(), "int".into(), 1, true));
    assert_eq!(pysph_attrs(&arrays, "gid"), ("gid".into(), "unsigned int".into(), 1, true));

    // Values: the velocity's y component is dataset `v`; gradv is row-major.
    let set = sample::<3>();
    let fluid_mem = set.get("fluid").unwrap();
    let v: Vec<f64> = arrays.dataset("v").unwrap().read_raw().unwrap();
    let vy: Vec<f64> = fluid_mem.vector("v").unwrap().iter().map(|v| v[1]).collect();
    assert_eq!(v, vy);
    let gradv: Vec<f64> = arrays.dataset("gradv").unwrap().read_raw().unwrap();
    assert_eq!(gradv[1], fluid_mem.tensor("gradv").unwrap()[0][(0, 1)]);
    let tags: Vec<i32> = arrays.dataset("tag").unwrap().read_raw().unwrap();
    assert_eq!(tags, [0, 0, 2, 0, 0, 0, 2]);
    let tag_ds = arrays.dataset("tag").unwrap();
    assert!(tag_ds.dtype().unwrap().is::<i32>());
    let gid_ds = arrays.dataset("gid").unwrap();
    assert!(gid_ds.dtype().unwrap().is::<u32>());
    assert_eq!(gid_ds.read_raw::<u32>().unwrap(), [0, 1, 2, 3, 4, 5, 6]);
    assert_eq!(gid_ds.attr("default").unwrap().read_scalar::<u32>().unwrap(), u32::MAX);

    let constants = fluid.group("constants").unwrap();
    let mut names = constants.member_names().unwrap();
    names.sort();
    assert_eq!(names, ["dt_cfl", "empty"]);
    let dt_cfl: Vec<f64> = constants.dataset("dt_cfl").unwrap().read_raw().unwrap();
    assert_eq!(dt_cfl[0], 0.25);
    assert_eq!(constants.dataset("empty").unwrap().size(), 0);
}

#[test]
fn a_2d_file_has_no_z_and_no_w() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("tgv_0.hdf5");
    write_snapshot(&path, &sample::<2>(), &info()).unwrap();
    let f = File::open(&path).unwrap();
    let arrays = f.group("particles/fluid/arrays").unwrap();
    let mut datasets = arrays.member_names().unwrap();
    datasets.sort();
    assert_eq!(datasets, ["a", "gid", "gradv", "p", "pid", "rho", "tag", "u", "v", "x", "y"]);
    assert_eq!(pysph_attrs(&arrays, "a").2, 2);
    assert_eq!(pysph_attrs(&arrays, "gradv").2, 4);
}

#[test]
fn read_layout_gives_the_shape_without_values() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("tgv_0.hdf5");
    let particles = sample::<2>();
    write_snapshot(&path, &particles, &info()).unwrap();
    let (shape, at) = read_layout(&path).unwrap();
    assert_eq!(shape, SnapshotLayout::of(&particles));
    assert_eq!(at, info());
    assert_eq!(shape.sets[1].len, 7);
    assert_eq!(shape.sets[2].len, 0);
}

fn message(e: SphError) -> String {
    assert!(matches!(e, SphError::Io { .. }), "{e:?}");
    e.to_string()
}

#[test]
fn a_missing_file_is_named() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("nothing_0.hdf5");
    let e = message(read_snapshot::<2>(&path).unwrap_err());
    assert_eq!(e, format!("cannot read snapshot `{}`: the file does not exist", path.display()));
}

#[test]
fn a_file_that_is_not_hdf5_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("notes.hdf5");
    fs::write(&path, "t = 0.5\n".repeat(200)).unwrap();
    let e = message(read_snapshot::<2>(&path).unwrap_err());
    assert_eq!(e, format!("cannot read snapshot `{}`: it is not an HDF5 file (no HDF5 signature)", path.display()));
    let e = message(read_snapshot::<2>(dir.path()).unwrap_err());
    assert!(e.ends_with("it is a directory, not a file"), "{e}");
}

#[test]
fn a_3d_file_read_as_2d_says_so() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("tgv_0.hdf5");
    write_snapshot(&path, &sample::<3>(), &info()).unwrap();
    let e = message(read_snapshot::<2>(&path).unwrap_err());
    assert_eq!(e, format!("cannot read snapshot `{}`: it holds a 3D snapshot, but it was read as 2D", path.display()));
}

#[test]
fn an_hdf5_file_of_someone_else_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("other.hdf5");
    File::create(&path).unwrap().create_group("particles").unwrap();
    let e = message(read_snapshot::<2>(&path).unwrap_err());
    assert!(e.contains("its root group has no `format` attribute: it was not written by sph-runtime"), "{e}");
}

/// Writes the sample, then lets `damage` change the file.
fn damaged(damage: impl FnOnce(&File)) -> (tempfile::TempDir, std::path::PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("tgv_0.hdf5");
    write_snapshot(&path, &sample::<2>(), &info()).unwrap();
    damage(&File::open_rw(&path).unwrap());
    (dir, path)
}

#[test]
fn a_missing_group_or_dataset_is_named() {
    let (_dir, path) = damaged(|f| f.unlink("solver_data").unwrap());
    let e = message(read_snapshot::<2>(&path).unwrap_err());
    assert!(e.ends_with(": group `solver_data` is missing"), "{e}");

    let (_dir, path) = damaged(|f| f.unlink("particles/fluid/arrays").unwrap());
    let e = message(read_snapshot::<2>(&path).unwrap_err());
    assert!(e.ends_with(": group `particles/fluid/arrays` is missing"), "{e}");

    let (_dir, path) = damaged(|f| f.unlink("particles/fluid/arrays/u").unwrap());
    let e = message(read_snapshot::<2>(&path).unwrap_err());
    assert!(e.ends_with(": dataset `particles/fluid/arrays/u` is missing"), "{e}");

    let (_dir, path) = damaged(|f| f.unlink("particles/wall").unwrap());
    let e = message(read_snapshot::<2>(&path).unwrap_err());
    assert!(e.ends_with(": group `particles/wall` is missing"), "{e}");
}

#[test]
fn a_remote_tag_or_wrong_length_is_refused() {
    let (_dir, path) = damaged(|f| {
        let tag = f.dataset("particles/fluid/arrays/tag").unwrap();
        tag.write_raw(&[0i32, 0, 1, 0, 0, 0, 0]).unwrap();
    });
    let e = message(read_snapshot::<2>(&path).unwrap_err());
    assert!(
        e.ends_with(
            ": particle 2 of set `fluid` has tag 1 (PySPH's Remote: a particle of another \
             MPI rank); only 0 (real) and 2 (boundary) are read"
        ),
        "{e}"
    );

    let (_dir, path) = damaged(|f| {
        let arrays = f.group("particles/fluid/arrays").unwrap();
        arrays.unlink("rho").unwrap();
        arrays.new_dataset::<f64>().shape(6).create("rho").unwrap();
    });
    let e = message(read_snapshot::<2>(&path).unwrap_err());
    assert!(e.ends_with(": dataset `particles/fluid/arrays/rho` has shape [6], expected 7 values"), "{e}");

    let (_dir, path) = damaged(|f| {
        let arrays = f.group("particles/fluid/arrays").unwrap();
        arrays.unlink("rho").unwrap();
        arrays.new_dataset::<f32>().shape(7).create("rho").unwrap();
    });
    let e = message(read_snapshot::<2>(&path).unwrap_err());
    assert!(e.contains("dataset `particles/fluid/arrays/rho` holds 4-byte values"), "{e}");
}

#[test]
fn colliding_names_are_refused_before_writing() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("bad_0.hdf5");
    let mut particles = sample::<3>();
    particles.get_mut("fluid").unwrap().add_property("w", PropertyKind::Scalar).unwrap();
    let e = message(write_snapshot(&path, &particles, &info()).unwrap_err());
    assert_eq!(
        e,
        format!(
            "cannot write snapshot `{}`: particle set `fluid`: scalar property `w` and \
             vector property `v` (written as datasets u, v, w) would both be stored in \
             dataset `w`",
            path.display()
        )
    );
    assert!(!path.exists());

    let mut particles = sample::<2>();
    particles.get_mut("wall").unwrap().set_constant("tag", vec![1.0]);
    let e = message(write_snapshot(&path, &particles, &info()).unwrap_err());
    assert!(e.contains("constant `tag` of particle set `wall`"), "{e}");
}

#[test]
fn writing_into_a_missing_folder_names_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("no/such/folder/tgv_0.hdf5");
    let e = message(write_snapshot(&path, &sample::<2>(), &info()).unwrap_err());
    assert!(e.starts_with(&format!("cannot write snapshot `{}`: creating", path.display())), "{e}");
}

/// Writes sample files for checking by hand with h5dump, h5py, PySPH or ParaView:
/// `SPH_IO_SAMPLE_DIR=/tmp/s cargo test -p sph-runtime --lib write_sample_files -- --ignored`.
#[test]
#[ignore = "writes files for inspection by hand"]
fn write_sample_files() {
    let dir = std::path::PathBuf::from(std::env::var("SPH_IO_SAMPLE_DIR").unwrap());
    fs::create_dir_all(&dir).unwrap();
    let mut series = Vec::new();
    for (count, t) in [(0u64, 0.0), (10, 0.5)] {
        let info = SolverInfo { t, dt: 0.05, count, rebuilds: 0 };
        let name3 = crate::io::snapshot_file_name("sample3d", count);
        let p3 = sample::<3>();
        write_snapshot(dir.join(&name3), &p3, &info).unwrap();
        crate::io::write_xdmf(dir.join(format!("sample3d_{count}.xdmf")), &name3, &p3, &info).unwrap();
        series.push(crate::io::XdmfSnapshot::of(name3, &p3, &info));
        let name2 = crate::io::snapshot_file_name("sample2d", count);
        let p2 = sample::<2>();
        write_snapshot(dir.join(&name2), &p2, &info).unwrap();
        crate::io::write_xdmf(dir.join(format!("sample2d_{count}.xdmf")), &name2, &p2, &info).unwrap();
    }
    crate::io::write_xdmf_series(dir.join("sample3d.xdmf"), &series).unwrap();
}
