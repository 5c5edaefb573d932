//! The snapshots of one run in a directory, for the analysis commands (`sph spectrum`,
//! `sph ftle`): every `*_N.hdf5` but the FTLE command's own `ftle_*` files, checked to be of
//! one run by the settings each snapshot records, so that an analysis never mixes the
//! snapshots of two runs left in one directory.

use std::fs;
use std::path::{Path, PathBuf};

use sph_runtime::io::{SnapshotLayout, read_layout, read_run_settings};

/// A snapshot file with its time, step count and shape.
#[derive(Debug, Clone, PartialEq)]
pub struct Snapshot {
    /// The file.
    pub path: PathBuf,
    /// Its time.
    pub t: f64,
    /// Its step count.
    pub count: u64,
    /// Its sets and properties.
    pub layout: SnapshotLayout,
}

/// The snapshots in `dir`, by step count. An error when there is none, or when two of them
/// record different runs (the program's version aside; a snapshot that records no settings,
/// written by an older version, goes with any run): it names both files and a setting in
/// which they differ.
pub fn of_run(dir: &Path) -> Result<Vec<Snapshot>, String> {
    let entries = fs::read_dir(dir).map_err(|e| format!("{}: cannot read it: {e}", dir.display()))?;
    let mut paths: Vec<PathBuf> = entries.filter_map(|e| e.ok().map(|e| e.path())).collect();
    // In name order, so that the first run found, and the message, are the same every time.
    paths.sort();
    let mut found = Vec::new();
    let mut run: Option<(PathBuf, Vec<(String, String)>)> = None;
    for path in paths {
        let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
        if path.extension().is_none_or(|e| e != "hdf5") || name.starts_with("ftle_") {
            continue;
        }
        let (layout, info) = read_layout(&path).map_err(|e| e.to_string())?;
        let settings: Option<Vec<(String, String)>> = read_run_settings(&path)
            .map_err(|e| e.to_string())?
            .map(|s| s.into_iter().filter(|(name, _)| name != "version").collect());
        if let Some(settings) = settings {
            match &run {
                None => run = Some((path.clone(), settings)),
                Some((first, recorded)) => {
                    if let Some(difference) = difference(recorded, &settings) {
                        return Err(format!(
                            "{} holds the snapshots of more than one run ({} and {} differ in {difference}): give \
                             one snapshot file, or keep each run in its own --out",
                            dir.display(),
                            first.display(),
                            path.display()
                        ));
                    }
                }
            }
        }
        found.push(Snapshot { path, t: info.t, count: info.count, layout });
    }
    if found.is_empty() {
        return Err(format!("{}: no snapshot (*_N.hdf5) in this directory", dir.display()));
    }
    found.sort_by_key(|s| s.count);
    Ok(found)
}

/// The first setting in which two runs' records differ, as `nx: 16 against 24`.
fn difference(a: &[(String, String)], b: &[(String, String)]) -> Option<String> {
    let value = |record: &[(String, String)], name: &str| {
        record.iter().find(|(n, _)| n == name).map(|(_, v)| v.clone()).unwrap_or_else(|| "none".into())
    };
    a.iter().chain(b).map(|(name, _)| name).find_map(|name| {
        let (x, y) = (value(a, name), value(b, name));
        (x != y).then(|| format!("{name}: {x} against {y}"))
    })
}
