//! Reference tables and figures of `cargo xtask tables` (placeholder).
