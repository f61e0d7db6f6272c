//! The terminal workbench. Until it exists, opening it prints the preset's
//! summary.

use crate::params::Params;
use crate::presets::Origin;

/// Open the workbench on `p`.
pub fn run(p: Params, origin: Origin) -> anyhow::Result<()> {
    let sol = crate::engine::solve(&p);
    print!("{}", crate::report::text(&p, &origin.to_string(), &sol));
    Ok(())
}
