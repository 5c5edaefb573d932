use sph_runtime::prelude::*;

struct Speed;

#[equation]
impl Speed {
    fn post_loop(&self, d_v: Vector, d_speed: &mut f64) {
        *d_speed = d_v.norm();
    }
}

fn main() {}
