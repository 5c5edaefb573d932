//! The decomposition against what it promises: every particle owned once, by the box that holds
//! it; counts balanced; the same cuts for any order of the particles; halos exactly the
//! particles within reach (against a brute-force distance over every periodic image).

use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64;

use super::*;
use crate::dsl::{Group, Stage};
use crate::equation;
use crate::kernel::QuinticSpline;
use crate::nnps::Domain;

fn random_positions<const D: usize>(n: usize, lo: [f64; D], hi: [f64; D], seed: u64) -> Vec<Vector<D>> {
    let mut rng = Pcg64::seed_from_u64(seed);
    (0..n).map(|_| Vector::<D>::from_fn(|a, _| rng.random_range(lo[a]..hi[a]))).collect()
}

fn lattice_3d(n: usize, length: f64) -> Vec<Vector<3>> {
    let dx = length / n as f64;
    let cell = |i: usize| (i as f64 + 0.5) * dx;
    (0..n * n * n).map(|k| Vector::<3>::new(cell(k % n), cell(k / n % n), cell(k / (n * n)))).collect()
}

/// The box test, independent of the tree: `lo ≤ x < hi`, `≤ hi` at a closed domain bound.
fn in_region<const D: usize>(domain: &Domain<D>, region: &Region<D>, x: &Vector<D>) -> bool {
    (0..D).all(|a| {
        let closed = !domain.is_periodic(a) && region.hi[a] == domain.hi()[a];
        region.lo[a] <= x[a] && (x[a] < region.hi[a] || (closed && x[a] == region.hi[a]))
    })
}

/// The distance from `x` to a box, the least over all images one period away on periodic axes.
fn brute_distance<const D: usize>(domain: &Domain<D>, region: &Region<D>, x: &Vector<D>) -> f64 {
    let shifts: Vec<[i32; D]> = (0..3usize.pow(D as u32))
        .map(|k| std::array::from_fn(|a| (k / 3usize.pow(a as u32) % 3) as i32 - 1))
        .filter(|s: &[i32; D]| (0..D).all(|a| s[a] == 0 || domain.is_periodic(a)))
        .collect();
    shifts
        .iter()
        .map(|s| {
            let image = Vector::<D>::from_fn(|a, _| x[a] + s[a] as f64 * domain.length()[a]);
            let nearest = Vector::<D>::from_fn(|a, _| image[a].clamp(region.lo[a], region.hi[a]));
            (image - nearest).norm()
        })
        .fold(f64::INFINITY, f64::min)
}

fn check_ownership<const D: usize>(domain: &Domain<D>, positions: &[Vector<D>], ranks: usize) -> Decomposition<D> {
    let decomposition = Decomposition::bisect(domain, positions, ranks).unwrap();
    assert_eq!(decomposition.ranks(), ranks);
    for (i, x) in positions.iter().enumerate() {
        let holding: Vec<usize> = (0..ranks).filter(|&r| in_region(domain, decomposition.region(r), x)).collect();
        assert_eq!(holding, vec![decomposition.owner(x)], "particle {i} at {x:?}");
    }
    let counts = decomposition.counts(positions);
    assert_eq!(counts.iter().sum::<usize>(), positions.len());
    assert!(counts.iter().all(|&c| c > 0), "{counts:?}");
    decomposition
}

#[test]
fn every_particle_is_owned_by_the_one_box_that_holds_it_and_counts_balance() {
    let periodic = Domain::<2>::periodic(Vector::<2>::zeros(), Vector::<2>::new(2.0, 1.0)).unwrap();
    let walled = Domain::<3>::new(Vector::<3>::zeros(), Vector::<3>::new(1.0, 3.0, 2.0), [true, false, false]).unwrap();
    let p2 = random_positions(1000, [0.0, 0.0], [2.0, 1.0], 1);
    let p3 = random_positions(2000, [0.0; 3], [1.0, 3.0, 2.0], 2);
    for ranks in [1, 2, 3, 5, 8, 13] {
        for counts in
            [check_ownership(&periodic, &p2, ranks).counts(&p2), check_ownership(&walled, &p3, ranks).counts(&p3)]
        {
            // Random positions have no ties: each level rounds the split by at most one.
            let (least, most) = (counts.iter().min().unwrap(), counts.iter().max().unwrap());
            assert!(most - least <= ranks.ilog2() as usize + 1, "{ranks} ranks: {counts:?}");
        }
    }
}

