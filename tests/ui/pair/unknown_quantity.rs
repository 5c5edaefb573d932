use sph_runtime::prelude::*;

struct Continuity;

#[equation]
impl Continuity {
    fn interact(&self, d_arho: &mut f64, s_m: f64, vij: Vector<D>, dw_ij: Vector<D>) {
        *d_arho += s_m * vij.dot(&dw_ij);
    }
}

fn main() {}
