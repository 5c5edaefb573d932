//! The velocity of a vorticity field in free space, by the Biot–Savart sum: the solution of
//! −∇²Ψ = Ω, v_k = −Σ_m ∂_m Ψ_km (the convention of [`super::stream_function`]) that vanishes
//! far away, with Ψ = Σ_j Ω_j 𝒱_j G(x − x_j) and G the free-space Green's function of −∇²
//! (−ln r/2π in 2D, 1/4πr in 3D):
//!
//! v(x_i) = Σ_j (Ω_j 𝒱_j) x_ij / (2π (r_ij² + σ²)) in 2D, Σ_j (Ω_j 𝒱_j) x_ij / (4π (r_ij² + σ²)^{3/2}) in 3D,
//!
//! x_ij = x_i − x_j, each particle's vorticity a blob of radius σ (Krasny's regularisation),
//! so the sum is finite at its own particle and smooth within σ of the others. All pairs: N²
//! work for N particles, parallel over the targets, each target's sum in the sources' order
//! (the same result on any number of threads). For bounded flows, where the periodic FFT of
//! [`super::stream_function`] does not apply; the walls are not images (the sum is that of
//! free space).
//!
//! In 2D, in a strip periodic along one axis and unbounded across it (a channel),
//! [`periodic_row_velocity`] sums each source with all its periodic images in closed form: the
//! velocity of a row of point vortices (Lamb, *Hydrodynamics*, 6th ed. 1932, §156).

use rayon::prelude::*;

use crate::{Tensor, Vector};

/// The velocity at each of `targets` of the vorticity amounts `amounts` (Ω_j 𝒱_j, the lower
/// triangle of each antisymmetric tensor read) at `sources`, blobs of radius `blob`.
pub fn free_space_velocity<const D: usize>(
    targets: &[Vector<D>],
    sources: &[Vector<D>],
    amounts: &[Tensor<D>],
    blob: f64,
) -> Vec<Vector<D>> {
    let sigma2 = blob * blob;
    let kernel = |r2: f64| match D {
        2 => 1.0 / (2.0 * std::f64::consts::PI * (r2 + sigma2)),
        _ => 1.0 / (4.0 * std::f64::consts::PI * (r2 + sigma2).powf(1.5)),
    };
    targets
        .par_iter()
        .map(|x| {
            let mut v = Vector::<D>::zeros();
            for (source, amount) in sources.iter().zip(amounts) {
                let xij = x - source;
                let weight = kernel(xij.norm_squared());
                // (Ω x_ij)_k from the lower triangle, Ω_lk = −Ω_kl.
                for k in 0..D {
                    for l in 0..k {
                        let omega = amount[(k, l)] * weight;
                        v[k] += omega * xij[l];
                        v[l] -= omega * xij[k];
                    }
                }
            }
            v
        })
        .collect()
}

