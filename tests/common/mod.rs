//! What the end-to-end tests share: the snapshots a run directory holds.

use std::path::{Path, PathBuf};

/// The snapshots of a run directory, by step count.
pub fn snapshots(dir: &Path) -> Vec<PathBuf> {
    let mut files: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "hdf5"))
        .collect();
    files.sort_by_key(|p| p.file_stem().unwrap().to_str().unwrap().rsplit('_').next().unwrap().parse::<u64>().unwrap());
    files
}

/// The final snapshot of a run directory: the one with the largest step count.
pub fn last_snapshot(dir: &Path) -> PathBuf {
    snapshots(dir).pop().unwrap()
}

/// The snapshot of a run directory at time `t` (to 1e-9).
pub fn snapshot_at(dir: &Path, t: f64) -> PathBuf {
    snapshots(dir)
        .into_iter()
        .find(|p| (sph_runtime::io::read_layout(p).unwrap().1.t - t).abs() < 1e-9)
        .unwrap_or_else(|| panic!("no snapshot at t = {t} in {}", dir.display()))
}
