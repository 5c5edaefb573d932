//! A rank's share of a distributed run: the particles it owns, the halo copies of the others'
//! that its sweeps read, and the traffic that keeps them up to date.

use std::collections::HashMap;
use std::time::{Duration, Instant};

use super::communicator::{self, Communicator};
use super::rows::{pack, pack_tags, unpack, unpack_tags};
use crate::decomposition::{Decomposition, halo_properties, imbalance};
use crate::dsl::{Stage, System};
use crate::error::{Result, SphError};
use crate::particles::{ParticleSet, Particles, PropertyKind, Tag, names};
use crate::solver::Exchange;
use crate::types::Vector;

/// The property that numbers every particle of a set across the ranks (its index in the set
/// the run started from): what the ranks agree on the order of a halo by, and what a gathered
/// snapshot is sorted by.
pub const GLOBAL_INDEX: &str = "global_index";

/// The property that holds where each particle was when the halos were last made: once some
/// particle has moved by half the skin since, they are made afresh.
pub const PLANNED_POSITION: &str = "x_halo";

/// The imbalance ([`imbalance`]) past which the domain is cut afresh when the halos are made.
const REBALANCE_PAST: f64 = 1.1;

/// One rank's part of a run over several ranks.
///
/// Each rank owns the particles of its box of a [`Decomposition`] of the domain; its sets hold
/// those, and after them, tagged [`Tag::Remote`], copies of every particle the other ranks own
/// within reach of its box (the support of the kernel plus a skin): its halo. Before every
/// stage ([`Exchange::before_stage`]) the owners send the halo copies what the stage reads at
/// sources ([`halo_properties`]), so a rank's sweeps over its own particles see every
/// neighbour with the values its owner has; the `real` groups take no halo copy as a
/// destination. Once some particle has moved by half the skin since the halos were made, they
/// are made again: the particles that left a box go to its new owner (the domain is cut afresh
/// when the counts drift more than 10 % from even), and every rank receives its new halo.
///
/// The ranks agree on the order of each message by [`GLOBAL_INDEX`], so a rank's own
/// reordering (the neighbour search sorts particles by cell) needs no traffic. A run on P ranks
/// is the one-rank run to round-off (sums over neighbours run in another order) and
/// bit-identical from run to run on the same P.
pub struct Partition<const D: usize> {
    communicator: Box<dyn Communicator>,
    decomposition: Decomposition<D>,
    skin: f64,
    /// The support radius plus the skin: how far from a box its halo reaches.
    reach: f64,
    /// One plan a set, in the order of the sets.
    plans: Vec<SetPlan>,
    /// The system's rebuild count when the plans' rows were resolved; `None` when they must be.
    resolved_at: Option<u64>,
    traffic: Traffic,
}

/// Who sends whom which particles of one set before a stage.
#[derive(Debug, Default)]
struct SetPlan {
    /// By rank: the global indices of the particles this rank sends it, increasing.
    sends: Vec<Vec<u64>>,
    /// By rank: the global indices of the halo copies it sends this rank, in its order.
    receives: Vec<Vec<u64>>,
    /// `sends` as rows of the set now.
    send_rows: Vec<Vec<usize>>,
    /// `receives` as rows of the set now.
    receive_rows: Vec<Vec<usize>>,
}

/// What a rank's halo has cost so far.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Traffic {
    /// Halo exchanges (one before every stage that sweeps pairs).
    pub exchanges: u64,
    /// Values (`f64`) sent to other ranks by those exchanges.
    pub values_sent: u64,
    /// Times the halos were made (the first time included).
    pub replans: u64,
    /// Particles this rank sent to a new owner.
    pub migrated: u64,
    /// Times the domain was cut afresh after the first.
    pub rebalances: u64,
    /// Wall time in all of it, waiting for the other ranks included.
    pub time: Duration,
}

