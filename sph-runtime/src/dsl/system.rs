//! The particle sets of a run together with their neighbour search, as the groups use them.

use std::time::{Duration, Instant};

use rayon::prelude::*;

use crate::error::{Result, SphError};
use crate::nnps::{Domain, NeighbourList, NeighbourSearch};
use crate::particles::{Particles, PropertyData, names};

/// The property that holds, with a [neighbour skin](System::set_neighbour_skin), the positions
/// the neighbour lists were built at: a property of each set, so that it moves with the
/// particles and a snapshot holds it, and a restart rebuilds the very lists the run had.
pub const LISTED_POSITION: &str = "x_nnps";

/// Particles, domain and neighbour search of one run. The neighbour lists are built on
/// demand for each (destination, source) pair of sets and kept until the particles move
/// ([`System::update_neighbours`]), so every group of a stage shares them; with a
/// [neighbour skin](System::set_neighbour_skin) they are kept over several moves.
pub struct System<const D: usize> {
    particles: Particles<D>,
    search: NeighbourSearch<D>,
    radius_scale: f64,
    /// The lists the sweeps use, one per (destination, source) pair of sets.
    lists: Vec<Slot>,
    /// With a skin: the lists with the skin, built at [`LISTED_POSITION`], that `lists` are
    /// narrowed from after every move.
    wide: Vec<Slot>,
    /// The particles moved since the last rebuild: rebuild before the next list is built.
    stale: bool,
    /// Wall time spent in rebuilds and list builds since [`System::take_neighbour_time`].
    neighbour_time: Duration,
    /// With a skin: the binning is that of the positions in [`LISTED_POSITION`] (true after a
    /// rebuild; false after a restart, until the lists are rebuilt from them).
    binned_as_listed: bool,
    /// Rebuilds (binning and reordering) so far.
    rebuilds: u64,
    /// Pair loops may run several neighbours at once (see [`Group::vectorised`]).
    ///
    /// [`Group::vectorised`]: super::Group::vectorised
    lanes: bool,
}

impl<const D: usize> System<D> {
    /// A system whose neighbour search covers kernels of support up to `radius_scale · h`.
    /// The particles are checked (and binned) now; they are reordered by cell when the first
    /// neighbour list is built, as after every move, so a run restarted from a snapshot
    /// reorders at the same moments as the run that wrote it.
    pub fn new(particles: Particles<D>, domain: Domain<D>, radius_scale: f64) -> Result<Self> {
        let mut search = NeighbourSearch::new(domain, radius_scale)?;
        search.rebuild_in_place(&particles)?;
        Ok(System {
            particles,
            search,
            radius_scale,
            lists: Vec::new(),
            wide: Vec::new(),
            stale: true,
            neighbour_time: Duration::ZERO,
            binned_as_listed: false,
            rebuilds: 0,
            lanes: true,
        })
    }

    /// Lets the groups' pair loops run [`LANES`](crate::lanes::LANES) neighbours at once
    /// where their equations allow it (true, the default), or keeps every loop one neighbour
    /// at a time, as the equations are written (the results differ by round-off).
    pub fn set_lanes(&mut self, lanes: bool) {
        self.lanes = lanes;
    }

    /// Whether pair loops may run several neighbours at once ([`set_lanes`](Self::set_lanes)).
    pub fn lanes(&self) -> bool {
        self.lanes
    }

