//! The rotating environment (rotor-inflow.md): Q rigid blades of K segments each, blade-element
//! kinematics, section loads from the section model, an inflow model driven by the blade loads,
//! and the blade/hub integrals.
//!
//! State is a plain value ([`RotorState`]): time and a flat vector `x` laid out by
//! [`StateLayout`] — `x[0]` the azimuth ψ of blade 1 (∫Ω dt), then the inflow states (m/s).
//! [`Rotor::advance`] takes the state in and gives it out, sub-stepping so that no internal step
//! exceeds `max_azimuth_step` of azimuth: one evaluation of the blade sections per internal step
//! (second-order Adams–Bashforth on the inflow states, the stall filters advanced exactly with a
//! mid-step forcing), see [`Rotor::advance`].
//!
//! The files, bottom layer first (each imports only files above it in this list):
//! [`blade`] (the blade definition file), [`geometry`], [`kinematics`], [`loads`], [`fast_math`], [`inflow`] (the inflow models
//! themselves); `params` (parameters, state layout, structural inputs); `state` (state of
//! record, evaluation results, outputs); `model` (the [`Rotor`] value and its precomputed
//! tables); `lanes` (the section kernel's columns); `lane_math` (exp and sin/cos for vectorised
//! loops); `stall_batch` (the filter transitions of a step as one vectorised batch);
//! `stall_sets` (per-station stall sets); `stall_passes` (the stall advance's other column passes: the transition requests, the vortex
//! convection's rates and update); `workspace` (scratch and the evaluation cache); `forcing`
//! (induced velocity, inflow forcing, the inflow part of the right-hand side); `stall_layer` (the stall layer at one section as lanes of the
//! kernel, the filters over a step, the vortex convection); `kernel` (all sections at one
//! instant, a structure of arrays compiled per instruction set); `initial` (the initial state);
//! `unsteady_terms` (the attached-flow unsteady terms per lane); `swept` (the kernel's
//! swept-section passes); `stepping` (the integrator, the outputs, the right-hand side per instruction set). The
//! section model (`crate::section`) knows nothing of the rotor.

pub mod blade;
pub mod fast_math;
mod forcing;
pub mod geometry;
pub mod inflow;
mod initial;
mod kernel;
pub mod kinematics;
mod lane_math;
mod lanes;
pub mod loads;
mod model;
mod params;
mod stall_batch;
mod stall_layer;
mod stall_passes;
mod stall_sets;
mod stall_step;
mod state;
mod stepping;
mod swept;
mod unsteady_terms;
mod workspace;

pub use blade::{BladeDefinition, BladeStation, SegmentSpacing};
pub use geometry::{GeometryParams, Segments};
pub use kernel::kernel_instruction_set;
pub use kinematics::{Motion, NasaLangleyTest, RotorInputs, SectionKinematics};
pub use loads::{RotorTotals, SectionLoad};
pub use model::{Rotor, MAX_PRECONE};
pub use params::{ElasticInputs, FlapParams, RadialCoupling, RotorParams, StateLayout};
pub use state::{
    all_finite, History, RotorOutputs, RotorState, SectionOutputs, SectionResult, StepError,
};
pub use unsteady_terms::low_speed_blend;
pub use workspace::{InflowScratch, Workspace};

#[cfg(test)]
mod tests;
