//! The coupled wagon–track simulation of 001: a case, the coupled model and its time
//! step, one passage with its statistics and recorded histories, and its HDF5 output.

pub mod case;
pub mod coupled;
pub mod implicit_contact;
pub mod output;
pub mod recorder;
pub mod run;
pub mod static_contact;

pub use case::Case;
pub use run::{RunResult, run_case};