    /// Keeps neighbour lists over several moves (Verlet lists): they reach `skin` farther
    /// than the support ([`NeighbourSearch::set_skin`]), and are rebuilt only once some
    /// particle has moved by half the skin since they were built; the pair sweeps skip the
    /// pairs beyond the support, so every sweep sees the pairs a fresh list would give it.
    /// Only for runs whose smoothing lengths do not change (the solver checks that no stage
    /// or integrated variable writes `h`). 0 (the default) rebuilds after every move.
    ///
    /// The positions the lists were built at are kept in the property [`LISTED_POSITION`] of
    /// every set; a set that has it already (a restart from a snapshot of a run with a skin)
    /// keeps it, so the lists are rebuilt where that run built them and the restart continues
    /// bit for bit. Fails unless `skin` is finite and not negative.
    pub fn set_neighbour_skin(&mut self, skin: f64) -> Result<()> {
        self.search.set_skin(skin)?;
        if skin > 0.0 {
            for set in self.particles.sets_mut() {
                if !set.has(LISTED_POSITION) {
                    // Not built anywhere yet: the first check finds it moved.
                    set.add_property(LISTED_POSITION, crate::PropertyKind::Vector)?;
                    set.vector_mut(LISTED_POSITION)?.fill(crate::Vector::repeat(f64::NAN));
                }
            }
        }
        self.stale = true;
        self.wide.iter_mut().for_each(|slot| slot.current = false);
        self.binned_as_listed = false;
        Ok(())
    }

    /// The neighbour skin (0: lists are rebuilt after every move).
    pub fn neighbour_skin(&self) -> f64 {
        self.search.skin()
    }

    /// The number of rebuilds (binning and reordering of the particles) so far.
    pub fn rebuilds(&self) -> u64 {
        self.rebuilds
    }

    /// The particle sets.
    pub fn particles(&self) -> &Particles<D> {
        &self.particles
    }

    /// The particle sets, writable. Moving particles makes the neighbour lists stale: call
    /// [`System::update_neighbours`] before the next group runs.
    pub fn particles_mut(&mut self) -> &mut Particles<D> {
        &mut self.particles
    }

    /// The domain.
    pub fn domain(&self) -> &Domain<D> {
        self.search.domain()
    }

    /// The support radius in units of h that the neighbour search covers.
    pub fn radius_scale(&self) -> f64 {
        self.radius_scale
    }

    /// Wraps positions into the box on periodic axes and marks the neighbours stale: the
    /// next neighbour list rebins all particles (reordering each set by cell) first, so
    /// moving particles twice between evaluations costs one rebuild. With a skin, the lists
    /// are kept if they still hold every pair.
    pub fn update_neighbours(&mut self) -> Result<()> {
        let domain = self.search.domain();
        for set in self.particles.sets_mut() {
            if let Ok(x) = set.vector_mut(names::POSITION) {
                x.par_iter_mut().with_min_len(crate::particles::CHEAP_PER_TASK).for_each(|x| *x = domain.wrap(*x));
            }
        }
        self.stale = true;
        Ok(())
    }

    /// The index of a set by name.
    pub fn set_index(&self, name: &str) -> Result<usize> {
        self.particles.index(name)
    }

    /// Builds the neighbour lists of `dst` with each of `sources` that are not built yet.
    pub fn ensure_neighbours(&mut self, dst: usize, sources: &[usize]) -> Result<()> {
        let n = self.particles.sets().len();
        if let Some(&bad) = sources.iter().chain([&dst]).find(|&&s| s >= n) {
            return Err(SphError::BadSetting {
                what: "neighbour list".into(),
                reason: format!("set index {bad} out of range: there are {n} sets"),
            });
        }
        let started = Instant::now();
        let skin = self.search.skin() > 0.0;
        if self.stale {
            if !self.lists_still_hold() {
                self.search.rebuild(&mut self.particles)?;
                self.rebuilds += 1;
                self.wide.iter_mut().for_each(|slot| slot.current = false);
                if skin {
                    for set in self.particles.sets_mut() {
                        let mut listed = set.take(LISTED_POSITION)?;
                        if let PropertyData::Vector(listed) = &mut listed {
                            listed.copy_from_slice(set.vector(names::POSITION)?);
                        }
                        set.put_back(LISTED_POSITION, listed);
                    }
                    self.binned_as_listed = true;
                }
            }
            self.lists.iter_mut().for_each(|slot| slot.current = false);
            self.stale = false;
        }
        self.lists.resize_with(n * n, Slot::default);
        self.wide.resize_with(n * n, Slot::default);
        for &src in sources {
            let k = dst * n + src;
            if self.lists[k].current {
                continue;
            }
            if skin {
                if !self.wide[k].current {
                    self.at_listed_positions(|system| {
                        if !system.binned_as_listed {
                            system.search.rebuild_in_place(&system.particles)?;
                            system.binned_as_listed = true;
                        }
                        system.search.neighbour_list_into(&system.particles, dst, src, &mut system.wide[k].list)
                    })?;
                    self.wide[k].current = true;
                }
                self.search.narrow_list_into(&self.particles, dst, src, &self.wide[k].list, &mut self.lists[k].list)?;
            } else {
                self.search.neighbour_list_into(&self.particles, dst, src, &mut self.lists[k].list)?;
            }
            self.lists[k].current = true;
        }
        self.neighbour_time += started.elapsed();
        Ok(())
    }

