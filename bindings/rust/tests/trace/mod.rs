//! The golden-trace replayer of the binding's tests (tools/trace/TRACE_FORMAT.md).
pub mod hashes;
pub mod reader;
pub mod replay;
pub mod xxh64;
