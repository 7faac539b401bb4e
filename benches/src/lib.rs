//! Empty: this crate only holds the criterion benchmarks of `proptrade` (see `benches/`).
