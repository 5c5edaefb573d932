//! The lid-driven square cavity (Ghia, Ghia & Shin 1982, doi:10.1016/0021-9991(82)90058-4):
//! fluid in the unit square, no-slip walls, the lid y = 1 sliding at U = 1 along x. The
//! steady velocity on the centre lines is compared with Ghia et al.'s tables. As PySPH's and
//! TrixiParticles' cavities: c0 = 10 U, h = Δx, quintic spline, the lid a wall set whose
//! particles keep their place and carry the velocity U (the wall slides along itself), and
//! the tgv2d time step.

use std::path::Path;

use sph_runtime::analysis::probe::shepard;
use sph_runtime::dsl::System;
use sph_runtime::kernel::QuinticSpline;
use sph_runtime::nnps::Domain;
use sph_runtime::solver::WalledBox;
use sph_runtime::{Particles, Result, Vector};

use super::build::{fluid_set, lattice, solid_set, wall_layers};
use super::reference::{GHIA_REYNOLDS, ghia};
use crate::case::{Case, Finished, Fluid, Parameter, Rule, Value, Values};
use crate::plot::{self, Chart, Mark, Series};

/// The case's parameters on the command line.
pub const PARAMETERS: [Parameter; 4] = [
    Parameter::new(
        "nx",
        "Particles across the cavity",
        "50",
        Rule::AtLeast { min: 4, what: "the cavity needs at least 4 particles across" },
    ),
    Parameter::new(
        "re",
        "Reynolds number U L / ν (Ghia's tables: 100, 400, 1000, 3200, 5000, 7500, 10000)",
        "100",
        Rule::Positive,
    ),
    Parameter::smoothing_ratio("1"),
    Parameter::optional("c0", "Sound speed c0 (default 10 U)", Rule::Positive),
];

/// Points on each centre line for `centreline.csv` and the figure.
const PROFILE_POINTS: usize = 101;

/// The case.
#[derive(Debug, Clone, PartialEq)]
pub struct Cavity {
    /// Particles across.
    pub nx: usize,
    /// Reynolds number.
    pub re: f64,
    /// h / Δx.
    pub hdx: f64,
    /// Sound speed.
    pub c0: f64,
}

impl Cavity {
    /// The case with the parameters of the command line.
    pub fn from_values(values: &Values) -> std::result::Result<Self, String> {
        let re = values.real("re");
        if !GHIA_REYNOLDS.contains(&re) {
            eprintln!(
                "note: Ghia et al. tabulate Re = 100, 400, 1000, 3200, 5000, 7500, 10000; Re = {re} has no comparison"
            );
        }
        Ok(Cavity {
            nx: values.integer("nx") as usize,
            re,
            hdx: values.real("hdx"),
            c0: values.optional_real("c0").unwrap_or(10.0),
        })
    }

    /// Particle spacing.
    pub fn dx(&self) -> f64 {
        1.0 / self.nx as f64
    }

    /// Smoothing length.
    pub fn h(&self) -> f64 {
        self.hdx * self.dx()
    }

    fn thickness(&self) -> f64 {
        wall_layers(self.h(), self.dx()) as f64 * self.dx()
    }

    /// u on the vertical centre line at heights `ys` and v on the horizontal one at `xs`:
    /// Shepard's interpolation over the fluid and the walls (at their own velocity).
    pub fn centre_lines(&self, system: &System<2>, ys: &[f64], xs: &[f64]) -> Result<(Vec<f64>, Vec<f64>)> {
        let particles = system.particles();
        let sets = [particles.get("fluid")?, particles.get("wall")?, particles.get("lid")?];
        let component = |axis: usize| {
            move |s: &sph_runtime::ParticleSet<2>, i: usize| s.vector("v").map_or(f64::NAN, |v| v[i][axis])
        };
        let vertical: Vec<Vector<2>> = ys.iter().map(|&y| Vector::<2>::new(0.5, y)).collect();
        let horizontal: Vec<Vector<2>> = xs.iter().map(|&x| Vector::<2>::new(x, 0.5)).collect();
        let u = shepard(&QuinticSpline, system.domain(), &sets, &vertical, component(0))?;
        let v = shepard(&QuinticSpline, system.domain(), &sets, &horizontal, component(1))?;
        let values = |w: Vec<Option<f64>>| w.into_iter().map(|w| w.unwrap_or(f64::NAN)).collect();
        Ok((values(u), values(v)))
    }

    fn write_centre_lines(
        &self,
        path: &Path,
        ys: &[f64],
        u: &[f64],
        xs: &[f64],
        v: &[f64],
    ) -> std::result::Result<(), String> {
        let mut text = String::from("y,u,x,v\n");
        for k in 0..ys.len() {
            text += &format!("{:e},{:e},{:e},{:e}\n", ys[k], u[k], xs[k], v[k]);
        }
        std::fs::write(path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))
    }
}

impl Case<2> for Cavity {
    fn name(&self) -> &str {
        "cavity"
    }

    fn parameters(&self) -> Values {
        Values::of([
            ("nx", Value::Integer(self.nx as i64)),
            ("re", Value::Real(self.re)),
            ("hdx", Value::Real(self.hdx)),
            ("c0", Value::Real(self.c0)),
        ])
    }

    fn fluid(&self) -> Fluid {
        let mut fluid = Fluid::new(1.0, self.c0, 1.0 / self.re, 1.0, self.dx(), self.h());
        fluid.solids = vec!["wall".into(), "lid".into()];
        fluid
    }

