//! Random particles in 1, 2 and 3 dimensions against the O(N²) reference: periodic on some or
//! all axes, non-cubic boxes that are no multiple of the cell, variable h, small boxes, and two
//! particle sets.

use super::*;

/// One random case: sets filling the box, checked after `rebuild_in_place` and after
/// `rebuild`, all pairs of sets and the point query. Returns the cell counts.
fn check_case<const D: usize>(
    lo: [f64; D],
    hi: [f64; D],
    periodic: [bool; D],
    radius_scale: f64,
    sets: &[(&str, usize, (f64, f64))],
    seed: u64,
) -> [usize; D] {
    let mut rng = rng(seed);
    let dom = domain(lo, hi, periodic);
    let made = sets.iter().map(|&(name, n, h)| random_set(name, n, lo, hi, h, &mut rng)).collect();
    let mut p = particles(made);
    let mut search = NeighbourSearch::new(dom, radius_scale).unwrap();

    search.rebuild_in_place(&p).unwrap();
    check_all_pairs(&search, &p);
    let before = p.clone();
    search.rebuild(&mut p).unwrap();
    assert_ne!(p, before, "rebuild reorders");
    check_all_pairs(&search, &p);

    let points = random_points(40, lo, hi, 0.3, &mut rng);
    let h_max = sets.iter().map(|s| s.2.1).fold(0.0, f64::max);
    let hs: Vec<f64> = (0..points.len()).map(|k| [0.0, 0.5 * h_max, h_max, 2.5 * h_max][k % 4]).collect();
    for src in 0..p.sets().len() {
        check_points(&search, &p, src, &points, &hs);
    }
    search.cell_counts().unwrap()
}

#[test]
fn two_d_periodic_everywhere_non_cubic_variable_h() {
    let cells = check_case([0.0, -0.2], [1.3, 0.5], [true; 2], 2.0, &[("fluid", 1500, (0.012, 0.031))], 1);
    // 1.3 / 0.062 = 20.97 and 0.7 / 0.062 = 11.29: boxes that are no multiple of the cell.
    assert_eq!(cells, [20, 11]);
}

#[test]
fn two_d_periodic_in_x_only() {
    check_case([-0.5, 0.0], [0.5, 0.6], [true, false], 2.0, &[("fluid", 1500, (0.015, 0.03))], 2);
}

#[test]
fn two_d_periodic_in_y_only_quintic_radius() {
    check_case([0.0, 0.0], [0.9, 1.1], [false, true], 3.0, &[("fluid", 1200, (0.01, 0.02))], 3);
}

#[test]
fn three_d_periodic_everywhere_non_cubic_variable_h() {
    let cells = check_case([0.0, 0.0, -0.3], [1.0, 0.7, 0.25], [true; 3], 2.0, &[("fluid", 2500, (0.03, 0.05))], 4);
    // Cells half the support (0.1) wide in 3D: 1 / 0.05 and 0.55 / 0.05 lose one to the margin.
    assert_eq!(cells, [19, 13, 10]);
}

#[test]
fn three_d_periodic_in_one_axis() {
    check_case([0.0, 0.0, 0.0], [0.6, 0.5, 0.8], [false, false, true], 2.0, &[("fluid", 2500, (0.03, 0.05))], 5);
}

#[test]
fn one_d_periodic() {
    check_case([0.0], [1.0], [true], 2.0, &[("fluid", 300, (0.003, 0.01))], 6);
}

#[test]
fn boxes_of_two_to_three_support_radii() {
    // Support 0.2: 2.25 and 2.9 supports, so 2 cells per axis.
    let cells = check_case([0.0, 0.0], [0.45, 0.58], [true; 2], 2.0, &[("fluid", 600, (0.04, 0.1))], 7);
    assert_eq!(cells, [2, 2]);
    // Exactly two supports: one cell.
    let cells = check_case([0.0, 0.0], [0.4, 0.5], [true; 2], 2.0, &[("fluid", 500, (0.05, 0.1))], 8);
    assert_eq!(cells, [1, 2]);
    let cells =
        check_case([0.0, 0.0, 0.0], [0.45, 0.55, 0.9], [true, true, false], 2.0, &[("fluid", 800, (0.05, 0.1))], 9);
    // In 3D cells are half the support wide, so these axes hold 4 and 5 (the stencil of 5
    // cells visits a periodic axis of 4 whole, once).
    assert_eq!(cells, [4, 5, 8]);
}

#[test]
fn two_sets_fill_the_same_box() {
    check_case(
        [0.0, 0.0, 0.0],
        [0.5, 0.6, 0.7],
        [true; 3],
        2.0,
        &[("fluid", 1500, (0.04, 0.05)), ("tracer", 400, (0.02, 0.07))],
        10,
    );
}

#[test]
fn fluid_above_a_wall() {
    // Periodic in x, a wall strip below the fluid on the non-periodic y axis: the usual channel.
    let mut rng = rng(11);
    let (lo, hi) = ([0.0, -0.12], [1.0, 1.0]);
    let dom = domain(lo, hi, [true, false]);
    let fluid = random_set("fluid", 1500, [0.0, 0.0], [1.0, 1.0], (0.02, 0.03), &mut rng);
    let wall = random_set("wall", 600, [0.0, -0.12], [1.0, 0.0], (0.03, 0.03), &mut rng);
    let mut p = particles(vec![fluid, wall]);
    let mut search = NeighbourSearch::new(dom, 2.0).unwrap();
    search.rebuild(&mut p).unwrap();
    check_all_pairs(&search, &p);
    let list = search.neighbour_list(&p, 0, 1);
    assert!(list.pairs() > 0, "the fluid near the wall sees it");
    let points = random_points(30, lo, hi, 0.2, &mut rng);
    check_points(&search, &p, 1, &points, &vec![0.05; 30]);
}

