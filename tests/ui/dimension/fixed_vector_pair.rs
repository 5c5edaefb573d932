use sph_runtime::prelude::*;

struct Continuity;

#[equation]
impl Continuity {
    fn interact(&self, d_arho: &mut f64, s_m: f64, vij: Vector<D>, dwij: Vector<2>) {
        *d_arho += s_m * vij.dot(&dwij);
    }
}

fn main() {}
