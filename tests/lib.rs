//! End-to-end tests of seal-flutter live in `tests/*.rs`; this library is empty.
