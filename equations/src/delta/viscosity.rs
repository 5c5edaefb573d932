use sph_runtime::prelude::*;

/// The artificial viscosity of δ-SPH (Marrone, Antuono, Colagrossi, Colicchio, Le Touzé &
/// Graziani 2011, doi:10.1016/j.cma.2010.12.016, eq. 2; Antuono et al. 2010):
///
/// dv_i/dt += α h_ij c_0 (ρ_0/ρ_i) Σ_j π_ij ∇_i W_ij 𝒱_j, π_ij = (v_j − v_i)·(x_j − x_i)/|x_ij|²,
///
/// 𝒱_j = m_j/ρ_j. Unlike Monaghan's (`MonaghanArtificialViscosity`), it acts on receding
/// pairs too and uses the constant c_0, so it needs no sound speed per particle (the linear
/// state law of δ-SPH writes none). It is a viscosity ν = α h c_0/(2(d + 2)) (Monaghan 2005)
/// acting as ν (∇²v + 2∇(∇·v)) (on a lattice with h = 1.2 Δx the sums give 0.92 of it:
/// see the test). m_i m_j ρ_0/(ρ_i ρ_j) π_ij is symmetric, so momentum is
/// conserved exactly. Marrone et al. use α = 0.01 to 0.02 for violent free-surface flows;
/// α = 0 adds nothing.
///
/// Adds to `acc` (it does not zero it); reads `rho` at both particles, `m` at the sources and
/// the pair's `xij`, `vij`, `r2ij`, `hij`, `dwij`.
#[derive(Debug, Clone, Copy)]
pub struct DeltaSphArtificialViscosity {
    /// The coefficient α.
    pub alpha: f64,
    /// The reference sound speed c_0.
    pub c0: f64,
    /// The reference density ρ_0.
    pub rho0: f64,
}

#[equation]
impl DeltaSphArtificialViscosity {
    fn interact(
        &self,
        d_acc: &mut Vector<D>,
        d_rho: f64,
        s_rho: f64,
        s_m: f64,
        xij: Vector<D>,
        vij: Vector<D>,
        r2ij: f64,
        hij: f64,
        dwij: Vector<D>,
    ) {
        if r2ij > 0.0 {
            // (v_j − v_i)·(x_j − x_i) = v_ij · x_ij.
            let pi = vij.dot(&xij) / r2ij;
            *d_acc += dwij * (self.alpha * hij * self.c0 * self.rho0 / d_rho * pi * s_m / s_rho);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::*;
    use sph_runtime::kernel::{CubicSpline, QuinticSpline};

    #[test]
    fn two_particles_in_1d_by_hand() {
        // Cubic spline in 1D, h = 1, particles at 0 and 1: ∇_0 W_01 = 1/2 (W'(1) = −1/2 and
        // x_01 = −1). v = +1 and −1 (approaching), m = 1, ρ = 1 = ρ0, α = 0.1, c0 = 10.
        // π = v_01 · x_01 / 1 = 2 · (−1) = −2; dv_0/dt = 1 · (−2) · ½ · 1 = −1, dv_1/dt = +1.
        // Receding (v = −1 and +1): π = +2, and the signs turn.
        let x = [0.0, 1.0].map(Vector::<1>::new).to_vec();
        let mut sys = system(fluid(x, 1.0, 1.0, 1.0, &[("acc", PropertyKind::Vector)]), open(), 2.0);
        let viscosity = DeltaSphArtificialViscosity { alpha: 0.1, c0: 10.0, rho0: 1.0 };
        for (speed, expected) in [(1.0, -1.0), (-1.0, 1.0)] {
            set_vector(&mut sys, "v", &[Vector::<1>::new(speed), Vector::<1>::new(-speed)]);
            set_vector(&mut sys, "acc", &[Vector::<1>::zeros(); 2]);
            run(&mut sys, CubicSpline, (viscosity,));
            let acc = vector(&sys, "acc");
            assert_close(acc[0].x, expected, 1e-15);
            assert_close(acc[1].x, -expected, 1e-15);
        }
    }

    /// On a periodic lattice, for the divergence-free shear v = (sin 2πy, 0), the term is
    /// ν ∇²v with ν = α h c0/(2(d + 2)): −4π² ν sin 2πy, to the lattice sums' error (at
    /// h = 2 Δx the term is 0.981 of that; 0.966 at 1.5 Δx and 0.916 at 1.2 Δx, the same at
    /// 40 and 80 particles a wavelength); and Σ m a = 0 to round-off on a jittered lattice.
    #[test]
    fn is_a_viscosity_and_conserves_momentum() {
        let n = 40;
        let dx = 1.0 / n as f64;
        let h = 2.0 * dx;
        let viscosity = DeltaSphArtificialViscosity { alpha: 0.1, c0: 10.0, rho0: 1.0 };
        let nu = viscosity.alpha * h * viscosity.c0 / 8.0;
        let tau = 2.0 * std::f64::consts::PI;
        let x = square_lattice(n, 0.0);
        let mut sys = system(fluid(x.clone(), h, dx * dx, 1.0, &[("acc", PropertyKind::Vector)]), periodic(), 3.0);
        set_vector(&mut sys, "v", &x.iter().map(|p| Vector::<2>::new((tau * p.y).sin(), 0.0)).collect::<Vec<_>>());
        run(&mut sys, QuinticSpline, (viscosity,));
        let acc = vector(&sys, "acc");
        let peak = tau * tau * nu;
        for (p, a) in x.iter().zip(&acc) {
            let exact = -peak * (tau * p.y).sin();
            assert!((a.x - 0.981 * exact).abs() < 0.002 * peak, "at {p}: {} against {exact}", a.x);
            assert!(a.y.abs() < 1e-12 * peak, "at {p}: {}", a.y);
        }

        let x = square_lattice(14, 0.5);
        let dx = 1.0 / 14.0;
        let mut sys =
            system(fluid(x.clone(), 1.2 * dx, dx * dx, 1.0, &[("acc", PropertyKind::Vector)]), periodic(), 3.0);
        let v: Vec<Vector<2>> = x.iter().map(|p| Vector::<2>::new((tau * p.y).sin(), (tau * p.x).cos())).collect();
        set_vector(&mut sys, "v", &v);
        set_scalar(&mut sys, "rho", &(0..x.len()).map(|i| 1.0 + 0.01 * noise(i)).collect::<Vec<_>>());
        run(&mut sys, QuinticSpline, (viscosity,));
        let (a, m) = (vector(&sys, "acc"), scalar(&sys, "m"));
        let total: Vector<2> = a.iter().zip(&m).map(|(a, m)| a * *m).sum();
        let scale: f64 = a.iter().zip(&m).map(|(a, m)| a.norm() * m).sum();
        assert!(total.norm() < 1e-14 * scale, "Σ m a = {total} for Σ m |a| = {scale}");
    }
}
