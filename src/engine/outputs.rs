//! The one table of output series (docs/model.md §10): each entry's key,
//! unit, description and how it is read from a [`Solution`]. The CSV header
//! and rows, the JSON summary's peak keys, the workbench's readout and charts
//! and the help all read from it.

use super::{Peak, Series, Solution, Summary};

/// The time charts of the workbench (and of exported figures): which series
/// are drawn together on one pair of axes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Plot {
    /// Contact force F_n, N.
    Force,
    /// Hub torque τ1, rigid and flexible, N·m.
    Tau1,
    /// Hub torque τ2, rigid and flexible, N·m.
    Tau2,
    /// Deflection w_max and w_mid, m.
    Deflection,
}

impl Plot {
    /// Every chart, in the workbench's order (and a figure's default order).
    pub const ALL: [Plot; 4] = [Plot::Force, Plot::Tau1, Plot::Tau2, Plot::Deflection];

    /// Its name on the command line (`flexarm plot --series force,tau1,tau2,w`).
    pub fn name(self) -> &'static str {
        match self {
            Plot::Force => "force",
            Plot::Tau1 => "tau1",
            Plot::Tau2 => "tau2",
            Plot::Deflection => "w",
        }
    }

    /// The chart named `name` (see [`Plot::name`]).
    pub fn from_name(name: &str) -> Option<Plot> {
        Plot::ALL.into_iter().find(|p| p.name() == name)
    }

    /// The chart's title.
    pub fn title(self) -> &'static str {
        match self {
            Plot::Force => "Contact force F_n",
            Plot::Tau1 => "Hub torque τ1",
            Plot::Tau2 => "Hub torque τ2",
            Plot::Deflection => "Deflection W",
        }
    }

    /// The series drawn in it, in drawing order (the first is the main one).
    pub fn series(self) -> impl Iterator<Item = &'static Output> {
        let keys: &[&str] = match self {
            Plot::Force => &["force_n"],
            Plot::Tau1 => &["tau1_rigid", "tau1_flex"],
            Plot::Tau2 => &["tau2_rigid", "tau2_flex"],
            Plot::Deflection => &["w_max", "w_mid"],
        };
        keys.iter().filter_map(|k| output(k))
    }

    /// The one series a figure that compares several cases draws of this
    /// chart (the flexible torques, the force, w_max).
    pub fn compared(self) -> Option<&'static Output> {
        output(match self {
            Plot::Force => "force_n",
            Plot::Tau1 => "tau1_flex",
            Plot::Tau2 => "tau2_flex",
            Plot::Deflection => "w_max",
        })
    }

    /// The unit of its vertical axis (that of its series).
    pub fn unit(self) -> &'static str {
        self.series().next().map_or("", |o| o.unit)
    }
}

/// One output series.
#[derive(Debug, Clone, Copy)]
pub struct Output {
    /// Key: the CSV column name and the JSON stem (e.g. `tau2_flex`).
    pub key: &'static str,
    /// Short label for the screen (e.g. `τ2 flex`).
    pub label: &'static str,
    /// SI unit (`rad`, `N·m`, … ; `1` for a flag).
    pub unit: &'static str,
    /// What it is, in one line.
    pub description: &'static str,
    /// A column of the CSV export (the spec's list of §10, in order).
    pub csv: bool,
    /// A 0/1 flag (written as `0` or `1`), not a measurement.
    pub flag: bool,
    /// The run's peak |value| and its time, where the summary keeps one
    /// (JSON key `peak_<key>`).
    pub peak: Option<fn(&Summary) -> Peak>,
    /// Its name in a chart's legend ([`Plot`] says which chart).
    pub legend: &'static str,
    /// The value at sample `i`.
    pub read: fn(&Series, usize) -> f64,
    /// The whole series, for a measurement (None for a flag).
    pub values: Option<fn(&Series) -> &[f64]>,
}

impl Output {
    /// The value at sample `i` of `sol` (None past the end).
    pub fn at(&self, sol: &Solution, i: usize) -> Option<f64> {
        (i < sol.series.len()).then(|| (self.read)(&sol.series, i))
    }

    /// The series of a measurement as a slice, one value per sample (empty
    /// for a flag).
    pub fn slice<'a>(&self, s: &'a Series) -> &'a [f64] {
        self.values.map_or(&[], |v| v(s))
    }
}

macro_rules! output {
    ($key:ident, $label:expr, $unit:expr, $desc:expr, csv: $csv:expr, peak: $peak:expr) => {
        output!($key, $label, $unit, $desc, csv: $csv, peak: $peak, legend: "")
    };
    ($key:ident, $label:expr, $unit:expr, $desc:expr, csv: $csv:expr, peak: $peak:expr, legend: $legend:expr) => {
        Output {
            key: stringify!($key),
            label: $label,
            unit: $unit,
            description: $desc,
            csv: $csv,
            flag: false,
            peak: $peak,
            legend: $legend,
            read: |s, i| s.$key[i],
            values: Some(|s| &s.$key),
        }
    };
}