    /// True when, with a skin, the lists built (or to be rebuilt from [`LISTED_POSITION`])
    /// still hold every pair within the support: no set changed size since the binning and
    /// every particle moved by less than half the skin since the lists were built (periodic
    /// minimum image; a NaN, as before the first build, fails).
    fn lists_still_hold(&self) -> bool {
        let skin = self.search.skin();
        if skin == 0.0 {
            return false;
        }
        let domain = self.search.domain();
        // Half the skin, less a hair for the rounding of the distances.
        let reach = 0.5 * skin * (1.0 - 1e-9);
        self.particles.sets().iter().enumerate().all(|(s, set)| {
            let binned = self.search.cells_of(s).map(<[u32]>::len);
            let (Ok(x), Ok(listed)) = (set.vector(names::POSITION), set.vector(LISTED_POSITION)) else {
                return false;
            };
            binned == Some(set.len())
                && x.par_chunks(crate::particles::CHEAP_PER_TASK)
                    .zip(listed.par_chunks(crate::particles::CHEAP_PER_TASK))
                    .all(|(x, listed)| {
                        x.iter()
                            .zip(listed)
                            .fold(true, |ok, (x, l)| ok & (domain.min_image(x - l).norm_squared() < reach * reach))
                    })
        })
    }

    /// Runs `f` with the positions of every set swapped with [`LISTED_POSITION`], then swaps
    /// them back (also when `f` fails).
    fn at_listed_positions<T>(&mut self, f: impl FnOnce(&mut Self) -> Result<T>) -> Result<T> {
        let swap = |system: &mut Self| -> Result<()> {
            for set in system.particles.sets_mut() {
                set.swap_properties(names::POSITION, LISTED_POSITION)?;
            }
            Ok(())
        };
        swap(self)?;
        let done = f(self);
        swap(self)?;
        done
    }

    /// The wall time spent rebuilding the neighbour search and building neighbour lists since
    /// the last call (or since the system was made), and starts counting afresh.
    pub fn take_neighbour_time(&mut self) -> Duration {
        std::mem::take(&mut self.neighbour_time)
    }

    /// The particles (writable), the neighbour list of `dst` with `src` (built by
    /// [`System::ensure_neighbours`]) and the domain, borrowed together.
    pub fn split(&mut self) -> (&mut Particles<D>, NeighbourLists<'_>, &Domain<D>) {
        let n = self.particles.sets().len();
        (&mut self.particles, NeighbourLists { lists: &self.lists, sets: n }, self.search.domain())
    }
}

/// A neighbour list kept from one build to the next, to reuse its memory.
#[derive(Default)]
struct Slot {
    list: NeighbourList,
    /// The list is that of the positions now (of the last build, for a list with a skin).
    current: bool,
}

/// The neighbour lists of a system, borrowed.
#[derive(Clone, Copy)]
pub struct NeighbourLists<'a> {
    lists: &'a [Slot],
    sets: usize,
}

impl<'a> NeighbourLists<'a> {
    /// The list of `dst` with `src`, if built for the positions now.
    pub fn get(&self, dst: usize, src: usize) -> Option<&'a NeighbourList> {
        self.lists.get(dst * self.sets + src).filter(|slot| slot.current).map(|slot| &slot.list)
    }
}