impl<const D: usize> Partition<D> {
    /// This rank's share of `system`, which holds all particles of the run, the same on every
    /// rank (as a case makes them, or as a snapshot holds them): the domain is cut by the
    /// particles' count, the particles of the other ranks' boxes are dropped, and the halo is
    /// received. `skin` is how far past the support the halo reaches (the neighbour lists'
    /// skin is the natural one): the halos are made afresh once some particle moves by half of
    /// it. Every rank calls this together.
    ///
    /// Fails when `skin` is negative or not finite, when the sets hold halo copies already, or
    /// when the decomposition fails (more ranks than particles).
    pub fn new(communicator: Box<dyn Communicator>, system: &mut System<D>, skin: f64) -> Result<Self> {
        if !(skin.is_finite() && skin >= 0.0) {
            return Err(SphError::BadSetting {
                what: "the skin of the halos".into(),
                reason: format!("{skin} must be a finite distance, zero or more"),
            });
        }
        let mut largest_h = 0.0_f64;
        for set in system.particles_mut().sets_mut() {
            if set.tags().contains(&Tag::Remote) {
                return Err(SphError::BadSetting {
                    what: format!("distributing set `{}`", set.name()),
                    reason: "it holds halo copies (tag Remote) already: start from the whole set".into(),
                });
            }
            if !set.has(GLOBAL_INDEX) {
                set.set_scalar(GLOBAL_INDEX, (0..set.len()).map(|i| i as f64).collect())?;
            }
            set.add_property(PLANNED_POSITION, PropertyKind::Vector)?;
            largest_h = set.scalar(names::SMOOTHING_LENGTH)?.iter().copied().fold(largest_h, f64::max);
        }
        let largest_h = communicator::max(communicator.as_ref(), largest_h)?;
        let positions = owned_positions(system.particles())?;
        let decomposition = Decomposition::bisect(system.domain(), &positions, communicator.size())?;
        let rank = communicator.rank();
        for set in system.particles_mut().sets_mut() {
            let x = set.vector(names::POSITION)?;
            let others: Vec<usize> = (0..set.len()).filter(|&i| decomposition.owner(&x[i]) != rank).collect();
            set.remove_particles(&others)?;
        }
        let mut partition = Partition {
            communicator,
            decomposition,
            skin,
            reach: system.radius_scale() * largest_h + skin,
            plans: Vec::new(),
            resolved_at: None,
            traffic: Traffic::default(),
        };
        partition.replan(system)?;
        Ok(partition)
    }

    /// The cuts of the domain now.
    pub fn decomposition(&self) -> &Decomposition<D> {
        &self.decomposition
    }

    /// Every rank's own particles together, on every rank, each set in the order of
    /// [`GLOBAL_INDEX`] and without the partition's own properties: the sets as a run on one
    /// rank holds them, for a snapshot and the diagnostics (which every rank then computes
    /// alike, rather than wait for the first rank to). Every rank calls this together.
    pub fn gather(&self, system: &System<D>) -> Result<Particles<D>> {
        let mut message = Vec::new();
        for set in system.particles().sets() {
            let rows = owned_rows(set);
            message.push(rows.len() as f64);
            pack_tags(set, &rows, &mut message);
            pack(set, &property_names(set), &rows, &mut message)?;
        }
        let incoming = self.communicator.all_gather(&message)?;
        let mut gathered = Particles::new();
        for set in system.particles().sets() {
            let mut whole = set.clone();
            whole.remove_particles(&(0..set.len()).collect::<Vec<_>>())?;
            gathered.add(whole)?;
        }
        let mut at = vec![0; incoming.len()];
        for (s, whole) in gathered.sets_mut().iter_mut().enumerate() {
            let names = property_names(&system.particles().sets()[s]);
            for (message, at) in incoming.iter().zip(&mut at) {
                *at += append(whole, &names, &message[*at..])?;
            }
            let gid = whole.scalar(GLOBAL_INDEX)?;
            let mut order: Vec<usize> = (0..whole.len()).collect();
            order.sort_by(|&a, &b| gid[a].total_cmp(&gid[b]));
            whole.permute(&order)?;
            whole.remove_property(GLOBAL_INDEX)?;
            whole.remove_property(PLANNED_POSITION)?;
        }
        Ok(gathered)
    }

    /// True when some particle of some rank has moved by half the skin since the halos were
    /// made (a NaN position does not count: the run's checks report it).
    fn moved_far(&self, system: &System<D>) -> Result<bool> {
        let domain = system.domain();
        let mut farthest = 0.0_f64;
        for set in system.particles().sets() {
            let (x, planned) = (set.vector(names::POSITION)?, set.vector(PLANNED_POSITION)?);
            for ((x, planned), _) in x.iter().zip(planned).zip(set.tags()).filter(|(_, t)| **t != Tag::Remote) {
                farthest = farthest.max(domain.min_image(x - planned).norm());
            }
        }
        let farthest = communicator::max(self.communicator.as_ref(), farthest)?;
        Ok(farthest >= 0.5 * self.skin * (1.0 - 1e-6))
    }