#[test]
fn a_lattice_is_cut_between_its_planes_along_the_longest_axis() {
    let length = std::f64::consts::TAU;
    let domain = Domain::<3>::periodic(Vector::<3>::zeros(), Vector::<3>::repeat(length)).unwrap();
    let positions = lattice_3d(8, length);
    let two = check_ownership(&domain, &positions, 2);
    assert_eq!(two.counts(&positions), vec![256, 256]);
    assert_eq!(two.region(0).hi[0], length / 2.0, "the first cut halves axis 0");
    // Three ranks: the ideal third (171 particles) is no gap between planes of 64 along axis
    // 0, so the cut moves to the nearest gap (192, three planes); the other 320 are halved
    // along axis 1, now the longest.
    let three = check_ownership(&domain, &positions, 3);
    assert_eq!(three.counts(&positions), vec![192, 160, 160]);
    assert_eq!(three.region(1).hi[1], length / 2.0);
    let eight = check_ownership(&domain, &positions, 8);
    assert_eq!(eight.counts(&positions), vec![64; 8], "eight octants");
}

#[test]
fn the_cuts_do_not_depend_on_the_order_of_the_particles() {
    let domain = Domain::<3>::periodic(Vector::<3>::zeros(), Vector::<3>::repeat(1.0)).unwrap();
    let mut positions = random_positions(500, [0.0; 3], [1.0; 3], 3);
    positions.extend(lattice_3d(4, 1.0));
    let cut = Decomposition::bisect(&domain, &positions, 6).unwrap();
    positions.reverse();
    positions.rotate_left(123);
    assert_eq!(Decomposition::bisect(&domain, &positions, 6).unwrap(), cut);
}

#[test]
fn halos_hold_exactly_the_particles_of_other_ranks_within_reach() {
    let domain = Domain::<2>::new(Vector::<2>::zeros(), Vector::<2>::new(1.0, 1.5), [true, false]).unwrap();
    let positions = random_positions(800, [0.0, 0.0], [1.0, 1.5], 4);
    let cube = Domain::<3>::periodic(Vector::<3>::zeros(), Vector::<3>::repeat(1.0)).unwrap();
    let positions3 = random_positions(1500, [0.0; 3], [1.0; 3], 5);
    for ranks in [2, 3, 7] {
        check_halos(&domain, &positions, ranks, 0.12);
        check_halos(&cube, &positions3, ranks, 0.2);
    }
}

fn check_halos<const D: usize>(domain: &Domain<D>, positions: &[Vector<D>], ranks: usize, reach: f64) {
    let decomposition = Decomposition::bisect(domain, positions, ranks).unwrap();
    let halos = decomposition.halos(positions, reach).unwrap();
    let owners = decomposition.owners(positions);
    for (rank, halo) in halos.iter().enumerate() {
        let region = decomposition.region(rank);
        let expected: Vec<usize> = (0..positions.len())
            .filter(|&i| owners[i] != rank && brute_distance(domain, region, &positions[i]) <= reach)
            .collect();
        assert_eq!(halo, &expected, "rank {rank} of {ranks}");
        for &i in halo {
            let d = decomposition.distance_to_region(rank, &positions[i]);
            assert!((d - brute_distance(domain, region, &positions[i])).abs() < 1e-12);
        }
    }
    // What the halos are for: every source within reach of a particle is on its rank or in
    // its rank's halo.
    for i in 0..positions.len() {
        for j in 0..positions.len() {
            let separation = domain.min_image(positions[i] - positions[j]).norm();
            if separation <= reach && owners[j] != owners[i] {
                assert!(halos[owners[i]].binary_search(&j).is_ok(), "{j} is a source of {i}");
            }
        }
    }
}

