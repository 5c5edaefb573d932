//! The distributed machinery on ranks that are threads: messages reach their rank, reductions
//! give every rank the same bits, a rank's halo is exactly the others' particles within reach
//! of its box, and a pair sweep over ranks gives the one-rank result, also after the particles
//! moved and migrated.

use std::thread;

use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;

use super::rows::{pack, pack_tags, unpack, unpack_tags};
use super::*;
use crate::dsl::{Group, Stage, System};
use crate::equation;
use crate::kernel::QuinticSpline;
use crate::nnps::Domain;
use crate::particles::{ParticleSet, Particles, Tag};
use crate::solver::Exchange;
use crate::types::{Tensor, Vector};

/// Runs `f` on every rank of `ranks` in-process ranks, each in its thread; the results by rank.
fn on_ranks<T: Send>(ranks: usize, f: impl Fn(InProcess) -> T + Sync) -> Vec<T> {
    thread::scope(|scope| {
        let handles: Vec<_> = InProcess::ranks(ranks).into_iter().map(|c| scope.spawn(|| f(c))).collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    })
}

#[test]
fn every_message_reaches_its_rank_and_sums_are_the_same_bits_everywhere() {
    let got = on_ranks(3, |c| {
        let me = c.rank() as f64;
        let incoming = c.exchange((0..3).map(|to| vec![me, to as f64]).collect()).unwrap();
        let total = sum(&c, &[0.1 * (me + 1.0), 1e16 * (me - 1.0)]).unwrap();
        (incoming, total, max(&c, me).unwrap(), min(&c, me).unwrap())
    });
    for (rank, (incoming, total, largest, smallest)) in got.iter().enumerate() {
        let expected: Vec<Vec<f64>> = (0..3).map(|from| vec![from as f64, rank as f64]).collect();
        assert_eq!(incoming, &expected);
        assert_eq!(total, &got[0].1, "rank {rank}");
        assert_eq!((*largest, *smallest), (2.0, 0.0));
    }
    // Added in rank order: (0.1 + 0.2) + 0.3, not 0.1 + (0.2 + 0.3).
    assert_eq!(got[0].1[0].to_bits(), ((0.1 + 0.2) + 0.30000000000000004_f64).to_bits());
    let err = SingleProcess.exchange(vec![Vec::new(); 2]).unwrap_err().to_string();
    assert!(err.contains("2 messages for 1 ranks"), "{err}");
}

#[test]
fn rows_come_back_as_they_were_packed() {
    let mut set = ParticleSet::<2>::new("fluid", 4);
    set.set_scalar("p", vec![1.0, 2.0, 3.0, 4.0]).unwrap();
    set.set_vector("v", (0..4).map(|i| Vector::<2>::new(i as f64, -(i as f64))).collect()).unwrap();
    set.set_tensor("s", (0..4).map(|i| Tensor::<2>::new(1.0, 2.0, 3.0, i as f64)).collect()).unwrap();
    set.tags_mut()[2] = Tag::Boundary;
    let names: Vec<String> = ["p", "v", "s"].map(String::from).to_vec();
    let mut message = Vec::new();
    pack_tags(&set, &[2, 0], &mut message);
    pack(&set, &names, &[2, 0], &mut message).unwrap();
    assert_eq!(message.len(), 2 * (1 + 1 + 2 + 4));
    let mut copy = ParticleSet::<2>::new("fluid", 2);
    for name in ["p", "v", "s"] {
        copy.add_property(name, set.kind_of(name).unwrap()).unwrap();
    }
    let tags = unpack_tags(&mut copy, &[1, 0], &message).unwrap();
    assert_eq!(unpack(&mut copy, &names, &[1, 0], &message[tags..]).unwrap() + tags, message.len());
    assert_eq!(copy.tags(), &[Tag::Real, Tag::Boundary]);
    assert_eq!(copy.scalar("p").unwrap(), &[1.0, 3.0]);
    assert_eq!(copy.vector("v").unwrap()[1], Vector::<2>::new(2.0, -2.0));
    assert_eq!(copy.tensor("s").unwrap()[0], Tensor::<2>::new(1.0, 2.0, 3.0, 0.0));
    let err = unpack(&mut copy, &names, &[0, 1], &message[..5]).unwrap_err().to_string();
    assert!(err.contains("ends before their `v`"), "{err}");
}

struct Summation;

#[equation]
impl Summation {
    fn interact(&self, d_rho: &mut f64, s_m: f64, wij: f64) {
        *d_rho += s_m * wij;
    }
}

const N: usize = 900;
const H: f64 = 0.05;
const SKIN: f64 = 0.25 * H;

fn domain() -> Domain<2> {
    Domain::periodic(Vector::zeros(), Vector::<2>::new(2.0, 1.0)).unwrap()
}

/// Random particles in the periodic box, with masses that tell them apart.
fn system(seed: u64) -> System<2> {
    let mut rng = Pcg64::seed_from_u64(seed);
    let mut fluid = ParticleSet::<2>::new("fluid", N);
    fluid
        .set_vector("x", (0..N).map(|_| Vector::<2>::new(rng.random_range(0.0..2.0), rng.random())).collect())
        .unwrap();
    fluid.set_scalar("m", (0..N).map(|i| 1.0 + 1e-3 * i as f64).collect()).unwrap();
    fluid.set_scalar("h", vec![H; N]).unwrap();
    fluid.set_scalar("rho", vec![0.0; N]).unwrap();
    // As a partition numbers them, so a one-rank run can be compared particle by particle.
    fluid.set_scalar(GLOBAL_INDEX, (0..N).map(|i| i as f64).collect()).unwrap();
    let mut particles = Particles::new();
    particles.add(fluid).unwrap();
    let mut system = System::new(particles, domain(), 3.0).unwrap();
    system.set_neighbour_skin(SKIN).unwrap();
    system
}