#[test]
fn lists_with_a_skin_reach_the_skin_farther() {
    let mut rng = rng(21);
    // 2D periodic with variable h, and 3D periodic in two axes (where stencil cells are skipped).
    let dom = domain([0.0, 0.0], [1.0, 0.8], [true; 2]);
    let mut p = particles(vec![random_set("fluid", 1500, [0.0, 0.0], [1.0, 0.8], (0.01, 0.03), &mut rng)]);
    let mut search = NeighbourSearch::new(dom, 3.0).unwrap();
    assert!(search.set_skin(-0.1).is_err() && search.set_skin(f64::NAN).is_err());
    search.set_skin(0.02).unwrap();
    search.rebuild(&mut p).unwrap();
    assert!(search.cell_sides().unwrap().min() >= 0.09 + 0.02);
    check_all_pairs(&search, &p);

    let dom = domain([0.0, 0.0, 0.0], [1.0, 0.7, 0.6], [true, true, false]);
    let mut p = particles(vec![random_set("fluid", 2500, [0.0; 3], [1.0, 0.7, 0.6], (0.03, 0.05), &mut rng)]);
    let mut search = NeighbourSearch::new(dom, 2.0).unwrap();
    search.set_skin(0.015).unwrap();
    search.rebuild(&mut p).unwrap();
    check_all_pairs(&search, &p);
}

#[test]
fn a_list_with_a_skin_keeps_every_pair_after_moves_under_half_the_skin() {
    let mut rng = rng(22);
    let (lo, hi) = ([0.0, 0.0, 0.0], [1.0, 1.0, 1.0]);
    let dom = domain(lo, hi, [true; 3]);
    let mut p = particles(vec![random_set("fluid", 3000, lo, hi, (0.04, 0.04), &mut rng)]);
    let mut search = NeighbourSearch::new(dom.clone(), 2.0).unwrap();
    let skin = 0.02;
    search.set_skin(skin).unwrap();
    search.rebuild(&mut p).unwrap();
    let list = search.neighbour_list(&p, 0, 0);
    // Every particle moves by just under half the skin, in a random direction, across the
    // periodic boundaries too.
    for x in p.sets_mut()[0].vector_mut("x").unwrap() {
        let step = Vector::<3>::from_fn(|_, _| rng.random_range(-1.0..1.0));
        *x = dom.wrap(*x + step * (0.4999 * skin / step.norm()));
    }
    let now = brute_force(&dom, 2.0, &p.sets()[0], &p.sets()[0]);
    let mut pairs = 0;
    for (i, want) in now.iter().enumerate() {
        let row = list.neighbours(i);
        assert!(want.iter().all(|j| row.contains(j)), "particle {i} lost a neighbour");
        pairs += want.len();
    }
    // The skin holds pairs beyond the support too.
    assert!(list.pairs() > pairs);
}

/// Narrows a list with a skin after every particle moved by just under half the skin: the
/// rows hold exactly the brute-force pairs, in the wide list's order.
fn check_narrowing<const D: usize>(hi: [f64; D], n: usize, h: (f64, f64), seed: u64) {
    let mut rng = rng(seed);
    let dom = domain([0.0; D], hi, [true; D]);
    let mut p = particles(vec![random_set("fluid", n, [0.0; D], hi, h, &mut rng)]);
    let mut search = NeighbourSearch::new(dom.clone(), 2.0).unwrap();
    let skin = 0.5 * h.0;
    search.set_skin(skin).unwrap();
    search.rebuild(&mut p).unwrap();
    let wide = search.neighbour_list(&p, 0, 0);
    for x in p.sets_mut()[0].vector_mut("x").unwrap() {
        let step = Vector::<D>::from_fn(|_, _| rng.random_range(-1.0..1.0));
        *x = dom.wrap(*x + step * (0.4999 * skin / step.norm()));
    }
    let mut narrow = NeighbourList::new();
    search.narrow_list_into(&p, 0, 0, &wide, &mut narrow).unwrap();
    let want = brute_force(&dom, 2.0, &p.sets()[0], &p.sets()[0]);
    let mut lengths = std::collections::BTreeSet::new();
    for (i, want) in want.iter().enumerate() {
        let row = narrow.neighbours(i);
        let kept: Vec<u32> = wide.neighbours(i).iter().copied().filter(|j| want.contains(j)).collect();
        assert_eq!(row, &kept[..], "particle {i}: the pairs within the support, in the wide list's order");
        lengths.insert(wide.neighbours(i).len() % 4);
    }
    // Wide rows of every remainder of four: the lanes' last chunk is scalar.
    assert_eq!(lengths.len(), 4);
}

#[test]
fn narrowing_keeps_exactly_the_pairs_within_the_support() {
    // One h (a destination's support bounds every pair's) and variable h (the source's may be
    // larger), in 2D and 3D.
    check_narrowing([1.0, 0.8], 3000, (0.03, 0.03), 31);
    check_narrowing([1.0, 0.8], 3000, (0.02, 0.035), 32);
    check_narrowing([1.0, 0.9, 0.8], 4000, (0.06, 0.06), 33);
    check_narrowing([1.0, 0.9, 0.8], 4000, (0.045, 0.07), 34);
}

#[test]
fn a_sparse_three_d_box_keeps_cells_a_support_wide() {
    // 40 particles in a box of 2³ with support 0.2: cells half the support wide would be 20³,
    // 200 a particle; the grid keeps cells a support wide (9 per axis), and finds every pair.
    let cells = check_case([0.0; 3], [2.0; 3], [true; 3], 2.0, &[("fluid", 40, (0.05, 0.1))], 11);
    assert_eq!(cells, [9, 9, 9]);
}
