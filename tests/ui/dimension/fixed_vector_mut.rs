use sph_runtime::prelude::*;

struct Gravity {
    g: f64,
}

#[equation]
impl Gravity {
    fn post_loop(&self, d_acc: &mut Vector<2>) {
        d_acc[1] -= self.g;
    }
}

fn main() {}