/// Moves every particle by a random step of at most `step`.
fn stir(system: &mut System<2>, step: f64, seed: u64) {
    let fluid = system.particles_mut().get_mut("fluid").unwrap();
    let gid = fluid.scalar(GLOBAL_INDEX).unwrap().to_vec();
    for (x, g) in fluid.vector_mut("x").unwrap().iter_mut().zip(gid) {
        // The same step for a particle on every rank: drawn from its global index.
        let mut rng = Pcg64::seed_from_u64(seed ^ (g as u64) << 8);
        *x += Vector::<2>::new(rng.random_range(-step..step), rng.random_range(-step..step));
    }
    system.update_neighbours().unwrap();
}

/// The density of every particle by global index, after a sweep and after `moves` stirs and
/// sweeps; on ranks, gathered.
fn densities(system: &mut System<2>, partition: Option<&mut Partition<2>>, moves: u64) -> Vec<f64> {
    let mut group = Group::new("density", "fluid", &["fluid"], QuinticSpline, (Summation,));
    let mut partition = partition;
    for k in 0..=moves {
        if k > 0 {
            stir(system, 0.4 * SKIN, k);
        }
        if let Some(partition) = partition.as_deref_mut() {
            partition.before_stage(system, &group).unwrap();
        }
        group.run(system, 0.0, 0.0).unwrap();
    }
    if let Some(partition) = partition {
        let gathered = partition.gather(system).unwrap();
        return gathered.get("fluid").unwrap().scalar("rho").unwrap().to_vec();
    }
    let fluid = system.particles().get("fluid").unwrap();
    let mut rho = vec![0.0; N];
    for (g, r) in fluid.scalar(GLOBAL_INDEX).unwrap().iter().zip(fluid.scalar("rho").unwrap()) {
        rho[*g as usize] = *r;
    }
    rho
}

#[test]
fn a_rank_holds_its_box_and_exactly_the_others_particles_within_reach() {
    let whole = system(7);
    let x0 = whole.particles().get("fluid").unwrap().vector("x").unwrap().to_vec();
    let reach = 3.0 * H + SKIN;
    let sets = on_ranks(3, |c| {
        let mut system = system(7);
        let partition = Partition::new(Box::new(c), &mut system, SKIN).unwrap();
        (
            partition.decomposition().clone(),
            Exchange::rank(&partition),
            system.particles().get("fluid").unwrap().clone(),
        )
    });
    let mut owned_total = 0;
    for (decomposition, rank, fluid) in &sets {
        let gid = fluid.scalar(GLOBAL_INDEX).unwrap();
        let is = |tag: Tag| -> Vec<usize> {
            let mut g: Vec<usize> = (0..fluid.len())
                .filter(|&i| (fluid.tags()[i] == Tag::Remote) == (tag == Tag::Remote))
                .map(|i| gid[i] as usize)
                .collect();
            g.sort();
            g
        };
        let owned: Vec<usize> = (0..N).filter(|&j| decomposition.owner(&x0[j]) == *rank).collect();
        let halo: Vec<usize> = (0..N)
            .filter(|&j| {
                decomposition.owner(&x0[j]) != *rank && decomposition.distance_to_region(*rank, &x0[j]) <= reach
            })
            .collect();
        assert_eq!(is(Tag::Real), owned, "rank {rank}");
        assert_eq!(is(Tag::Remote), halo, "rank {rank}");
        assert!(!halo.is_empty());
        owned_total += owned.len();
    }
    assert_eq!(owned_total, N);
    let err = Partition::new(Box::new(SingleProcess), &mut system(7), -1.0).err().unwrap().to_string();
    assert!(err.contains("-1 must be a finite distance"), "{err}");
}

#[test]
fn a_sweep_over_ranks_is_the_one_rank_sweep_also_after_particles_migrate() {
    let moves = 6;
    let one = densities(&mut system(3), None, moves);
    for ranks in [1, 2, 3] {
        let results = on_ranks(ranks, |c| {
            let mut system = system(3);
            let mut partition = Partition::new(Box::new(c), &mut system, SKIN).unwrap();
            let rho = densities(&mut system, Some(&mut partition), moves);
            (rho, partition.traffic())
        });
        let rho = &results[0].0;
        assert!(results.iter().all(|r| &r.0 == rho), "the ranks gathered different densities");
        assert_eq!(rho.len(), N);
        let worst = rho.iter().zip(&one).map(|(a, b)| (a - b).abs() / b).fold(0.0, f64::max);
        assert!(worst < 1e-13, "{ranks} ranks: relative difference {worst:e}");
        assert!(one.iter().all(|&r| r > 0.0));
        let traffic = results[0].1;
        // Six stirs of 0.4 skin: the halos were made afresh at least twice, and on several
        // ranks particles changed owner.
        assert!(traffic.replans >= 3, "{traffic:?}");
        if ranks > 1 {
            assert!(results.iter().map(|r| r.1.migrated).sum::<u64>() > 0);
            assert!(traffic.values_sent > 0);
        }
    }
}
