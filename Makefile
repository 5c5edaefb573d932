# The two commands of the README: `make demo` runs the main job, `make test` the tests.
# Both first make sure the system libraries are there (HDF5 through pkg-config).

SYSTEM_PACKAGES := libhdf5-dev pkg-config
# Only for the `mpi` feature (runs over several processes): Open MPI, and libclang for the
# bindings the `mpi` crate generates.
MPI_PACKAGES := libopenmpi-dev openmpi-bin libclang-dev

.PHONY: setup setup-mpi demo test mpi test-mpi

setup:
	@bash scripts/setup.sh $(SYSTEM_PACKAGES)

setup-mpi:
	@bash scripts/setup.sh $(SYSTEM_PACKAGES) $(MPI_PACKAGES)

# `sph` that runs over several processes: `mpirun -n 2 target/release/sph run tgv3d --nx 32 --threads 1`.
mpi: setup-mpi
	cargo build --release --features mpi

# Runs under mpirun against one process (scripts/mpi_check.sh), in the tests' profile (not in
# CI yet: see .ci/run).
test-mpi: setup-mpi
	PROFILE=ci bash scripts/mpi_check.sh

# The 2D Taylor-Green vortex with EDAC at PySPH's settings: snapshots (HDF5 + XDMF),
# diagnostics.csv, summary.json and tgv2d.png in out/tgv2d (a second `make demo` replaces
# the first's files).
demo: setup
	cargo run --release -- run tgv2d --scheme edac --nx 50 --re 100 --tf 2 --out out/tgv2d --overwrite

# Optimised (the `ci` profile of Cargo.toml): the physics tests run real simulations at small resolution. Benchmarks are
# neither built nor run here (CI must stay under 20 minutes on a 2-core machine):
# `cargo clippy --workspace --all-targets` compiles them before every stop, `cargo bench`
# runs them. The schemes crate has no unit tests, and a test build of it would compile every
# scheme a second time.
test: setup
	cargo test --workspace --exclude schemes --profile ci --lib --bins --tests
	cargo test --workspace --profile ci --doc
