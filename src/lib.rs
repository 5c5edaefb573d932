//! The `sph` program as a library: what a case is, the benchmark cases, the run driver, the
//! analysis commands and the studies, so that end-to-end tests and a user's own crate drive
//! exactly what the command line does.

pub mod case;
pub mod cases;
pub mod cli;
pub mod driver;
pub mod ftle;
pub mod plot;
pub mod ranks;
pub mod run;
pub mod snapshots;
pub mod spectrum;
pub mod study;

/// The guides, whose code runs as doctests.
pub mod guide {
    /// Writing equations and a model of one's own, and running it on a case
    /// (`docs/writing-equations.md`).
    #[doc = include_str!("../docs/writing-equations.md")]
    pub mod writing_equations {}

    /// Writing a case of one's own (`docs/cases.md`).
    #[doc = include_str!("../docs/cases.md")]
    pub mod cases {}
}