#[test]
fn the_imbalance_is_the_largest_count_over_the_mean() {
    assert_eq!(imbalance(&[10, 10, 10]), 1.0);
    assert_eq!(imbalance(&[15, 5]), 1.5);
    let domain = Domain::<2>::periodic(Vector::<2>::zeros(), Vector::<2>::repeat(1.0)).unwrap();
    let mut positions = random_positions(400, [0.0, 0.0], [1.0, 1.0], 6);
    let decomposition = Decomposition::bisect(&domain, &positions, 4).unwrap();
    assert!(!decomposition.needs_rebalance(&positions, 1.1));
    // Half the particles crowd into one corner: one box holds far more than its share.
    for x in positions.iter_mut().take(200) {
        *x *= 0.1;
    }
    assert!(decomposition.needs_rebalance(&positions, 1.1));
    let rebalanced = Decomposition::bisect(&domain, &positions, 4).unwrap();
    assert!(!rebalanced.needs_rebalance(&positions, 1.1));
}

#[test]
fn bad_requests_are_refused_with_what_is_allowed() {
    let domain = Domain::<2>::periodic(Vector::<2>::zeros(), Vector::<2>::repeat(1.0)).unwrap();
    let positions = random_positions(5, [0.0, 0.0], [1.0, 1.0], 7);
    let message = |r: crate::error::Result<Decomposition<2>>| r.unwrap_err().to_string();
    assert!(message(Decomposition::bisect(&domain, &positions, 0)).contains("must be at least 1"));
    assert!(message(Decomposition::bisect(&domain, &positions, 6)).contains("6 ranks for 5 particles"));
    let piled = vec![Vector::<2>::new(0.5, 0.5); 4];
    assert!(message(Decomposition::bisect(&domain, &piled, 2)).contains("coincide"));
    let decomposition = Decomposition::bisect(&domain, &positions, 2).unwrap();
    for reach in [-0.1, f64::NAN, f64::INFINITY] {
        let error = decomposition.halos(&positions, reach).unwrap_err().to_string();
        assert!(error.contains("must be a finite distance"), "{error}");
    }
}

struct Summation;

#[equation]
impl Summation {
    fn interact(&self, d_rho: &mut f64, s_m: f64, wij: f64) {
        *d_rho += s_m * wij;
    }
}

struct PressureAndViscosity;

#[equation]
impl PressureAndViscosity {
    fn interact(&self, d_acc: &mut Vector<D>, s_m: f64, s_p: f64, vij: Vector<D>, rhoij: f64, dwij: Vector<D>) {
        *d_acc += (vij - dwij * s_p) * (s_m / rhoij);
    }
}

struct EquationOfState;

#[equation]
impl EquationOfState {
    fn post_loop(&self, d_p: &mut f64, d_rho: f64) {
        *d_p = d_rho - 1.0;
    }
}

#[test]
fn a_halo_carries_what_the_stage_reads_at_sources() {
    let halo = |stage: Box<dyn Stage<2>>| halo_properties(stage.as_ref());
    // The lists and the kernel read x and h; the sum reads m.
    let density = Group::new("density", "fluid", &["fluid"], QuinticSpline, (Summation,));
    assert_eq!(halo(density.boxed()), ["h", "m", "x"]);
    // v for v_ij, rho for rho_ij, and what the ACCESS list reads; not the destination's rho
    // that the equation of state reads after the loop.
    let rates = Group::new("rates", "fluid", &["fluid"], QuinticSpline, (PressureAndViscosity, EquationOfState));
    assert_eq!(halo(rates.boxed()), ["h", "m", "p", "rho", "v", "x"]);
    // No pairs, no halo.
    let state = Group::new("state", "fluid", &["fluid"], QuinticSpline, (EquationOfState,));
    assert!(halo(state.boxed()).is_empty());
}
