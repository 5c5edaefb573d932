//! The mesh Smagorinsky diffusion of remeshed SPH (Obeidat & Bordas 2018, survey §2.6;
//! `models.md` §8.2): at a remeshing the velocity on the lattice is diffused by the
//! Smagorinsky stress σ = 2ν_t D, ν_t = (C_s Δ)²|D|, |D| = √(2 D:D), D = ½(∇u + ∇uᵀ) from
//! finite differences, over the time τ since the last remeshing, before the nodes become
//! the new particles. The paper's abstract says this much: the laminar and Smagorinsky
//! diffusion on the mesh by finite differences; its stencils and C_s were not reachable, so
//! the stencil here is the compact conservative one of a finite-volume code:
//!
//! - the flux through the face between nodes g and g + e_a is 2ν_f D_f·e_a, with ∂u/∂x_a the
//!   difference across the face and ∂u/∂x_b (b ≠ a) the mean of the central differences at
//!   its two nodes; ν_f from D_f;
//! - u_g += (τ/Δ) Σ_a (flux(g, g + e_a) − flux(g − e_a, g)), in sub-steps short enough for
//!   the explicit diffusion to be stable (ν_f τ_sub/Δ² ≤ 1/(2D)), ν_t recomputed at each.
//!
//! Each face's flux leaves one node and enters the other, so the momentum is kept to
//! round-off; a face to a wall or a body (no node there) carries none, so the model exerts
//! no stress on them (the scheme's wall terms do); the central difference at a node next to
//! one is one-sided.

use rayon::prelude::*;

use super::Lattice;
use crate::types::{Tensor, Vector};

/// The Smagorinsky constant and the time since the last remeshing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshSmagorinsky {
    /// C_s.
    pub cs: f64,
    /// τ, the time the diffusion acts for.
    pub tau: f64,
}

/// Sub-steps at most: beyond, |D| is so large the run has failed already.
const MOST_SUBSTEPS: usize = 10_000;

