//! Snapshots: HDF5 files in PySPH's layout, read back bit for bit, and XDMF side files for
//! ParaView.
//!
//! [`write_snapshot`] writes all particle sets and the solver state to one HDF5 file that
//! PySPH's own `pysph.solver.utils.load()` reads (checked by hand with PySPH 1.0b2: sets,
//! strides, tags, constants and solver data come back with the same bits; `load()` is what
//! PySPH's viewer and `iter_output()` read files with); [`read_snapshot`] gives back the
//! same sets, properties, tags and constants with every `f64` bit-identical, so a run restarted
//! from a snapshot continues exactly as if it had not stopped. [`write_xdmf`] and
//! [`write_xdmf_series`] write the small XML files through which ParaView opens one snapshot
//! or a whole run.
//!
//! # Layout
//!
//! ```text
//! /                                   attrs format = "sph-runtime snapshot",
//! │                                         format_version = 1, dimension = D
//! ├── solver_data                     attrs t (f64), dt (f64), count (int64), rebuilds (int64)
//! └── particles                       attr  set_names (the sets, in order)
//!     └── <set>                       attrs property_names, property_kinds (in order)
//!         ├── arrays
//!         │   ├── x, y[, z]           the position vector `x`, one dataset per component
//!         │   ├── u, v[, w]           the velocity vector `v`, one dataset per component
//!         │   ├── <scalar>            one f64 per particle
//!         │   ├── <vector>, <tensor>  one flat f64 dataset of len × stride values, a particle's
//!         │   │                       components together, tensors row-major (stride D or D·D)
//!         │   ├── tag                 int32: 0 real (PySPH's Local), 2 boundary (PySPH's Ghost)
//!         │   ├── pid                 int32: 0 (PySPH's processor id; a serial run)
//!         │   └── gid                 uint32: the particle's index in the set at this snapshot
//!         ├── xdmf
//!         │   └── x, v                the position and the velocity again, len × D datasets
//!         └── constants
//!             └── <constant>          f64, as many values as the constant has
//! ```
//!
//! Every dataset in `arrays` carries PySPH's attributes: `name` (the dataset's name), `type`
//! (`"double"`, `"int"` or `"unsigned int"`, PySPH's C type names), `stride` (values per
//! particle), `stored` (true) and `default` (0, or `UINT_MAX` for `gid` as in PySPH). Strings
//! are variable-length UTF-8, as h5py writes them, so PySPH reads them as `str`.
//!
//! Notes on the mapping:
//!
//! - Only a *vector* named `x` or `v` is split into components; a scalar `x` is stored as is.
//!   A property whose dataset would collide with another's (a scalar `y` next to the position
//!   `x`, a scalar `w` next to a 3D velocity, anything named `tag`, `pid` or `gid`) is refused
//!   when writing, with both names in the message.
//! - Boundary particles are written with PySPH's `Ghost` tag (2), not 0 and not 1: non-zero,
//!   so that PySPH's `real=True` groups skip them exactly as ours do, and not `Remote` (1),
//!   which PySPH reserves for particles owned by another MPI rank and deletes when it
//!   concatenates the files of a parallel run. Reading maps 0 and 2 back and refuses 1.
//! - PySPH's `pid` and `gid` are written because PySPH's own files have them; they are not
//!   part of a [`ParticleSet`](crate::ParticleSet) and are ignored when reading. `gid` is the
//!   index at the time of the snapshot, not a persistent identity: the neighbour search
//!   reorders particles.
//! - The attributes `format`, `dimension`, `set_names`, `property_names` and `property_kinds`
//!   are ours; PySPH's loader does not look at them. They restore the set order, the property
//!   order and kinds (PySPH's layout alone cannot tell a 2-vector from two scalars) and the
//!   dimension, which is checked: a 3D file read as 2D is an error that says so.
//! - `xdmf` holds the vectors that `arrays` splits into components once more, as `len × D`
//!   datasets: the geometry and velocity of the XDMF files, which ParaView's Xdmf3 readers can
//!   only read that way (a `JOIN` of components crashes them). PySPH's loader reads `arrays`
//!   and `constants` only; our reader reads `arrays`. It costs 2D of the set's columns.
//! - `rebuilds` in `solver_data` is ours: the neighbour-search rebuilds since t = 0, so that a
//!   restarted run's summary counts the whole run; a file without it reads as 0.
//! - PySPH's `load()` picks its reader by the file's extension: name snapshots `*.hdf5`
//!   ([`snapshot_file_name`] gives PySPH's `<name>_<count>.hdf5`), not `*.h5`.
//! - PySPH also gives every dataset an attribute `data = "None"`; its loader ignores it, and
//!   it is not written.
//! - Datasets are contiguous and uncompressed; a snapshot is first written to
//!   `<file>.partial` and renamed when complete, so a crash never leaves a truncated snapshot
//!   under the final name.

