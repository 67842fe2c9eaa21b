//! A recorded flight: times, states, controls, outputs and events, as plain data with the
//! variable tables that name its columns. Written as CSV here; the rerun recorder and the
//! Python package read the same type.

use std::io::{self, Write};

use crate::error::ModelError;
use crate::math::vector::StateVector;
use crate::model::aircraft::{Aircraft, VarInfo};
use crate::model::pose::PoseSource;
use crate::sim::simulation::{Event, Simulation};

/// Samples of one flight, row-major per kind.
#[derive(Debug, Clone, PartialEq)]
pub struct Trajectory {
    /// Aircraft identifier.
    pub aircraft: &'static str,
    /// State columns.
    pub state_info: &'static [VarInfo],
    /// Control columns.
    pub control_info: &'static [VarInfo],
    /// Output columns.
    pub output_info: &'static [VarInfo],
    /// Sample times, s.
    pub t_s: Vec<f64>,
    /// States, `len() × state_info.len()`.
    pub states: Vec<f64>,
    /// Controls applied from each sample on, `len() × control_info.len()`.
    pub controls: Vec<f64>,
    /// Outputs at each sample, `len() × output_info.len()`.
    pub outputs: Vec<f64>,
    /// Surface-position columns (`surface_<control>`), present when the simulation flies
    /// with actuators: what the aircraft saw, while `controls` holds the commands.
    pub surface_names: Vec<String>,
    /// Surface positions, `len() × surface_names.len()`.
    pub surfaces: Vec<f64>,
    /// Events of the flight.
    pub events: Vec<Event>,
    /// Where the aircraft's pose lies in a sample ([`Aircraft::pose`]), for a viewer.
    pub pose: Option<PoseSource>,
}

impl Trajectory {
    /// An empty trajectory with the columns of `aircraft`.
    pub fn new<A: Aircraft>(aircraft: &A) -> Trajectory {
        Trajectory {
            aircraft: aircraft.name(),
            state_info: aircraft.state_info(),
            control_info: aircraft.control_info(),
            output_info: aircraft.output_info(),
            t_s: Vec::new(),
            states: Vec::new(),
            controls: Vec::new(),
            outputs: Vec::new(),
            surface_names: Vec::new(),
            surfaces: Vec::new(),
            events: Vec::new(),
            pose: aircraft.pose(),
        }
    }

    /// Number of samples.
    pub fn len(&self) -> usize {
        self.t_s.len()
    }

    /// True when there are no samples.
    pub fn is_empty(&self) -> bool {
        self.t_s.is_empty()
    }

    /// Append the simulation's current sample (outputs evaluated at it) and any events
    /// not yet recorded.
    pub fn record<A: Aircraft>(&mut self, sim: &Simulation<A>) -> Result<(), ModelError> {
        let d = sim.derivatives()?;
        self.t_s.push(sim.time_s());
        self.states.extend_from_slice(sim.state().as_slice());
        self.controls.extend_from_slice(sim.controls().as_slice());
        self.outputs.extend_from_slice(d.outputs.as_slice());
        if !sim.actuators().is_empty() {
            if self.surface_names.is_empty() {
                self.surface_names = self
                    .control_info
                    .iter()
                    .map(|v| format!("surface_{}", v.name))
                    .collect();
            }
            self.surfaces.extend_from_slice(sim.surfaces().as_slice());
        }
        let seen = self.events.len();
        self.events
            .extend_from_slice(&sim.events()[seen.min(sim.events().len())..]);
        Ok(())
    }

    /// State vector of sample `k`.
    pub fn state(&self, k: usize) -> &[f64] {
        sample(&self.states, self.state_info.len(), k)
    }

    /// Control vector of sample `k`.
    pub fn control(&self, k: usize) -> &[f64] {
        sample(&self.controls, self.control_info.len(), k)
    }

    /// Output vector of sample `k`.
    pub fn output(&self, k: usize) -> &[f64] {
        sample(&self.outputs, self.output_info.len(), k)
    }

    /// Surface positions of sample `k` (empty without actuators).
    pub fn surface(&self, k: usize) -> &[f64] {
        sample(&self.surfaces, self.surface_names.len(), k)
    }

    /// All column names in CSV order: `t_s`, states, controls, outputs, then the surface
    /// positions when flown with actuators.
    pub fn column_names(&self) -> Vec<&str> {
        std::iter::once("t_s")
            .chain(self.state_info.iter().map(|v| v.name))
            .chain(self.control_info.iter().map(|v| v.name))
            .chain(self.output_info.iter().map(|v| v.name))
            .chain(self.surface_names.iter().map(String::as_str))
            .collect()
    }

    /// One column by name (`t_s`, a state, control or output name).
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        if name == "t_s" {
            return Some(self.t_s.clone());
        }
        let pick = |info: &[VarInfo], data: &[f64]| {
            info.iter().position(|v| v.name == name).map(|i| {
                let n = info.len();
                (0..self.len()).map(|k| data[k * n + i]).collect()
            })
        };
        pick(self.state_info, &self.states)
            .or_else(|| pick(self.control_info, &self.controls))
            .or_else(|| pick(self.output_info, &self.outputs))
            .or_else(|| {
                let i = self.surface_names.iter().position(|n| *n == name)?;
                let n = self.surface_names.len();
                Some((0..self.len()).map(|k| self.surfaces[k * n + i]).collect())
            })
    }

    /// Write as CSV: a header of [`Trajectory::column_names`], one row per sample, values in
    /// shortest round-trip form.
    pub fn write_csv<W: Write>(&self, mut w: W) -> io::Result<()> {
        writeln!(w, "{}", self.column_names().join(","))?;
        let mut line = String::new();
        for k in 0..self.len() {
            line.clear();
            line.push_str(&self.t_s[k].to_string());
            for v in self
                .state(k)
                .iter()
                .chain(self.control(k))
                .chain(self.output(k))
                .chain(self.surface(k))
            {
                line.push(',');
                line.push_str(&v.to_string());
            }
            writeln!(w, "{line}")?;
        }
        Ok(())
    }
}

/// Row `k` of a row-major block of `n` columns.
fn sample(data: &[f64], n: usize, k: usize) -> &[f64] {
    &data[k * n..(k + 1) * n]
}