/// As [`free_space_velocity`] in 2D, in a strip periodic along `axis` (0 or 1) with period
/// `period`: each source is a row of blobs a period apart, whose velocity is, with
/// a = 2π/L, (ξ, η) = x_ij along and across the axis, Γ = Ω_yx 𝒱 and s = +1 for axis 0, −1
/// for axis 1,
///
/// v_along = −s (Γ/2L) sinh(aη)/(cosh(aη) − cos(aξ) + a²σ²/2),
/// v_across = s (Γ/2L) sin(aξ)/(cosh(aη) − cos(aξ) + a²σ²/2):
///
/// near the source (ar ≪ 1) the denominator is a²(r² + σ²)/2 and the velocity the free-space
/// blob's; far across the row, ∓Γ/2L along it, the jump of a vortex sheet of Γ per period.
///
/// Generic in `D` for the callers generic in it, but only D = 2 has a meaning: another `D`,
/// or an `axis` other than 0 or 1, panics.
pub fn periodic_row_velocity<const D: usize>(
    targets: &[Vector<D>],
    sources: &[Vector<D>],
    amounts: &[Tensor<D>],
    blob: f64,
    axis: usize,
    period: f64,
) -> Vec<Vector<D>> {
    assert!(D == 2 && axis < 2, "periodic_row_velocity: axis {axis} in {D}D; only a 2D strip has rows");
    let across = 1 - axis;
    let a = 2.0 * std::f64::consts::PI / period;
    let regular = 0.5 * a * a * blob * blob;
    let orientation = if axis == 0 { 1.0 } else { -1.0 };
    targets
        .par_iter()
        .map(|x| {
            let mut v = Vector::<D>::zeros();
            for (source, amount) in sources.iter().zip(amounts) {
                let (xi, eta) = (x[axis] - source[axis], x[across] - source[across]);
                let factor =
                    orientation * amount[(1, 0)] / (2.0 * period) / ((a * eta).cosh() - (a * xi).cos() + regular);
                v[axis] -= factor * (a * eta).sinh();
                v[across] += factor * (a * xi).sin();
            }
            v
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// The antisymmetric tensor of the rotation ω about z: Ω_yx = ω (ω = (Ω_zy, Ω_xz, Ω_yx)).
    fn about_z<const D: usize>(omega: f64) -> Tensor<D> {
        let mut t = Tensor::<D>::zeros();
        t[(1, 0)] = omega;
        t[(0, 1)] = -omega;
        t
    }

    #[test]
    fn a_disk_of_uniform_vorticity_turns_as_a_rankine_vortex() {
        // ω = 1 on a disk of radius R = 0.5 of particles of spacing 0.02: outside, the
        // potential vortex v_θ = Γ/(2πr); inside, solid rotation ωr/2; within 1 %.
        let (radius, dx): (f64, f64) = (0.5, 0.02);
        let n = (2.0 * radius / dx).round() as i64;
        let points: Vec<Vector<2>> = (-n..=n)
            .flat_map(|i| (-n..=n).map(move |j| Vector::<2>::new(i as f64 * dx, j as f64 * dx)))
            .filter(|p| p.norm() < radius)
            .collect();
        // ω 𝒱 with 𝒱 = Δx²; the lattice disk's circulation Γ = N Δx² is within 1 % of πR².
        let amounts = vec![about_z::<2>(dx * dx); points.len()];
        let gamma = points.len() as f64 * dx * dx;
        let targets: Vec<Vector<2>> = [0.2, 0.75, 1.0, 2.0].iter().map(|&r| Vector::<2>::new(r, 0.0)).collect();
        let v = free_space_velocity(&targets, &points, &amounts, 0.5 * dx);
        for (x, v) in targets.iter().zip(&v) {
            let r = x.x;
            let exact = if r < radius { 0.5 * r } else { gamma / (2.0 * PI * r) };
            assert!(v.x.abs() < 1e-3 * exact, "r = {r}: radial {}", v.x);
            assert!((v.y / exact - 1.0).abs() < 0.01, "r = {r}: v_θ = {} against {exact}", v.y);
        }
    }

    #[test]
    fn a_straight_vortex_tube_turns_as_its_segment_in_3d() {
        // A tube of circulation Γ along z over −2 < z < 2: at its middle, distance r, the
        // Biot–Savart segment Γ/(4πr) · 2 · 2/√(4 + r²); within 1 %.
        let (radius, dx, half): (f64, f64, f64) = (0.2, 0.05, 2.0);
        let n = (radius / dx).ceil() as i64;
        let layers = (half / dx).round() as i64;
        let mut points = Vec::new();
        for k in -layers..layers {
            for i in -n..=n {
                for j in -n..=n {
                    let p = Vector::<3>::new(i as f64 * dx, j as f64 * dx, (k as f64 + 0.5) * dx);
                    if p.xy().norm() < radius {
                        points.push(p);
                    }
                }
            }
        }
        let gamma = 1.0;
        let per_slice = points.len() as f64 / (2 * layers) as f64;
        // Ω 𝒱 of each particle: its share of Γ over the slice, times the slice's thickness.
        let amounts = vec![about_z::<3>(gamma / per_slice * dx); points.len()];
        for r in [0.4, 0.8] {
            let v = free_space_velocity(&[Vector::<3>::new(r, 0.0, 0.0)], &points, &amounts, 0.5 * dx)[0];
            let exact = gamma / (4.0 * PI * r) * 2.0 * half / (half * half + r * r).sqrt();
            assert!((v.y / exact - 1.0).abs() < 0.01, "r = {r}: v_θ = {} against {exact}", v.y);
            assert!(v.x.abs() < 1e-3 * exact && v.z.abs() < 1e-3 * exact, "{v}");
        }
    }

    #[test]
    fn a_periodic_row_is_the_free_space_sum_over_its_images() {
        // Point vortices in a strip of period 1.3 along either axis: the closed form against
        // the free-space sum over ±K images, extrapolated to K → ∞ from K = 1000 and 2000
        // (its tail falls as 1/K).
        let sources: Vec<Vector<2>> =
            (0..5).map(|i| Vector::<2>::new(0.21 * i as f64, 0.5 - 0.17 * i as f64)).collect();
        let amounts: Vec<Tensor<2>> = (0..5).map(|i| about_z::<2>(1.0 - 0.4 * i as f64)).collect();
        let targets = [Vector::<2>::new(0.05, 0.1), Vector::<2>::new(1.7, -0.4), Vector::<2>::new(0.4, 2.5)];
        let period = 1.3;
        let with_images = |axis: usize, images: i64| {
            let mut points = Vec::new();
            let mut strengths = Vec::new();
            for k in -images..=images {
                for (s, w) in sources.iter().zip(&amounts) {
                    let mut image = *s;
                    image[axis] += k as f64 * period;
                    points.push(image);
                    strengths.push(*w);
                }
            }
            free_space_velocity(&targets, &points, &strengths, 0.0)
        };
        for axis in 0..2 {
            let row = periodic_row_velocity(&targets, &sources, &amounts, 0.0, axis, period);
            let (coarse, fine) = (with_images(axis, 1000), with_images(axis, 2000));
            for k in 0..targets.len() {
                let summed = fine[k] * 2.0 - coarse[k];
                assert!((row[k] - summed).norm() < 1e-6, "axis {axis}: {} against {summed}", row[k]);
            }
        }
        // With blobs the row's own particle is finite, and far from it the blob changes nothing.
        let blobbed = periodic_row_velocity(&sources, &sources, &amounts, 0.02, 0, period);
        assert!(blobbed.iter().all(|v| v.iter().all(|c| c.is_finite())));
        let far = periodic_row_velocity(&targets[2..], &sources, &amounts, 0.02, 0, period)[0];
        let point = periodic_row_velocity(&targets[2..], &sources, &amounts, 0.0, 0, period)[0];
        assert!((far - point).norm() < 1e-3 * point.norm());
    }

    #[test]
    fn the_sum_is_the_same_on_any_number_of_threads() {
        let points: Vec<Vector<2>> =
            (0..200).map(|i| Vector::<2>::new((i as f64 * 0.37).sin(), (i as f64 * 0.11).cos())).collect();
        let amounts: Vec<Tensor<2>> = (0..200).map(|i| about_z::<2>((i as f64).sin())).collect();
        let on = |threads| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap()
                .install(|| free_space_velocity(&points, &points, &amounts, 0.01))
        };
        assert_eq!(on(1), on(3));
    }
}
