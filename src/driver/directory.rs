//! One run per output directory. A run claims its `--out` with a lock file holding its
//! process id, released when the run ends on any path (the claim's `Drop`); a lock whose
//! process is gone (a run killed outright) is stale and taken over. A directory that holds
//! another run's files is refused, unless the run continues that run (`--restart` from one of
//! its snapshots) or `--overwrite` clears them first: the snapshots of two runs never mix. A
//! run refused before it wrote anything removes the directories it made for `--out`.

use std::fs;
use std::path::{Path, PathBuf};

/// The lock file's name.
const LOCK: &str = ".sph-run.lock";

/// The extensions of the files a run writes (snapshots, XDMF, tables, figures, the summary),
/// which `--overwrite` removes; sub-directories and other files stay.
const RUN_FILES: [&str; 6] = ["hdf5", "xdmf", "csv", "png", "json", "partial"];

/// A claimed output directory; the claim ends when this is dropped.
#[derive(Debug)]
pub struct Claim {
    lock: PathBuf,
}

impl Drop for Claim {
    fn drop(&mut self) {
        let _ = fs::remove_file(&self.lock);
    }
}

/// Claims `dir` for a run: refused while another live run holds it, or when it holds another
/// run's files and the run neither continues it (`restart` is a snapshot in `dir`) nor
/// `overwrite`s it.
pub fn claim(dir: &Path, restart: Option<&Path>, overwrite: bool) -> Result<Claim, String> {
    let shown = dir.display();
    let lock = dir.join(LOCK);
    if let Ok(text) = fs::read_to_string(&lock) {
        let holder = text.trim().parse::<u32>().ok();
        match holder {
            Some(pid) if running(pid) => {
                return Err(format!(
                    "--out {shown}: another run (process {pid}) is writing there; wait for it to end, or choose \
                     another --out (if no run is writing there, remove {})",
                    lock.display()
                ));
            }
            _ => eprintln!("note: --out {shown}: a stale lock of a run that is no longer running was removed"),
        }
    }
    let continues = restart.is_some_and(|file| same_dir(file.parent().unwrap_or(Path::new(".")), dir));
    let files = run_files(dir)?;
    if !files.is_empty() && !continues {
        if !overwrite {
            let snapshots = files.iter().filter(|f| f.extension().is_some_and(|e| e == "hdf5")).count();
            return Err(format!(
                "--out {shown} holds the files of another run ({} files, {snapshots} snapshots); choose another \
                 --out, continue that run with --restart {shown}/SNAPSHOT, or replace it with --overwrite",
                files.len()
            ));
        }
        for file in &files {
            fs::remove_file(file).map_err(|e| format!("--overwrite: cannot remove {}: {e}", file.display()))?;
        }
    }
    fs::write(&lock, std::process::id().to_string())
        .map_err(|e| format!("--out {shown}: cannot write the lock {}: {e}", lock.display()))?;
    Ok(Claim { lock })
}

/// The files of a run in `dir`, by extension, sorted.
fn run_files(dir: &Path) -> Result<Vec<PathBuf>, String> {
    let entries = fs::read_dir(dir).map_err(|e| format!("--out {}: cannot read it: {e}", dir.display()))?;
    let mut files: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_file() && p.extension().and_then(|e| e.to_str()).is_some_and(|e| RUN_FILES.contains(&e)))
        .collect();
    files.sort();
    Ok(files)
}

/// True when `a` and `b` name one directory (an empty `a` is the current one).
pub(crate) fn same_dir(a: &Path, b: &Path) -> bool {
    let a = if a.as_os_str().is_empty() { Path::new(".") } else { a };
    match (a.canonicalize(), b.canonicalize()) {
        (Ok(a), Ok(b)) => a == b,
        _ => false,
    }
}

/// True while process `pid` runs (Linux's /proc; where there is none, a lock is held until
/// its file is removed by hand: the error says where it is).
fn running(pid: u32) -> bool {
    if !Path::new("/proc/self").exists() {
        return true;
    }
    Path::new(&format!("/proc/{pid}")).exists()
}

/// The outermost directory of `dir` (itself or an ancestor) that does not exist yet.
pub(crate) fn first_missing(dir: &Path) -> Option<PathBuf> {
    dir.ancestors().take_while(|a| !a.as_os_str().is_empty() && !a.exists()).last().map(Path::to_path_buf)
}

/// Removes `dir` if it holds nothing but empty directories.
pub(crate) fn remove_empty(dir: &Path) {
    if let Ok(entries) = fs::read_dir(dir) {
        for entry in entries.flatten() {
            if entry.path().is_dir() {
                remove_empty(&entry.path());
            }
        }
    }
    let _ = fs::remove_dir(dir);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_directory_is_one_runs() {
        let dir = tempfile::tempdir().unwrap();
        let d = dir.path();
        let first = claim(d, None, false).unwrap();
        // This process holds it: a second claim waits for the first to end.
        assert!(claim(d, None, false).unwrap_err().contains("another run (process"));
        fs::write(d.join("summary.json"), "{}").unwrap();
        fs::write(d.join("tgv2d_0.hdf5"), "").unwrap();
        fs::write(d.join("notes.txt"), "mine").unwrap();
        drop(first);
        assert!(!d.join(LOCK).exists(), "the claim ends with the run");
        let e = claim(d, None, false).unwrap_err();
        assert!(e.contains("holds the files of another run (2 files, 1 snapshots)"), "{e}");
        // Continuing that run is allowed; so is replacing it, which keeps files not a run's.
        drop(claim(d, Some(&d.join("tgv2d_0.hdf5")), false).unwrap());
        drop(claim(d, None, true).unwrap());
        assert!(!d.join("summary.json").exists() && !d.join("tgv2d_0.hdf5").exists());
        assert!(d.join("notes.txt").exists());
        // A lock left by a process that is gone is stale.
        fs::write(d.join(LOCK), u32::MAX.to_string()).unwrap();
        drop(claim(d, None, false).unwrap());
    }
}