/// Every output series, the CSV columns first in the order of §10.
pub static OUTPUTS: &[Output] = &[
    output!(t, "t", "s", "time", csv: true, peak: None),
    output!(theta1, "θ1", "rad", "angle of link 1 from +x", csv: true, peak: None),
    output!(theta2, "θ2", "rad", "angle of link 2's chord (elbow to tip) from +x", csv: true, peak: None),
    output!(dtheta1, "θ1'", "rad/s", "angular velocity of joint 1", csv: true, peak: None),
    output!(dtheta2, "θ2'", "rad/s", "angular velocity of the chord", csv: true, peak: None),
    output!(ddtheta1, "θ1''", "rad/s²", "angular acceleration of joint 1", csv: true, peak: None),
    output!(ddtheta2, "θ2''", "rad/s²", "angular acceleration of the chord", csv: true, peak: None),
    output!(tip_x, "tip x", "m", "tip position, x", csv: true, peak: None),
    output!(tip_y, "tip y", "m", "tip position, y", csv: true, peak: None),
    output!(gap, "gap", "m", "gap in use (positive: tip inside the surface, in contact)", csv: true, peak: None),
    Output {
        key: "contact",
        label: "contact",
        unit: "1",
        description: "1 while in contact (gap > 0), else 0",
        csv: true,
        flag: true,
        peak: None,
        legend: "",
        read: |s, i| f64::from(u8::from(s.contact[i])),
        values: None,
    },
    output!(force_n, "F_n", "N", "normal contact force on the tip", csv: true, peak: Some(|s| s.peak_force), legend: "F_n"),
    output!(force_x, "F x", "N", "contact force on the tip, x", csv: true, peak: None),
    output!(force_y, "F y", "N", "contact force on the tip, y", csv: true, peak: None),
    output!(tau1_rigid, "τ1 rig", "N·m", "hub torque 1 of the rigid arm", csv: true, peak: Some(|s| s.peak_tau1_rigid), legend: "rigid"),
    output!(tau2_rigid, "τ2 rig", "N·m", "hub torque 2 of the rigid arm", csv: true, peak: Some(|s| s.peak_tau2_rigid), legend: "rigid"),
    output!(tau1_flex, "τ1 flex", "N·m", "hub torque 1 with the flexible correction", csv: true, peak: Some(|s| s.peak_tau1_flex), legend: "flex"),
    output!(tau2_flex, "τ2 flex", "N·m", "hub torque 2 with the flexible correction", csv: true, peak: Some(|s| s.peak_tau2_flex), legend: "flex"),
    output!(w_mid, "w_mid", "m", "deflection W at mid-span", csv: true, peak: None, legend: "w_mid"),
    output!(w_max, "w_max", "m", "signed deflection of largest magnitude along the beam", csv: true, peak: None, legend: "w_max"),
    output!(wrist_x, "wrist x", "N", "wrist force tip_mass·(p̈ + g ŷ) − F, x (the force link 2 applies to the tip body)", csv: false, peak: None),
    output!(wrist_y, "wrist y", "N", "wrist force, y", csv: false, peak: None),
];

/// The entry of `key`, if any.
pub fn output(key: &str) -> Option<&'static Output> {
    OUTPUTS.iter().find(|o| o.key == key)
}

/// The CSV columns, in order.
pub fn csv_columns() -> impl Iterator<Item = &'static Output> {
    OUTPUTS.iter().filter(|o| o.csv)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_csv_columns_are_the_specs_list_in_order() {
        let keys: Vec<&str> = csv_columns().map(|o| o.key).collect();
        assert_eq!(
            keys.join(","),
            "t,theta1,theta2,dtheta1,dtheta2,ddtheta1,ddtheta2,tip_x,tip_y,gap,contact,\
             force_n,force_x,force_y,tau1_rigid,tau2_rigid,tau1_flex,tau2_flex,w_mid,w_max"
        );
    }

    #[test]
    fn every_chart_has_a_name_its_series_and_a_compared_one_among_them() {
        for p in Plot::ALL {
            assert_eq!(Plot::from_name(p.name()), Some(p));
            let keys: Vec<&str> = p.series().map(|o| o.key).collect();
            assert!(!keys.is_empty(), "{p:?}");
            assert!(p.series().all(|o| o.unit == p.unit()), "{p:?}");
            let c = p.compared().map(|o| o.key);
            assert!(c.is_some_and(|k| keys.contains(&k)), "{p:?}: {c:?}");
        }
        assert_eq!(Plot::from_name("deflection"), None);
    }

    #[test]
    fn keys_are_unique_and_read_their_own_series() {
        for (i, o) in OUTPUTS.iter().enumerate() {
            assert!(OUTPUTS[..i].iter().all(|p| p.key != o.key), "{}", o.key);
            assert!(!o.unit.is_empty() && !o.description.is_empty());
        }
        let sol = super::super::solved(&crate::params::Params::default());
        let s = &sol.series;
        let i = 700;
        assert_eq!(
            output("tau2_flex").and_then(|o| o.at(&sol, i)),
            Some(s.tau2_flex[i])
        );
        assert_eq!(
            output("tip_y").and_then(|o| o.at(&sol, i)),
            Some(s.tip_y[i])
        );
        assert_eq!(
            output("contact").and_then(|o| o.at(&sol, i)),
            Some(f64::from(u8::from(s.contact[i])))
        );
        assert!(output("w_max").is_some_and(|o| o.at(&sol, s.len()).is_none()));
    }
}
