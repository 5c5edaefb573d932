//! The cost of the DSL: (a) continuity, pressure gradient and viscosity fused in one group
//! against the same three as three groups; (b) the fused group against a hand-written Rust
//! loop that computes the same thing over the same neighbour list, both one neighbour at a
//! time (`fused-scalar`, `Group::lanes(false)`, against `hand-written`) and four at a time
//! (`fused`, the macro's lane twins, against `hand-vectorised`, written with the same lane
//! types and kernel lanes as the twins: the DSL's overhead, not the SIMD library's).
//!
//! `cargo bench --bench fusion`; the case is a jittered periodic lattice with a Taylor-Green
//! velocity field, quintic spline with h = Δx (about 28 neighbours), as PySPH's example.

use std::f64::consts::PI;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use equations::basic::{ContinuityEquation, MorrisViscosity, PressureGradient};
use rayon::prelude::*;
use sph_runtime::dsl::{Group, Stage, System};
use sph_runtime::kernel::QuinticSpline;
use sph_runtime::lanes::{LANES, LaneVector, Lanes};
use sph_runtime::nnps::Domain;
use sph_runtime::particles::{ScalarKind, VectorKind};
use sph_runtime::prelude::*;

const NU: f64 = 0.01;

fn taylor_green(nx: usize) -> System<2> {
    let dx = 1.0 / nx as f64;
    let n = nx * nx;
    let mut x = Vec::with_capacity(n);
    let mut v = Vec::with_capacity(n);
    for j in 0..nx {
        for i in 0..nx {
            let shift = 0.05 * dx * (((i * 31 + j * 17) % 13) as f64 / 13.0 - 0.5);
            let p = Vector::<2>::new((i as f64 + 0.5) * dx + shift, (j as f64 + 0.5) * dx - shift);
            v.push(Vector::<2>::new(
                -(2.0 * PI * p.x).cos() * (2.0 * PI * p.y).sin(),
                (2.0 * PI * p.x).sin() * (2.0 * PI * p.y).cos(),
            ));
            x.push(p);
        }
    }
    let rho: Vec<f64> = x.iter().map(|p| 1.0 + 0.01 * (2.0 * PI * p.x).cos()).collect();
    let mut set = ParticleSet::new("fluid", n);
    set.set_vector("x", x).unwrap();
    set.set_vector("v", v).unwrap();
    set.set_scalar("h", vec![dx; n]).unwrap();
    set.set_scalar("m", vec![dx * dx; n]).unwrap();
    set.set_scalar("p", rho.iter().map(|r| 100.0 * (r - 1.0)).collect()).unwrap();
    set.set_scalar("rho", rho).unwrap();
    set.add_property("arho", PropertyKind::Scalar).unwrap();
    set.add_property("acc", PropertyKind::Vector).unwrap();
    let mut particles = Particles::new();
    particles.add(set).unwrap();
    let domain = Domain::periodic(Vector::zeros(), Vector::repeat(1.0)).unwrap();
    let mut system = System::new(particles, domain, 3.0).unwrap();
    system.ensure_neighbours(0, &[0]).unwrap();
    system
}

fn fused(lanes: bool) -> Box<dyn Stage<2>> {
    Group::new(
        "rates",
        "fluid",
        &["fluid"],
        QuinticSpline,
        (ContinuityEquation, PressureGradient, MorrisViscosity { nu: NU }),
    )
    .lanes(lanes)
    .boxed()
}

fn separate() -> Vec<Box<dyn Stage<2>>> {
    vec![
        Group::new("continuity", "fluid", &["fluid"], QuinticSpline, (ContinuityEquation,)).boxed(),
        Group::new("pressure", "fluid", &["fluid"], QuinticSpline, (PressureGradient,)).boxed(),
        Group::new("viscosity", "fluid", &["fluid"], QuinticSpline, (MorrisViscosity { nu: NU },)).boxed(),
    ]
}

/// The columns the three equations read at a destination and its sources.
struct Columns<'a> {
    x: &'a [Vector<2>],
    v: &'a [Vector<2>],
    h: &'a [f64],
    m: &'a [f64],
    rho: &'a [f64],
    p: &'a [f64],
}

