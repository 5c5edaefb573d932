//! Where the wall time of a run goes: each stage's own time, the neighbour search, the
//! integrator and the checks, summed over the steps.

use std::time::Duration;

/// Wall time per part of the time loop, in the order the parts first ran.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Timings {
    parts: Vec<(String, Duration)>,
}

/// The part that holds the neighbour search (rebuilds and neighbour lists).
pub const NEIGHBOURS: &str = "neighbour search";
/// The part that holds the integrator's updates of the variables.
pub const INTEGRATOR: &str = "integrator";
/// The part that holds a distributed run's halo exchanges and migrations (waiting for the
/// other ranks included).
pub const HALO: &str = "halo exchange";
/// The part that holds the checks for non-finite values and run-away particles.
pub const CHECKS: &str = "checks";

impl Timings {
    /// Adds `time` to `part`.
    pub fn add(&mut self, part: &str, time: Duration) {
        match self.parts.iter_mut().find(|(name, _)| name == part) {
            Some((_, total)) => *total += time,
            None => self.parts.push((part.to_string(), time)),
        }
    }

    /// The parts and their times, in the order they first ran.
    pub fn parts(&self) -> &[(String, Duration)] {
        &self.parts
    }

    /// The time of all parts together.
    pub fn total(&self) -> Duration {
        self.parts.iter().map(|(_, t)| *t).sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parts_add_up_in_first_run_order() {
        let mut t = Timings::default();
        t.add("rates", Duration::from_millis(3));
        t.add(NEIGHBOURS, Duration::from_millis(1));
        t.add("rates", Duration::from_millis(2));
        let names: Vec<&str> = t.parts().iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(names, ["rates", NEIGHBOURS]);
        assert_eq!(t.parts()[0].1, Duration::from_millis(5));
        assert_eq!(t.total(), Duration::from_millis(6));
    }
}
