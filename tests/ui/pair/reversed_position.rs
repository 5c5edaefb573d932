use sph_runtime::prelude::*;

struct Spring {
    k: f64,
}

#[equation]
impl Spring {
    fn interact(&self, d_acc: &mut Vector<D>, s_m: f64, xji: Vector<D>) {
        *d_acc += xji * (self.k * s_m);
    }
}

fn main() {}