    /// Makes the halos afresh: drops the halo copies, cuts the domain again if the counts
    /// drifted, sends every particle that left this rank's box to its owner, and receives the
    /// new halo, every property of it.
    fn replan(&mut self, system: &mut System<D>) -> Result<()> {
        self.traffic.replans += 1;
        let (rank, ranks) = (self.communicator.rank(), self.communicator.size());
        for set in system.particles_mut().sets_mut() {
            let halo: Vec<usize> = (0..set.len()).filter(|&i| set.tags()[i] == Tag::Remote).collect();
            set.remove_particles(&halo)?;
        }
        self.rebalance_if_uneven(system)?;

        // Migration: every particle to the owner of where it is.
        let mut outgoing = vec![Vec::new(); ranks];
        for set in system.particles_mut().sets_mut() {
            let names = property_names(set);
            let x = set.vector(names::POSITION)?;
            let owners: Vec<usize> = x.iter().map(|x| self.decomposition.owner(x)).collect();
            for (to, message) in outgoing.iter_mut().enumerate() {
                let rows: Vec<usize> = (0..set.len()).filter(|&i| owners[i] == to && to != rank).collect();
                message.push(rows.len() as f64);
                pack_tags(set, &rows, message);
                pack(set, &names, &rows, message)?;
                self.traffic.migrated += rows.len() as u64;
            }
            let leaving: Vec<usize> = (0..set.len()).filter(|&i| owners[i] != rank).collect();
            set.remove_particles(&leaving)?;
        }
        let incoming = self.communicator.exchange(outgoing)?;
        let mut at = vec![0; ranks];
        for set in system.particles_mut().sets_mut() {
            let names = property_names(set);
            for (message, at) in incoming.iter().zip(&mut at) {
                *at += append(set, &names, &message[*at..])?;
            }
        }

        // The halos: to every other rank, this rank's particles within reach of its box, in
        // the order of their global index.
        let mut outgoing = vec![Vec::new(); ranks];
        let mut plans = Vec::new();
        for set in system.particles().sets() {
            let names = property_names(set);
            let gid = set.scalar(GLOBAL_INDEX)?;
            let mut halos = self.decomposition.halos(set.vector(names::POSITION)?, self.reach)?;
            let mut plan = SetPlan::default();
            for (rows, message) in halos.iter_mut().zip(&mut outgoing) {
                rows.sort_by(|&a, &b| gid[a].total_cmp(&gid[b]));
                message.push(rows.len() as f64);
                pack(set, &names, rows, message)?;
                plan.sends.push(rows.iter().map(|&i| gid[i] as u64).collect());
            }
            plans.push(plan);
        }
        let incoming = self.communicator.exchange(outgoing)?;
        let mut at = vec![0; ranks];
        for (set, plan) in system.particles_mut().sets_mut().iter_mut().zip(&mut plans) {
            let names = property_names(set);
            for (message, at) in incoming.iter().zip(&mut at) {
                let first = set.len();
                let count = *message.get(*at).ok_or_else(|| truncated(set))? as usize;
                let rows: Vec<usize> = set.add_particles(count).collect();
                *at += 1 + unpack(set, &names, &rows, &message[*at + 1..])?;
                set.tags_mut()[first..].fill(Tag::Remote);
                let gid = set.scalar(GLOBAL_INDEX)?;
                plan.receives.push(rows.iter().map(|&i| gid[i] as u64).collect());
            }
        }
        for set in system.particles_mut().sets_mut() {
            let x = set.vector(names::POSITION)?.to_vec();
            set.vector_mut(PLANNED_POSITION)?.copy_from_slice(&x);
        }
        self.plans = plans;
        self.resolved_at = None;
        system.update_neighbours()
    }

    /// Cuts the domain afresh when the most loaded rank would own more than
    /// [`REBALANCE_PAST`] times the mean count.
    fn rebalance_if_uneven(&mut self, system: &System<D>) -> Result<()> {
        let positions = owned_positions(system.particles())?;
        let counts = self.decomposition.counts(&positions);
        let counts =
            communicator::sum(self.communicator.as_ref(), &counts.iter().map(|&c| c as f64).collect::<Vec<_>>())?;
        if imbalance(&counts.iter().map(|&c| c as usize).collect::<Vec<_>>()) <= REBALANCE_PAST {
            return Ok(());
        }
        let flat: Vec<f64> = positions.iter().flat_map(|x| x.iter().copied()).collect();
        let all: Vec<Vector<D>> = self
            .communicator
            .all_gather(&flat)?
            .iter()
            .flat_map(|rank| rank.chunks_exact(D).map(Vector::from_column_slice).collect::<Vec<_>>())
            .collect();
        self.decomposition = Decomposition::bisect(system.domain(), &all, self.communicator.size())?;
        self.traffic.rebalances += 1;
        Ok(())
    }