    fn domain(&self) -> Result<Domain<2>> {
        let t = self.thickness();
        Domain::new(Vector::repeat(-t), Vector::repeat(1.0 + t), [false, false])
    }

    fn walled_box(&self) -> Option<WalledBox<2>> {
        Some(WalledBox { lo: Vector::zeros(), hi: Vector::repeat(1.0) })
    }

    fn particles(&self) -> Result<Particles<2>> {
        let (dx, h, n) = (self.dx(), self.h(), self.nx);
        let x = lattice(Vector::zeros(), [n, n], dx);
        let count = x.len();
        let fluid = fluid_set(x, vec![Vector::zeros(); count], dx * dx, h, vec![1.0; count], vec![0.0; count])?;
        let layers = wall_layers(h, dx);
        let t = layers as f64 * dx;
        // The floor with the corners, the side walls up to the lid; the lid across the whole
        // width, its corners too.
        let mut walls = lattice(Vector::<2>::new(-t, -t), [n + 2 * layers, layers], dx);
        walls.extend(lattice(Vector::<2>::new(-t, 0.0), [layers, n], dx));
        walls.extend(lattice(Vector::<2>::new(1.0, 0.0), [layers, n], dx));
        let lid = lattice(Vector::<2>::new(-t, 1.0), [n + 2 * layers, layers], dx);
        let (wall_count, lid_count) = (walls.len(), lid.len());
        let mut particles = Particles::new();
        particles.add(fluid)?;
        particles.add(solid_set("wall", walls, vec![Vector::zeros(); wall_count], 1.0, dx, h)?)?;
        particles.add(solid_set("lid", lid, vec![Vector::<2>::new(1.0, 0.0); lid_count], 1.0, dx, h)?)?;
        Ok(particles)
    }

    fn time_step(&self) -> f64 {
        let h = self.h();
        (0.25 * h / (self.c0 + 1.0)).min(0.125 * h * h * self.re)
    }

    fn columns(&self) -> Vec<&'static str> {
        vec!["ghia_rms_error_u", "ghia_rms_error_v"]
    }

    fn diagnostics(&self, system: &System<2>, _: f64) -> Result<Vec<f64>> {
        let Some((u_ref, v_ref)) = ghia(self.re) else { return Ok(vec![f64::NAN, f64::NAN]) };
        let ys: Vec<f64> = u_ref.iter().map(|p| p.0).collect();
        let xs: Vec<f64> = v_ref.iter().map(|p| p.0).collect();
        let (u, v) = self.centre_lines(system, &ys, &xs)?;
        let rms = |computed: &[f64], reference: &[(f64, f64)]| {
            let sum: f64 = computed.iter().zip(reference).map(|(c, r)| (c - r.1).powi(2)).sum();
            (sum / reference.len() as f64).sqrt()
        };
        Ok(vec![rms(&u, &u_ref), rms(&v, &v_ref)])
    }

    fn report(&self, run: &Finished<2>) -> std::result::Result<Vec<(String, f64)>, String> {
        let err = |e: sph_runtime::SphError| e.to_string();
        let along: Vec<f64> = (0..PROFILE_POINTS).map(|k| k as f64 / (PROFILE_POINTS - 1) as f64).collect();
        let (u, v) = self.centre_lines(run.system, &along, &along).map_err(err)?;
        if let Some(dir) = run.dir {
            self.write_centre_lines(&dir.join("centreline.csv"), &along, &u, &along, &v)?;
            let reference = ghia(self.re);
            let mut u_series =
                vec![Series::new(run.scheme, u.iter().copied().zip(along.iter().copied()).collect(), Mark::Line)];
            let mut v_series =
                vec![Series::new(run.scheme, along.iter().copied().zip(v.iter().copied()).collect(), Mark::Line)];
            if let Some((u_ref, v_ref)) = reference {
                u_series.push(Series::new(
                    "Ghia et al. 1982",
                    u_ref.iter().map(|&(y, u)| (u, y)).collect(),
                    Mark::Circles,
                ));
                v_series.push(Series::new("Ghia et al. 1982", v_ref, Mark::Circles));
            }
            plot::charts(
                &dir.join("cavity.png"),
                &[
                    Chart {
                        title: format!(
                            "cavity, {}, {} × {}, Re = {}: u on x = 0.5, t = {:.1}",
                            run.scheme, self.nx, self.nx, self.re, run.t
                        ),
                        x_label: "u / U".into(),
                        y_label: "y / L".into(),
                        series: u_series,
                    },
                    Chart {
                        title: "v on y = 0.5".into(),
                        x_label: "x / L".into(),
                        y_label: "v / U".into(),
                        series: v_series,
                    },
                ],
            )?;
        }
        let last = |name: &str| run.history.last(name).unwrap_or(f64::NAN);
        Ok(vec![
            ("ghia_rms_error_u".into(), last("ghia_rms_error_u")),
            ("ghia_rms_error_v".into(), last("ghia_rms_error_v")),
        ])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_cavity_is_closed_by_its_walls_and_lid() {
        let case = Cavity { nx: 10, re: 100.0, hdx: 1.0, c0: 10.0 };
        let particles = case.particles().unwrap();
        let (wall, lid) = (particles.get("wall").unwrap(), particles.get("lid").unwrap());
        assert_eq!(particles.get("fluid").unwrap().len(), 100);
        assert_eq!(wall.len(), 16 * 3 + 2 * 3 * 10);
        assert_eq!(lid.len(), 16 * 3);
        assert!(lid.vector("v").unwrap().iter().all(|v| v.x == 1.0));
        assert!(lid.vector("x").unwrap().iter().all(|x| x.y > 1.0));
    }
}
