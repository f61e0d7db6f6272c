//! The physics of docs/model.md, as a pure function of [`Params`]: no I/O,
//! no globals, no allocation inside the per-sample loops (buffers are sized
//! once per solve and can be reused through [`Workspace`]).
//!
//! The solve ([`solve`]) runs as stages in the model's order: the flexible
//! model chosen once ([`series::FlexModel`]), the motion (§3), the rigid
//! pass (tip §4, contact §5, rigid torques §6), the flexible pass by the
//! model (§7–§8, §13, §14; [`passes`]) with the deflection's peak (§10), and
//! the summary (§9). [`Series`] and [`Solution`] are what it returns;
//! [`window`] holds the exact inverse's window rule.
//!
//! [`Params`]: crate::params::Params

pub mod arm_modes;
pub(crate) mod basis;
pub(crate) mod beam;
mod beam_bounds;
pub(crate) mod contact;
pub(crate) mod deflection;
pub mod eigen;
pub mod error;
pub mod exact_inverse;
pub(crate) mod flexible;
pub(crate) mod forward;
pub(crate) mod fused;
pub(crate) mod generalised_alpha;
pub(crate) mod kinematics;
pub(crate) mod moment_rates;
pub(crate) mod oscillator;
pub mod outputs;
pub(crate) mod passes;
pub(crate) mod quadrature;
pub(crate) mod rigid;
pub(crate) mod root_model;
pub(crate) mod root_pass;
pub(crate) mod root_shapes;
pub(crate) mod sample;
pub mod series;
pub mod solve;
#[cfg(test)]
mod solve_tests;
pub mod stop;
pub mod summary;
pub(crate) mod trajectory;
pub(crate) mod trig;
pub mod window;

pub use error::SolveError;
pub use outputs::{Output, OUTPUTS};
pub use series::{Series, Solution};
#[cfg(test)]
pub(crate) use solve::solved;
pub use solve::{solve, solve_with, summarise_only, Workspace};
pub use stop::Stop;
pub use summary::{
    beyond_motion, separations, separations_over, time_span, ExactWindow, FewerModes, ModeCheck,
    Peak, Summary, Verdict, WindowChoice, CONVERGENCE_FLOOR, CONVERGENCE_SHARE, VALIDITY_LIMIT,
};
pub use window::{exact_window, Window};
