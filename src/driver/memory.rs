//! How much memory a run needs, estimated before the big allocations, and the refusal of a run
//! that needs more than the machine has.
//!
//! A particle costs its columns (8 bytes a scalar, 8·D a vector, 8·D² a tensor: the case's,
//! the scheme's and the integrator's copies) and its rows in the neighbour lists (4 bytes an
//! entry, in the list with the skin and in the narrowed one within the support, with a row
//! offset each). The lists are estimated from the support's volume,
//! `V_D (r + s)^D / Δx^D` neighbours per particle (r = radius scale × h, s the skin), which
//! on a lattice is within a few per cent of the count. The estimate is checked twice: before
//! the case builds its particles, an upper bound of their number (the domain's volume over
//! Δx^D) at the case's own columns alone, so that an absurd resolution is refused instead of
//! failing an allocation; then, once the particles and the scheme's columns exist and before
//! the lists are built, the full estimate with the real count.
//!
//! The lists' blocks grow by doubling, so up to twice the entries are held: the estimate
//! counts twice. Measured, the resident memory of `tgv3d` (edac) grew by 2049 bytes a particle
//! from 32³ to 48³, against 2194 estimated.

use sph_runtime::Particles;
use sph_runtime::nnps::Domain;

/// Bytes of one list entry (a `u32` index, held up to twice as the blocks grow) and of one
/// row offset.
const ENTRY: f64 = 2.0 * 4.0;
const ROW: f64 = 8.0;

/// A run's memory, estimated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    /// Particles of every set.
    pub particles: f64,
    /// Bytes per particle: columns and neighbour lists.
    pub bytes_per_particle: f64,
}

impl Estimate {
    /// The bytes of the whole run.
    pub fn bytes(&self) -> f64 {
        self.particles * self.bytes_per_particle
    }

    /// Fails, giving the estimate, when the run needs more than `available` bytes.
    pub fn check(&self, available: Option<f64>, what: &str) -> Result<(), String> {
        match available {
            _ if !self.bytes().is_finite() => Err(format!(
                "{what} needs more memory than any machine has ({:.3e} particles): lower the resolution",
                self.particles
            )),
            Some(available) if self.bytes() > available => Err(format!(
                "{what} needs about {} ({:.3e} particles at {:.0} bytes each), more than the {} of memory \
                 available: lower the resolution",
                gigabytes(self.bytes()),
                self.particles,
                self.bytes_per_particle,
                gigabytes(available)
            )),
            _ => Ok(()),
        }
    }
}

fn gigabytes(bytes: f64) -> String {
    format!("{:.3} GB", bytes / 1e9)
}

/// The memory the system can give now (`MemAvailable` of `/proc/meminfo`), if it says.
pub fn available() -> Option<f64> {
    let info = std::fs::read_to_string("/proc/meminfo").ok()?;
    let line = info.lines().find(|l| l.starts_with("MemAvailable:"))?;
    let kilobytes: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kilobytes * 1024.0)
}

/// An upper bound before the particles exist: as many particles as Δx^D cells in the domain,
/// each with the columns a case builds (x, v, m, h, rho, p).
pub fn before_particles<const D: usize>(domain: &Domain<D>, dx: f64) -> Estimate {
    let particles = (0..D).map(|a| domain.length()[a] / dx).product::<f64>();
    Estimate { particles, bytes_per_particle: 8.0 * (2 * D + 4) as f64 }
}

/// The estimate once the particles carry every column of the scheme: the columns as they
/// are, and the neighbour lists a system with support radius `support` and `skin` will keep
/// for spacing `dx`.
pub fn of_run<const D: usize>(particles: &Particles<D>, support: f64, skin: f64, dx: f64) -> Estimate {
    let count: usize = particles.sets().iter().map(|s| s.len()).sum();
    let columns: usize = particles
        .sets()
        .iter()
        .map(|s| s.len() * s.properties().map(|(_, kind)| kind.components(D)).sum::<usize>() * 8)
        .sum();
    let neighbours = |radius: f64| ball_volume(D) * (radius / dx).powi(D as i32);
    let lists = if skin > 0.0 {
        (neighbours(support + skin) + neighbours(support)) * ENTRY + 2.0 * ROW
    } else {
        neighbours(support) * ENTRY + ROW
    };
    let count = count.max(1) as f64;
    Estimate { particles: count, bytes_per_particle: columns as f64 / count + lists }
}

/// The volume of the unit ball in `d` dimensions.
fn ball_volume(d: usize) -> f64 {
    match d {
        1 => 2.0,
        2 => std::f64::consts::PI,
        _ => 4.0 / 3.0 * std::f64::consts::PI,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_run_larger_than_the_memory_is_refused_with_its_estimate() {
        let estimate = Estimate { particles: 1e9, bytes_per_particle: 1000.0 };
        let err = estimate.check(Some(16e9), "tgv3d at nx = 1000").unwrap_err();
        assert_eq!(
            err,
            "tgv3d at nx = 1000 needs about 1000.000 GB (1.000e9 particles at 1000 bytes each), more than the \
             16.000 GB of memory available: lower the resolution"
        );
        assert!(estimate.check(Some(2e12), "").is_ok());
        assert!(estimate.check(None, "").is_ok());
    }

    #[test]
    fn the_upper_bound_counts_the_cells_of_the_domain() {
        let domain =
            Domain::periodic(sph_runtime::Vector::<3>::zeros(), sph_runtime::Vector::<3>::repeat(1.0)).unwrap();
        let estimate = before_particles(&domain, 0.1);
        assert!((estimate.particles - 1000.0).abs() < 1e-9);
        assert_eq!(estimate.bytes_per_particle, 80.0);
    }
}