    /// The rows of every plan in the order of the particles now (after the neighbour search
    /// reordered them, say).
    fn resolve(&mut self, system: &System<D>) -> Result<()> {
        if self.resolved_at == Some(system.rebuilds()) {
            return Ok(());
        }
        for (set, plan) in system.particles().sets().iter().zip(&mut self.plans) {
            let gid = set.scalar(GLOBAL_INDEX)?;
            let (mut owned, mut remote) = (HashMap::new(), HashMap::new());
            for (i, (&g, &tag)) in gid.iter().zip(set.tags()).enumerate() {
                if tag == Tag::Remote { &mut remote } else { &mut owned }.insert(g as u64, i);
            }
            let rows = |gids: &[Vec<u64>], of: &HashMap<u64, usize>| -> Result<Vec<Vec<usize>>> {
                gids.iter()
                    .map(|g| g.iter().map(|g| of.get(g).copied().ok_or_else(|| lost(set, *g))).collect())
                    .collect()
            };
            plan.send_rows = rows(&plan.sends, &owned)?;
            plan.receive_rows = rows(&plan.receives, &remote)?;
        }
        self.resolved_at = Some(system.rebuilds());
        Ok(())
    }
}

impl<const D: usize> Exchange<D> for Partition<D> {
    fn before_stage(&mut self, system: &mut System<D>, stage: &dyn Stage<D>) -> Result<()> {
        let started = Instant::now();
        if self.moved_far(system)? {
            self.replan(system)?;
        }
        let properties: Vec<String> = halo_properties(stage).into_iter().map(String::from).collect();
        if !properties.is_empty() {
            self.resolve(system)?;
            let sources = stage.sources().iter().map(|s| system.set_index(s)).collect::<Result<Vec<_>>>()?;
            let sets = system.particles().sets();
            let mut outgoing = vec![Vec::new(); self.communicator.size()];
            for (to, message) in outgoing.iter_mut().enumerate() {
                for &s in &sources {
                    pack(&sets[s], &properties, &self.plans[s].send_rows[to], message)?;
                }
                if to != self.communicator.rank() {
                    self.traffic.values_sent += message.len() as u64;
                }
            }
            let incoming = self.communicator.exchange(outgoing)?;
            let sets = system.particles_mut().sets_mut();
            for (from, message) in incoming.iter().enumerate() {
                let mut at = 0;
                for &s in &sources {
                    at += unpack(&mut sets[s], &properties, &self.plans[s].receive_rows[from], &message[at..])?;
                }
            }
            self.traffic.exchanges += 1;
        }
        self.traffic.time += started.elapsed();
        Ok(())
    }

    fn agree_on_step(&self, dt: f64) -> Result<f64> {
        communicator::min(self.communicator.as_ref(), dt)
    }

    fn sum(&self, values: &[f64]) -> Result<Vec<f64>> {
        communicator::sum(self.communicator.as_ref(), values)
    }

    fn gather(&self, system: &System<D>) -> Result<Particles<D>> {
        Partition::gather(self, system)
    }

    fn rank(&self) -> usize {
        self.communicator.rank()
    }

    fn ranks(&self) -> usize {
        self.communicator.size()
    }

    fn traffic(&self) -> Traffic {
        self.traffic
    }
}

/// The names of every property of a set, in its order.
fn property_names<const D: usize>(set: &ParticleSet<D>) -> Vec<String> {
    set.properties().map(|(name, _)| name.to_string()).collect()
}

/// The rows of a set's own particles (not halo copies).
fn owned_rows<const D: usize>(set: &ParticleSet<D>) -> Vec<usize> {
    (0..set.len()).filter(|&i| set.tags()[i] != Tag::Remote).collect()
}

/// The positions of every set's own particles, set after set.
fn owned_positions<const D: usize>(particles: &Particles<D>) -> Result<Vec<Vector<D>>> {
    let mut positions = Vec::new();
    for set in particles.sets() {
        let x = set.vector(names::POSITION)?;
        positions.extend(owned_rows(set).into_iter().map(|i| x[i]));
    }
    Ok(positions)
}

/// Appends the particles of a message part `[count, tags, properties]` to `set`; returns the
/// number of values read.
fn append<const D: usize>(set: &mut ParticleSet<D>, names: &[String], data: &[f64]) -> Result<usize> {
    let count = *data.first().ok_or_else(|| truncated(set))? as usize;
    let rows: Vec<usize> = set.add_particles(count).collect();
    let tags = unpack_tags(set, &rows, &data[1..])?;
    Ok(1 + tags + unpack(set, names, &rows, &data[1 + tags..])?)
}

fn truncated<const D: usize>(set: &ParticleSet<D>) -> SphError {
    SphError::BadSetting {
        what: format!("particles received for set `{}`", set.name()),
        reason: "the message ends before their count: every rank must run the same sets".into(),
    }
}

fn lost<const D: usize>(set: &ParticleSet<D>, gid: u64) -> SphError {
    SphError::BadSetting {
        what: format!("the halo of set `{}`", set.name()),
        reason: format!("particle {gid} of the plan is no longer on this rank: the halos were not made afresh"),
    }
}