mod layout;
mod reader;
mod writer;
mod xdmf;

#[cfg(test)]
mod snapshot_tests;
#[cfg(test)]
mod test_support;

pub use layout::{PropertyLayout, SetLayout, SnapshotLayout};
pub use reader::{read_layout, read_run_settings, read_snapshot};
pub use writer::{write_snapshot, write_snapshot_of_run};
pub use xdmf::{XdmfSnapshot, write_xdmf, write_xdmf_series};

use std::path::{Path, PathBuf};

use crate::error::SphError;

/// The solver's state at a snapshot, as PySPH stores it in the attributes of `solver_data`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolverInfo {
    /// Simulated time.
    pub t: f64,
    /// The time step the solver will take next.
    pub dt: f64,
    /// Number of steps taken.
    pub count: u64,
    /// Rebuilds of the neighbour search since t = 0, so that a restarted run counts the whole
    /// run (an attribute of `solver_data` beside PySPH's; 0 when a file does not say).
    pub rebuilds: u64,
}

/// PySPH's name for the snapshot of step `count` of run `name`: `<name>_<count>.hdf5`, the
/// form its viewer and `get_files()` sort by.
pub fn snapshot_file_name(name: &str, count: u64) -> String {
    format!("{name}_{count}.hdf5")
}

/// `<path>.partial`, beside `path`: where a file is written before it is renamed to `path`.
pub(crate) fn partial_path(path: &Path) -> PathBuf {
    let mut name = path.as_os_str().to_owned();
    name.push(".partial");
    PathBuf::from(name)
}

/// Builds [`SphError::Io`] errors for one file and one action.
#[derive(Debug, Clone)]
pub(crate) struct FileContext {
    file: String,
    action: &'static str,
}

impl FileContext {
    /// The context of `action` on `path`.
    pub(crate) fn new(path: &Path, action: &'static str) -> Self {
        FileContext { file: path.display().to_string(), action }
    }

    /// An error with this context.
    pub(crate) fn err(&self, reason: impl Into<String>) -> SphError {
        SphError::Io { file: self.file.clone(), action: self.action.into(), reason: reason.into() }
    }

    /// Maps an HDF5 result to an error that says what was being done, in one line.
    pub(crate) fn h5<T>(&self, what: impl FnOnce() -> String, r: hdf5::Result<T>) -> crate::Result<T> {
        r.map_err(|e| self.err(format!("{}: {}", what(), plain_reason(&e.to_string()))))
    }
}

/// The C library's errors of a write that ran out of room, said for a user: ENOSPC, EDQUOT,
/// EFBIG.
const OUT_OF_ROOM: [(i32, &str); 3] = [
    (28, "the disk is full (no space left on device)"),
    (122, "the disk quota is exceeded"),
    (27, "the file would pass the largest file this process may write (`ulimit -f`) or the file system holds"),
];

/// What a failed write of the standard library comes to for a user: a full disk, an exceeded
/// quota or file-size limit in the words used for HDF5's; any other error as it is.
pub fn write_failure(e: &std::io::Error) -> String {
    let errno = e.raw_os_error();
    match OUT_OF_ROOM.iter().find(|(code, _)| Some(*code) == errno) {
        Some((_, said)) => said.to_string(),
        None => e.to_string(),
    }
}

/// What an HDF5 library message comes to for a user: a full disk, an exceeded quota or file
/// size limit said as such (HDF5 reports them deep in its call chain, with the C library's
/// `errno = N,`); any other message's first line.
fn plain_reason(message: &str) -> String {
    match OUT_OF_ROOM.iter().find(|(code, _)| message.contains(&format!("errno = {code},"))) {
        Some((_, said)) => said.to_string(),
        None => message.lines().next().unwrap_or_default().trim().to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_full_disk_is_said_in_one_line() {
        let hdf5 = "H5FD__sec2_write(): file write failed: time = Mon Dec 21 2026\n, filename = 'a.partial', \
                    errno = 28, error message = 'No space left on device', buf = 0x1";
        assert_eq!(plain_reason(hdf5), "the disk is full (no space left on device)");
        assert!(plain_reason("errno = 27, error message = 'File too large'").contains("ulimit -f"));
        assert_eq!(plain_reason("unable to create file\nmore"), "unable to create file");
        let full = std::io::Error::from_raw_os_error(28);
        assert_eq!(write_failure(&full), "the disk is full (no space left on device)");
    }

    #[test]
    fn snapshot_names_follow_pysph() {
        assert_eq!(snapshot_file_name("tgv", 120), "tgv_120.hdf5");
    }
}
