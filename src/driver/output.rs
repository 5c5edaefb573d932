//! What a run writes at each output: a snapshot (HDF5, PySPH's layout), its XDMF file, the
//! XDMF series of the whole run and the diagnostics table, so a stopped run loses nothing
//! written so far.

use std::path::{Path, PathBuf};

use sph_runtime::dsl::System;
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
    /// The neighbour-search rebuilds before this part of the run (of the run a restart continues).
    rebuilds_before: u64,
}

impl Output {
    /// Files named after the case `name` in `dir`, the snapshots carrying the run's settings
    /// `record`; nothing is written without a directory.
    pub fn new(dir: Option<PathBuf>, name: &str, record: Vec<(String, String)>) -> Self {
        Output { dir, name: name.into(), series: Vec::new(), last: None, record, rebuilds_before: 0 }
    }

    /// The files of a run that continues from `snapshot`, at `start`: its counters go on from the
    /// snapshot's, and when the run writes where the snapshot is (a restart in place), the XDMF
    /// series starts with the run's snapshots up to that one.
    pub fn continuing(mut self, snapshot: &Path, start: &SolverInfo) -> Result<Self, String> {
        self.rebuilds_before = start.rebuilds;
        self.last = Some(snapshot.display().to_string());
        let Some(dir) = &self.dir else { return Ok(self) };
        if super::directory::same_dir(snapshot.parent().unwrap_or(Path::new("")), dir) {
            for earlier in crate::snapshots::of_run(dir)?.into_iter().filter(|s| s.count <= start.count) {
                let name = earlier.path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
                self.series.push(XdmfSnapshot { h5_file: name, layout: earlier.layout, t: earlier.t });
            }
        }
        Ok(self)
    }

    /// The neighbour-search rebuilds of the whole run, given those of this part.
    pub fn rebuilds(&self, of_this_part: u64) -> u64 {
        self.rebuilds_before + of_this_part
    }

    /// The directory, if the run writes files.
    pub fn dir(&self) -> Option<&Path> {
        self.dir.as_deref()
    }

    /// The last snapshot written.
    pub fn last_snapshot(&self) -> Option<&str> {
        self.last.as_deref()
    }

    /// A snapshot of the solver now (of `whole`, its particles as one process holds them), its XDMF file, the series and the diagnostics so far; a
    /// failure (a full disk) names the last good snapshot.
    pub fn write<const D: usize>(
        &mut self,
        whole: &System<D>,
        solver: &Solver<D>,
        history: &History,
    ) -> Result<(), String> {
        self.write_files(whole, solver, history).map_err(|e| match &self.last {
            Some(last) => format!("{e}; the last good snapshot is {last}"),
            None => format!("{e}; no snapshot was written"),
        })
    }

    fn write_files<const D: usize>(
        &mut self,
        whole: &System<D>,
        solver: &Solver<D>,
        history: &History,
    ) -> Result<(), String> {
        let Some(dir) = &self.dir else { return Ok(()) };
        let err = |e: sph_runtime::SphError| e.to_string();
        let info = SolverInfo {
            t: solver.time(),
            dt: solver.dt(),
            count: solver.count(),
            rebuilds: self.rebuilds(solver.system.rebuilds()),
        };
        let particles = whole.particles();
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
