//! Particles for the I/O tests: every kind of property, both tags, constants, values whose
//! bits a lossy round trip would change.

use crate::io::SolverInfo;
use crate::particles::{ParticleSet, Particles, PropertyKind, Tag};
use crate::types::{Tensor, Vector};

/// A value per (particle, component) that uses all 52 mantissa bits, plus a few specials.
fn value(set: usize, i: usize, c: usize) -> f64 {
    match (i + c) % 7 {
        0 => -0.0,
        1 => f64::MIN_POSITIVE / 3.0, // subnormal
        2 => 1.0e300 * (i as f64 + 1.0),
        _ => (0.1 + set as f64) * std::f64::consts::PI.powi((i + 3 * c) as i32 % 11) / 3.0,
    }
}

/// A `fluid` set of 7 particles (two of them boundary) with `rho`, `x`, `v`, `gradv`, a
/// scalar named `p`, a vector `a`, a constant `dt_cfl` and an empty constant; a `wall` set
/// of 3 boundary particles with only `x` and `m`; and an empty set `probe` with one vector.
pub(crate) fn sample<const D: usize>() -> Particles<D> {
    let mut fluid = ParticleSet::<D>::new("fluid", 7);
    fluid.set_scalar("rho", (0..7).map(|i| value(0, i, 0)).collect()).unwrap();
    fluid.set_vector("x", (0..7).map(|i| Vector::<D>::from_fn(|c, _| value(0, i, c + 1))).collect()).unwrap();
    fluid.set_vector("v", (0..7).map(|i| Vector::<D>::from_fn(|c, _| value(0, i, c + 4))).collect()).unwrap();
    fluid.set_tensor("gradv", (0..7).map(|i| Tensor::<D>::from_fn(|r, c| value(0, i, 10 * r + c))).collect()).unwrap();
    fluid.add_property("p", PropertyKind::Scalar).unwrap();
    fluid.set_vector("a", (0..7).map(|i| Vector::<D>::from_fn(|c, _| -value(0, i, c + 7))).collect()).unwrap();
    fluid.tags_mut()[2] = Tag::Boundary;
    fluid.tags_mut()[6] = Tag::Boundary;
    fluid.set_constant("dt_cfl", vec![0.25, f64::MAX, -1.5e-310]);
    fluid.set_constant("empty", vec![]);

    let mut wall = ParticleSet::<D>::new("wall", 3);
    wall.set_vector("x", (0..3).map(|i| Vector::<D>::from_fn(|c, _| value(1, i, c))).collect()).unwrap();
    wall.set_scalar("m", vec![1.0, 2.0, 3.0]).unwrap();
    wall.tags_mut().fill(Tag::Boundary);

    let mut probe = ParticleSet::<D>::new("probe", 0);
    probe.add_property("x", PropertyKind::Vector).unwrap();

    let mut particles = Particles::new();
    // Not in alphabetical order, so that the set order has to be kept by the file.
    particles.add(wall).unwrap();
    particles.add(fluid).unwrap();
    particles.add(probe).unwrap();
    particles
}

/// Solver state with values that do not survive a lossy round trip.
pub(crate) fn info() -> SolverInfo {
    SolverInfo { t: 0.1 + 0.2, dt: 1.0 / 3.0e4, count: 1 << 40, rebuilds: 7 }
}

/// Panics unless both particle collections hold the same bits.
pub(crate) fn assert_bit_identical<const D: usize>(a: &Particles<D>, b: &Particles<D>) {
    let names = |p: &Particles<D>| p.sets().iter().map(|s| s.name().to_string()).collect::<Vec<_>>();
    assert_eq!(names(a), names(b), "set order");
    for (sa, sb) in a.sets().iter().zip(b.sets()) {
        let props = |s: &ParticleSet<D>| s.properties().map(|(n, k)| (n.to_string(), k)).collect::<Vec<_>>();
        assert_eq!(props(sa), props(sb), "properties of {}", sa.name());
        assert_eq!(sa.tags(), sb.tags(), "tags of {}", sa.name());
        for (name, _) in sa.properties() {
            let bits =
                |s: &ParticleSet<D>| s.data(name).unwrap().to_flat().iter().map(|v| v.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(sa), bits(sb), "{} of {}", name, sa.name());
        }
        let constant_bits = |s: &ParticleSet<D>| {
            s.constants()
                .iter()
                .map(|(k, v)| (k.clone(), v.iter().map(|x| x.to_bits()).collect::<Vec<_>>()))
                .collect::<Vec<_>>()
        };
        assert_eq!(constant_bits(sa), constant_bits(sb), "constants of {}", sa.name());
    }
}
