//! Python bindings of the acsim core (native module `acsim._core`; see `issues show 6`).
#![warn(missing_docs)]
