//! Benchmarks only; see benches/so3.rs.
