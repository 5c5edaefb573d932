//! What a run writes at each output: a snapshot (HDF5, PySPH's layout), its XDMF file, the
//! XDMF series of the whole run and the diagnostics table, so a stopped run loses nothing
//! written so far.

use std::path::{Path, PathBuf};

use sph_runtime::io::{
    SolverInfo, XdmfSnapshot, snapshot_file_name, write_snapshot_of_run, write_xdmf, write_xdmf_series,
};
use sph_runtime::solver::Solver;

use crate::case::History;

/// The files of one run.
pub struct Output {
    dir: Option<PathBuf>,
    name: String,
    series: Vec<XdmfSnapshot>,
    last: Option<String>,
    /// The run's settings, in every snapshot.
    record: Vec<(String, String)>,
}

impl Output {
    /// Files named after the case `name` in `dir`, the snapshots carrying the run's settings
    /// `record`; nothing is written without a directory.
    pub fn new(dir: Option<PathBuf>, name: &str, record: Vec<(String, String)>) -> Self {
        Output { dir, name: name.into(), series: Vec::new(), last: None, record }
    }

    /// The directory, if the run writes files.
    pub fn dir(&self) -> Option<&Path> {
        self.dir.as_deref()
    }

    /// The last snapshot written.
    pub fn last_snapshot(&self) -> Option<&str> {
        self.last.as_deref()
    }

    /// A snapshot of the solver now, its XDMF file, the series and the diagnostics so far.
    pub fn write<const D: usize>(&mut self, solver: &Solver<D>, history: &History) -> Result<(), String> {
        let Some(dir) = &self.dir else { return Ok(()) };
        let err = |e: sph_runtime::SphError| e.to_string();
        let info = SolverInfo { t: solver.time(), dt: solver.dt(), count: solver.count() };
        let particles = solver.system.particles();
        let name = snapshot_file_name(&self.name, info.count);
        let file = dir.join(&name);
        write_snapshot_of_run(&file, particles, &info, &self.record).map_err(err)?;
        write_xdmf(file.with_extension("xdmf"), &name, particles, &info).map_err(err)?;
        self.series.push(XdmfSnapshot::of(name, particles, &info));
        write_xdmf_series(dir.join(format!("{}.xdmf", self.name)), &self.series).map_err(err)?;
        history.write(&dir.join("diagnostics.csv"))?;
        self.last = Some(file.display().to_string());
        Ok(())
    }

    /// `diagnostics.csv` alone: a row between snapshots.
    pub fn write_history(&self, history: &History) -> Result<(), String> {
        match &self.dir {
            Some(dir) => history.write(&dir.join("diagnostics.csv")),
            None => Ok(()),
        }
    }
}
