//! What a benchmark case is: a value that says its parameters, its particle sets (fluid,
//! walls, bodies), the initial condition, the body force, the domain, the diagnostics it
//! writes at each output and its comparison with exact or reference data. The run driver
//! ([`crate::driver`]) runs any case with any scheme; a case names no scheme and the driver
//! names no case.

mod history;
mod parameters;

pub use history::History;
pub use parameters::{Parameter, Rule, Value, Values};

use std::path::Path;

use equations::basic::CellularForcing;
use sph_runtime::dsl::System;
use sph_runtime::nnps::Domain;
use sph_runtime::solver::{Motion, WalledBox};
use sph_runtime::{Particles, Result};

/// The fluid of a case and its discretisation: what a scheme needs to know of the case.
#[derive(Debug, Clone, PartialEq)]
pub struct Fluid {
    /// The fluid particle set (`fluid`).
    pub set: String,
    /// Reference density ρ0.
    pub rho0: f64,
    /// Artificial sound speed c0.
    pub c0: f64,
    /// Kinematic viscosity ν.
    pub nu: f64,
    /// The flow's velocity scale U.
    pub velocity_scale: f64,
    /// Background pressure of the transport-velocity schemes.
    pub background_pressure: f64,
    /// The artificial viscosity α of the continuity schemes (0: none): Monaghan's in wcsph,
    /// δ-SPH's in delta-plus.
    pub artificial_viscosity: f64,
    /// Particle spacing Δx.
    pub dx: f64,
    /// Smoothing length h.
    pub h: f64,
    /// Body force per unit mass, one component per axis; empty for none.
    pub body_force: Vec<f64>,
    /// The time over which the body force is switched on, smoothly (0: from the start).
    pub body_force_ramp: f64,
    /// A force field besides the body force (a forced flow's); `None` for none.
    pub forcing: Option<CellularForcing>,
    /// The solid sets (walls and bodies); empty for none.
    pub solids: Vec<String>,
    /// True when the fluid has a free surface.
    pub free_surface: bool,
}

impl Fluid {
    /// A fluid set `fluid` without walls, body force, free surface or artificial viscosity,
    /// with p_b = ρ0 c0².
    pub fn new(rho0: f64, c0: f64, nu: f64, velocity_scale: f64, dx: f64, h: f64) -> Self {
        Fluid {
            set: "fluid".into(),
            rho0,
            c0,
            nu,
            velocity_scale,
            background_pressure: rho0 * c0 * c0,
            artificial_viscosity: 0.0,
            dx,
            h,
            body_force: Vec::new(),
            body_force_ramp: 0.0,
            forcing: None,
            solids: Vec::new(),
            free_surface: false,
        }
    }
}

/// What a case sees of a finished run, for its comparison with exact or reference data.
pub struct Finished<'a, const D: usize> {
    /// The particles at the end.
    pub system: &'a System<D>,
    /// The diagnostics at every output.
    pub history: &'a History,
    /// The time reached.
    pub t: f64,
    /// The run's name, for titles: the scheme's, with its model (`edac+smagorinsky`).
    pub scheme: &'a str,
    /// The output directory, where the case writes its figures and tables; `None` when the
    /// run writes no files.
    pub dir: Option<&'a Path>,
}

/// A benchmark case with its parameters set. Only [`name`](Case::name),
/// [`parameters`](Case::parameters), [`fluid`](Case::fluid), [`domain`](Case::domain),
/// [`particles`](Case::particles) and [`time_step`](Case::time_step) must be written; a
/// case without reference data or moving bodies keeps the defaults of the others.
pub trait Case<const D: usize> {
    /// The case's name: the prefix of its snapshot files and the summary's `case`.
    fn name(&self) -> &str;

    /// The parameters as set, for the summary.
    fn parameters(&self) -> Values;

    /// The fluid and its discretisation.
    fn fluid(&self) -> Fluid;

    /// The domain: its bounds and which axes are periodic (walls and bodies inside it).
    fn domain(&self) -> Result<Domain<D>>;

    /// The particle sets at t = 0 with their physical properties (x, v, m, h, rho, p and a
    /// lasting `id`); the scheme adds what it computes.
    fn particles(&self) -> Result<Particles<D>>;

    /// The fixed time step the case runs with unless told otherwise.
    fn time_step(&self) -> f64;

    /// The prescribed motions of its bodies: for each moving solid set, its motion
    /// (x, v and acc of every particle as functions of time). The driver moves them before
    /// every evaluation of the rates and after every step; it asks twice, once for each.
    fn motions(&self) -> Vec<(String, Box<dyn Motion<D>>)> {
        Vec::new()
    }

    /// The box the fluid fills, if its walls are the box's faces across the domain's bounded
    /// axes (a cavity, a channel; bodies inside it are the case's other solid sets): where
    /// remeshing stops its lattice. `None` (the default) for a case with other walls, which
    /// remeshing refuses.
    fn walled_box(&self) -> Option<WalledBox<D>> {
        None
    }

    /// Times at which the case wants a diagnostics row besides the regular ones (the
    /// stations of an experiment); the run steps to each exactly.
    fn times(&self) -> Vec<f64> {
        Vec::new()
    }

    /// The names of the case's own diagnostics columns, written at every output beside the
    /// time, the kinetic energy, max |v| and the eddy viscosity that every run writes.
    fn columns(&self) -> Vec<&'static str> {
        Vec::new()
    }

    /// The values of [`columns`](Case::columns) at time `t`.
    fn diagnostics(&self, system: &System<D>, t: f64) -> Result<Vec<f64>> {
        let _ = (system, t);
        Ok(Vec::new())
    }

    /// The comparison with exact or reference data at the end of a run: the fields it adds
    /// to `summary.json`, and its figures and tables written into `run.dir`.
    fn report(&self, run: &Finished<D>) -> std::result::Result<Vec<(String, f64)>, String> {
        let _ = run;
        Ok(Vec::new())
    }
}
