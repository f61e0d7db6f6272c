//! flexarm: the inverse dynamics of a two-link arm whose second link is
//! flexible, its tip pressing on a compliant surface (Ata & Ghazy), computed
//! as specified in docs/model.md, with a terminal workbench and a headless CLI.
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod atomic;
pub mod cli;
pub mod engine;
pub mod export;
pub mod figure;
pub mod format;
pub mod params;
pub mod presets;
pub mod report;
pub mod simulate;
pub mod study;
pub mod sweep;
pub mod tui;
