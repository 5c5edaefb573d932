use sph_runtime::prelude::*;

/// A body force per unit mass, dv_i/dt += g s(t): gravity, or the force that drives a
/// channel flow (Morris, Fox & Zhu 1997's Poiseuille flow), switched on over `ramp` with
/// s(t) = (1 − cos(π t/ramp))/2 for t < ramp and 1 after ([`ramp_factor`]; PySPH's hydrostatic
/// tank's damping factor), or at once with `ramp` = 0. A fluid that starts at rest and at its
/// reference density then settles into the hydrostatic state without a pressure wave.
///
/// Adds to `acc` in `initialize`, so it goes after the equation that zeroes `acc` in the same
/// group (the pressure gradient). With g = 0 it leaves `acc` bit for bit as it was.
#[derive(Debug, Clone, Copy)]
pub struct BodyForce<const D: usize> {
    /// The force per unit mass g.
    pub g: Vector<D>,
    /// The time over which it is switched on (0: from the start).
    pub ramp: f64,
}

/// s(t) = (1 − cos(π t/ramp))/2 for 0 ≤ t < ramp, 1 after (and always when `ramp` is 0): a
/// smooth start, with zero slope at both ends.
pub fn ramp_factor(t: f64, ramp: f64) -> f64 {
    if t >= ramp { 1.0 } else { 0.5 * (1.0 - (std::f64::consts::PI * t.max(0.0) / ramp).cos()) }
}

#[equation]
impl<const D: usize> BodyForce<D> {
    fn initialize(&self, d_acc: &mut Vector<D>, t: f64) {
        *d_acc += self.g * ramp_factor(t, self.ramp);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::basic::PressureGradient;
    use crate::testing::*;
    use sph_runtime::kernel::CubicSpline;

    #[test]
    fn it_adds_to_what_the_pressure_gradient_computes() {
        let x = [0.0, 1.0].map(Vector::<1>::new).to_vec();
        let extra = [("p", PropertyKind::Scalar), ("acc", PropertyKind::Vector)];
        let mut alone = system(fluid(x.clone(), 1.0, 1.0, 1.0, &extra), open(), 2.0);
        let mut forced = system(fluid(x, 1.0, 1.0, 1.0, &extra), open(), 2.0);
        for sys in [&mut alone, &mut forced] {
            set_scalar(sys, "p", &[1.0, 0.0]);
        }
        run(&mut alone, CubicSpline, (PressureGradient,));
        run(&mut forced, CubicSpline, (PressureGradient, BodyForce { g: Vector::<1>::new(-9.81), ramp: 0.0 }));
        for (a, b) in vector(&alone, "acc").iter().zip(vector(&forced, "acc")) {
            assert_close(b.x, a.x - 9.81, 1e-14);
        }
    }

    #[test]
    fn the_ramp_rises_smoothly_from_zero_to_one() {
        assert_eq!(ramp_factor(0.0, 2.0), 0.0);
        assert_close(ramp_factor(1.0, 2.0), 0.5, 1e-15);
        assert_eq!(ramp_factor(2.0, 2.0), 1.0);
        assert_eq!(ramp_factor(0.0, 0.0), 1.0);
        assert_eq!(ramp_factor(7.0, 2.0), 1.0);
    }
}
