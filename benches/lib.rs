//! Criterion benchmarks of seal-flutter live in `benches/*.rs`; this library is empty.
