//! Placeholder.
pub use seal_flow as flow;