/// One parallel loop over destinations that writes `rates(columns, domain, i, neighbours)`
/// (`arho`, `acc`) of each, once: the frame both hand-written loops share.
fn by_hand(system: &mut System<2>, rates: impl Fn(&Columns, &Domain<2>, usize, &[u32]) -> (f64, Vector<2>) + Sync) {
    let (particles, lists, domain) = system.split();
    let list = lists.get(0, 0).expect("built in taylor_green");
    let set = &mut particles.sets_mut()[0];
    // Output columns as addresses, so the loop below can write its own entries in parallel.
    let arho_out = set.column_ptr::<ScalarKind>("arho").unwrap() as usize;
    let acc_out = set.column_ptr::<VectorKind>("acc").unwrap() as usize;
    let columns = Columns {
        x: set.vector("x").unwrap(),
        v: set.vector("v").unwrap(),
        h: set.scalar("h").unwrap(),
        m: set.scalar("m").unwrap(),
        rho: set.scalar("rho").unwrap(),
        p: set.scalar("p").unwrap(),
    };
    (0..columns.x.len()).into_par_iter().with_min_len(64).for_each(|i| {
        let (arho, acc) = rates(&columns, domain, i, list.neighbours(i));
        // SAFETY: entry i is written by this iteration only; the columns outlive the loop.
        unsafe {
            *(arho_out as *mut f64).add(i) = arho;
            *(acc_out as *mut Vector<2>).add(i) = acc;
        }
    });
}

/// Adds the three equations' terms of the pair (i, j) to `arho` and `acc`, one neighbour at a
/// time; `pi_rho2` is p_i/ρ_i².
fn add_pair(c: &Columns, domain: &Domain<2>, i: usize, j: usize, pi_rho2: f64, arho: &mut f64, acc: &mut Vector<2>) {
    let xij = domain.min_image(c.x[i] - c.x[j]);
    let r2 = xij.norm_squared();
    let r = r2.sqrt();
    let hij = 0.5 * (c.h[i] + c.h[j]);
    let dwij = <QuinticSpline as Kernel<2>>::gradient(&QuinticSpline, &xij, r, hij);
    let vij = c.v[i] - c.v[j];
    *arho += c.m[j] * vij.dot(&dwij);
    *acc -= dwij * (c.m[j] * (pi_rho2 + c.p[j] / (c.rho[j] * c.rho[j])));
    let eta2 = 0.01 * hij * hij;
    *acc += vij * (c.m[j] * 4.0 * NU / (c.rho[i] + c.rho[j]) * xij.dot(&dwij) / (r2 + eta2));
}

/// The same three equations written by hand: one parallel loop over destinations, locals as
/// accumulators, each output written once.
fn hand_written(system: &mut System<2>) {
    by_hand(system, |c, domain, i, neighbours| {
        let (mut arho, mut acc) = (0.0, Vector::<2>::zeros());
        let pi_rho2 = c.p[i] / (c.rho[i] * c.rho[i]);
        for &j in neighbours {
            add_pair(c, domain, i, j as usize, pi_rho2, &mut arho, &mut acc);
        }
        (arho, acc)
    });
}

