//! The domain travels with the snapshots, as constants of every set, so the analysis commands
//! (`sph spectrum`, `sph ftle`) know the box and which of its axes are periodic.

use sph_runtime::nnps::Domain;
use sph_runtime::{ParticleSet, Vector};

/// Lower corner.
const LO: &str = "domain_lo";
/// Upper corner.
const HI: &str = "domain_hi";
/// 1 for a periodic axis, 0 for a bounded one.
const PERIODIC: &str = "domain_periodic";

/// Stores `domain` in the set's constants.
pub fn store<const D: usize>(set: &mut ParticleSet<D>, domain: &Domain<D>) {
    set.set_constant(LO, domain.lo().as_slice().to_vec());
    set.set_constant(HI, domain.hi().as_slice().to_vec());
    set.set_constant(PERIODIC, domain.periodic_axes().map(|p| f64::from(u8::from(p))).to_vec());
}

/// The domain a set's constants hold; `None` when they hold none. A snapshot written before
/// the periodicity was stored has every axis periodic (tgv2d, the only case then).
pub fn stored<const D: usize>(set: &ParticleSet<D>) -> Option<Domain<D>> {
    let corner = |name: &str| set.constant(name).filter(|c| c.len() == D).map(Vector::<D>::from_column_slice);
    let (lo, hi) = (corner(LO)?, corner(HI)?);
    let mut periodic = [true; D];
    if let Some(axes) = set.constant(PERIODIC).filter(|c| c.len() == D) {
        for (p, a) in periodic.iter_mut().zip(axes) {
            *p = *a != 0.0;
        }
    }
    Domain::new(lo, hi, periodic).ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_domain_round_trips_through_the_constants() {
        let domain = Domain::new(Vector::<2>::new(0.0, -0.1), Vector::<2>::new(1.0, 1.1), [true, false]).unwrap();
        let mut set = ParticleSet::<2>::new("fluid", 0);
        assert!(stored(&set).is_none());
        store(&mut set, &domain);
        assert_eq!(stored(&set), Some(domain));
        set.set_constant(PERIODIC, vec![]);
        assert_eq!(stored(&set).unwrap().periodic_axes(), [true, true], "old snapshots: periodic");
    }
}
