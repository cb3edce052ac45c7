//! Shared fixtures of the dqk criterion benchmarks.