/// [`hand_written`] four neighbours at a time: the sources' columns gathered into lanes, the
/// pair quantities and the three terms lane-wise, the sums kept in lanes and added to the
/// scalar sums of the last `len % 4` neighbours at the end, as a hand-vectorising engineer
/// would write it with the runtime's lane types.
fn hand_vectorised(system: &mut System<2>) {
    by_hand(system, |c, domain, i, neighbours| {
        let (mut arho, mut acc) = (0.0, Vector::<2>::zeros());
        let (mut arho_lanes, mut acc_lanes) = (Lanes::splat(0.0), LaneVector::<2>::zeros());
        let pi_rho2 = c.p[i] / (c.rho[i] * c.rho[i]);
        let (xi, vi) = (LaneVector::<2>::splat(c.x[i]), LaneVector::<2>::splat(c.v[i]));
        let (chunks, rest) = neighbours.as_chunks::<LANES>();
        for chunk in chunks {
            let mut j = [0; LANES];
            for (j, &n) in j.iter_mut().zip(chunk) {
                *j = n as usize;
            }
            let scalar = |column: &[f64]| Lanes::build(|k| column[j[k]]);
            let vector = |column: &[Vector<2>]| LaneVector::<2>::build(|a, _| Lanes::build(|k| column[j[k]][a]));
            let xij = domain.min_image_lanes(xi - vector(c.x));
            let r2 = xij.norm_squared();
            let r = r2.sqrt();
            let hij = (Lanes::splat(c.h[i]) + scalar(c.h)) * 0.5;
            let dwij = <QuinticSpline as Kernel<2>>::gradient_lanes(&QuinticSpline, &xij, r, hij, hij.recip());
            let vij = vi - vector(c.v);
            let (mj, rhoj, pj) = (scalar(c.m), scalar(c.rho), scalar(c.p));
            arho_lanes += mj * vij.dot(&dwij);
            acc_lanes -= dwij * (mj * (pj / (rhoj * rhoj) + pi_rho2));
            let eta2 = hij * hij * 0.01;
            acc_lanes += vij * (mj * 4.0 * NU / (rhoj + c.rho[i]) * xij.dot(&dwij) / (r2 + eta2));
        }
        for &j in rest {
            add_pair(c, domain, i, j as usize, pi_rho2, &mut arho, &mut acc);
        }
        (arho + arho_lanes.sum(), acc + acc_lanes.sum())
    });
}

/// One way of computing the rates.
type Loop = fn(&mut System<2>);

/// The rates `arho` and `acc` after `run`.
fn rates(system: &mut System<2>, run: impl FnOnce(&mut System<2>)) -> (Vec<f64>, Vec<Vector<2>>) {
    run(system);
    let set = &system.particles().sets()[0];
    (set.scalar("arho").unwrap().to_vec(), set.vector("acc").unwrap().to_vec())
}

/// Checks that the four loops compute the same rates (to round-off: the lanes sum in another
/// order), so that the timings compare the same work.
fn check_same_rates(system: &mut System<2>) {
    let want = rates(system, |s| fused(false).run(s, 0.0, 0.0).unwrap());
    let runs: [(&str, Loop); 3] = [
        ("fused", |s| fused(true).run(s, 0.0, 0.0).unwrap()),
        ("hand-written", hand_written),
        ("hand-vectorised", hand_vectorised),
    ];
    let scale = want.1.iter().map(|a| a.norm()).fold(0.0, f64::max);
    for (name, run) in runs {
        let got = rates(system, run);
        let arho = got.0.iter().zip(&want.0).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        let acc = got.1.iter().zip(&want.1).map(|(a, b)| (a - b).norm()).fold(0.0, f64::max);
        assert!(arho < 1e-9 && acc < 1e-12 * scale, "{name}: arho off by {arho:e}, acc by {acc:e}");
    }
}

fn benches(c: &mut Criterion) {
    let threads = [1, 2];
    let mut group = c.benchmark_group("rates");
    group.sample_size(20);
    for nx in [100, 300] {
        let mut system = taylor_green(nx);
        check_same_rates(&mut system);
        for &n in &threads {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(n).build().unwrap();
            let label = format!("nx{nx}/threads{n}");
            let mut stage = fused(true);
            group.bench_function(BenchmarkId::new("fused", &label), |b| {
                b.iter(|| pool.install(|| stage.run(&mut system, 0.0, 0.0).unwrap()))
            });
            group.bench_function(BenchmarkId::new("hand-vectorised", &label), |b| {
                b.iter(|| pool.install(|| hand_vectorised(&mut system)))
            });
            let mut stage = fused(false);
            group.bench_function(BenchmarkId::new("fused-scalar", &label), |b| {
                b.iter(|| pool.install(|| stage.run(&mut system, 0.0, 0.0).unwrap()))
            });
            let mut stages = separate();
            group.bench_function(BenchmarkId::new("three-groups", &label), |b| {
                b.iter(|| {
                    pool.install(|| {
                        for s in &mut stages {
                            s.run(&mut system, 0.0, 0.0).unwrap()
                        }
                    })
                })
            });
            group.bench_function(BenchmarkId::new("hand-written", &label), |b| {
                b.iter(|| pool.install(|| hand_written(&mut system)))
            });
        }
    }
    group.finish();
}

criterion_group!(fusion, benches);
criterion_main!(fusion);
