//! The end-to-end tests, in one test program: each program more is one more link of the whole
//! library in CI, and CI has 20 minutes on two cores. One module a subject; `common` holds what
//! they share.

mod common;

mod bodies;
mod cases;
mod compile_fail;
mod delta_les;
mod distributed;
mod forced_tgv2d;
mod ftle;
mod isph;
mod schemes;
mod spectrum;
mod tgv2d;
mod three_d;
mod turbulence;
mod unread_properties;
mod user_crate;
mod walls;