impl MeshSmagorinsky {
    /// Diffuses `velocity`, the values at the lattice's nodes `kept` (linear indices),
    /// module doc.
    pub fn diffuse<const D: usize>(&self, lattice: &Lattice<D>, kept: &[usize], velocity: &mut [Vector<D>]) {
        if self.cs == 0.0 || self.tau <= 0.0 || kept.is_empty() {
            return;
        }
        let grid = lattice.grid();
        let delta = grid.spacing()[0];
        let mut slot = vec![usize::MAX; grid.len()];
        for (k, &g) in kept.iter().enumerate() {
            slot[g] = k;
        }
        // The kept neighbour of each kept node along each axis, each way (None: a wall, a body
        // or an empty node).
        let neighbour = |g: usize, axis: usize, step: i64| -> Option<usize> {
            let target = lattice.offset(g, std::array::from_fn(|a| if a == axis { step } else { 0 }))?;
            (slot[target] != usize::MAX).then_some(slot[target])
        };
        let next: Vec<[[Option<usize>; 2]; D]> =
            kept.iter().map(|&g| std::array::from_fn(|a| [neighbour(g, a, -1), neighbour(g, a, 1)])).collect();
        let mut done = 0.0;
        let mut substeps = 0;
        while done < self.tau && substeps < MOST_SUBSTEPS {
            // Central differences at the nodes, one-sided next to a wall or a body.
            let gradient: Vec<Tensor<D>> = (0..kept.len())
                .into_par_iter()
                .map(|k| {
                    let mut g = Tensor::<D>::zeros();
                    for a in 0..D {
                        let [before, after] = next[k][a];
                        let (lo, hi) = (before.unwrap_or(k), after.unwrap_or(k));
                        let span = [before, after].iter().filter(|s| s.is_some()).count().max(1) as f64;
                        let du = (velocity[hi] - velocity[lo]) / (span * delta);
                        for c in 0..D {
                            g[(c, a)] = du[c];
                        }
                    }
                    g
                })
                .collect();
            // The flux through each node's upper face along each axis.
            let flux: Vec<[Option<(Vector<D>, f64)>; D]> = (0..kept.len())
                .into_par_iter()
                .map(|k| {
                    std::array::from_fn(|a| {
                        let j = next[k][a][1]?;
                        let mut face = (gradient[k] + gradient[j]) * 0.5;
                        let du = (velocity[j] - velocity[k]) / delta;
                        for c in 0..D {
                            face[(c, a)] = du[c];
                        }
                        let strain = (face + face.transpose()) * 0.5;
                        let nu = (self.cs * delta).powi(2) * (2.0 * strain.norm_squared()).sqrt();
                        Some((strain.column(a) * (2.0 * nu), nu))
                    })
                })
                .collect();
            let most = flux.iter().flatten().flatten().map(|f| f.1).fold(0.0, f64::max);
            if most == 0.0 {
                return;
            }
            let stable = delta * delta / (2.0 * D as f64 * most);
            let step = stable.min(self.tau - done);
            let increments: Vec<Vector<D>> = (0..kept.len())
                .into_par_iter()
                .map(|k| {
                    let mut sum = Vector::<D>::zeros();
                    for a in 0..D {
                        if let Some((f, _)) = flux[k][a] {
                            sum += f;
                        }
                        if let Some(before) = next[k][a][0]
                            && let Some((f, _)) = flux[before][a]
                        {
                            sum -= f;
                        }
                    }
                    sum * (step / delta)
                })
                .collect();
            for (v, dv) in velocity.iter_mut().zip(&increments) {
                *v += dv;
            }
            done += step;
            substeps += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analysis::Grid;
    use crate::nnps::Domain;
    use crate::solver::WalledBox;
    use std::f64::consts::PI;

    fn taylor_green(x: &Vector<2>) -> Vector<2> {
        let (a, b) = (2.0 * PI * x.x, 2.0 * PI * x.y);
        Vector::<2>::new(a.sin() * b.cos(), -a.cos() * b.sin())
    }

    fn on_lattice(lattice: &Lattice<2>, field: impl Fn(&Vector<2>) -> Vector<2>) -> (Vec<usize>, Vec<Vector<2>>) {
        let grid = lattice.grid();
        let kept: Vec<usize> = (0..grid.len()).filter(|&g| lattice.is_inside(g)).collect();
        let values = kept.iter().map(|&g| field(&grid.point_linear(g))).collect();
        (kept, values)
    }

    #[test]
    fn on_a_taylor_green_vortex_it_dissipates_at_the_model_rate_and_keeps_the_momentum() {
        // dE/dt = −∫ 2ν_t D:D = −(C_s Δ)² ∫ |D|³ = −(C_s Δ)² (4π)³ (4/3π)² for the unit-box
        // vortex of unit speed; over a short τ the lattice loses that, within its stencil's
        // error at 32 cells.
        let n = 32;
        let lattice = Lattice::periodic(Grid::<2>::cube(n, 0.0, 1.0, true).unwrap());
        let (kept, mut v) = on_lattice(&lattice, taylor_green);
        let cell = 1.0 / (n * n) as f64;
        let energy = |v: &[Vector<2>]| 0.5 * v.iter().map(|v| v.norm_squared()).sum::<f64>() * cell;
        let momentum = |v: &[Vector<2>]| v.iter().sum::<Vector<2>>() * cell;
        let (e0, p0) = (energy(&v), momentum(&v));
        let model = MeshSmagorinsky { cs: 0.2, tau: 1e-3 };
        model.diffuse(&lattice, &kept, &mut v);
        let rate = (e0 - energy(&v)) / model.tau;
        let delta = 1.0 / n as f64;
        let exact = (model.cs * delta).powi(2) * (4.0 * PI).powi(3) * (4.0 / (3.0 * PI)).powi(2);
        assert!((rate / exact - 1.0).abs() < 0.05, "rate {rate:e} against {exact:e}");
        assert!((momentum(&v) - p0).norm() < 1e-15, "{p0} → {}", momentum(&v));
    }

    #[test]
    fn a_uniform_flow_and_a_zero_constant_change_nothing() {
        let lattice = Lattice::periodic(Grid::<2>::cube(8, 0.0, 1.0, true).unwrap());
        let (kept, mut uniform) = on_lattice(&lattice, |_| Vector::<2>::new(0.3, -1.0));
        let before = uniform.clone();
        MeshSmagorinsky { cs: 0.2, tau: 0.1 }.diffuse(&lattice, &kept, &mut uniform);
        assert_eq!(uniform, before);
        let (kept, mut vortex) = on_lattice(&lattice, taylor_green);
        let before = vortex.clone();
        MeshSmagorinsky { cs: 0.0, tau: 0.1 }.diffuse(&lattice, &kept, &mut vortex);
        assert_eq!(vortex, before);
    }

    #[test]
    fn between_walls_it_exerts_no_stress_on_them_and_stays_stable_over_a_long_time() {
        // A sheared channel, periodic in x: no flux through the walls, so the momentum is
        // kept; a τ far beyond the explicit limit is sub-stepped, and the energy falls.
        let n = 16;
        let domain = Domain::new(Vector::<2>::new(0.0, -0.2), Vector::<2>::new(1.0, 1.2), [true, false]).unwrap();
        let walls = WalledBox { lo: Vector::zeros(), hi: Vector::repeat(1.0) };
        let lattice = Lattice::walled(&domain, walls, 1.0 / n as f64).unwrap();
        let (kept, mut v) =
            on_lattice(&lattice, |x| Vector::<2>::new((3.0 * x.y).sin() + 0.2 * (2.0 * PI * x.x).cos(), 0.0));
        let total = |v: &[Vector<2>]| v.iter().sum::<Vector<2>>();
        let speed = |v: &[Vector<2>]| v.iter().map(|v| v.norm_squared()).sum::<f64>();
        let (p0, e0) = (total(&v), speed(&v));
        MeshSmagorinsky { cs: 0.5, tau: 2.0 }.diffuse(&lattice, &kept, &mut v);
        assert!((total(&v) - p0).norm() < 1e-12 * v.len() as f64, "{p0} → {}", total(&v));
        assert!(speed(&v) < e0 && v.iter().all(|v| v.iter().all(|c| c.is_finite())));
    }
}
