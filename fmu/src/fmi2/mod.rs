//! The FMI 2.0 standard's own pieces, used by every layer above and knowing no model: the C
//! types ([`ffi`]), the allowed states of each function ([`state_machine`]) and the
//! importer's logger with the declared log categories ([`logger`]).

pub mod ffi;
pub mod logger;
pub mod state_machine;
