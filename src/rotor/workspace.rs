//! Scratch space of a rotor ([`Workspace`]): the per-section results of the last evaluation,
//! the derivative buffers of the integrator, the inflow solve's scratch, the held structural
//! inputs and the evaluation cache key (a step that starts where the outputs were just read
//! reuses that evaluation).

use super::kinematics::RotorInputs;
use super::lanes::Lanes;
use super::loads::RotorTotals;
use super::model::Rotor;
use super::params::{ElasticInputs, RotorParams};
use super::stall_batch::StallBatch;
use super::state::{RotorState, SectionOutputs};
use crate::section::stall::StallEvents;

/// Scratch space for a rotor: RK4 stages and the per-section results of the last evaluation.
#[derive(Debug, Clone)]
pub struct Workspace {
    pub(super) sections: SectionOutputs,
    /// `sections` do not hold the cached evaluation's results: they went to the caller's outputs
    /// ([`Rotor::outputs`] hands them over), or the evaluation (a step's) did not write them.
    pub(super) results_stale: bool,
    /// The section kernel's columns (scratch of one evaluation).
    pub(super) lanes: Box<Lanes>,
    /// Derivative at the start of the step, and at the Heun predictor (first step) or with the
    /// old inputs (the shifted-history restart).
    pub(super) rate: Vec<f64>,
    pub(super) rate2: Vec<f64>,
    pub(super) x: Vec<f64>,
    /// The state a step is made into ([`Rotor::advance`]), and the second buffer of a
    /// communication step of several internal steps (stepped into alternately).
    pub(super) trial: Option<RotorState>,
    pub(super) pong: Option<RotorState>,
    pub(super) inflow: InflowScratch,
    /// Number of right-hand-side evaluations at which the momentum closure hit its floor.
    pub clamp_events: u64,
    /// Structural inputs per section, held (like the rotor inputs) over the next steps; empty
    /// vectors = rigid blades. Set them with [`Workspace::set_elastic`].
    pub(super) elastic: ElasticInputs,
    pub(super) elastic_generation: u64,
    /// What `sections` and `rate` were last evaluated at: a step that starts where the outputs
    /// were just read (the usual co-simulation pattern) reuses that evaluation.
    pub(super) key: EvalKey,
    /// Columns of the batched stall advance (`stall_batch`), sized for every section.
    pub(super) stall_batch: StallBatch,
}

#[derive(Debug, Clone, Default)]
pub(super) struct EvalKey {
    pub(super) valid: bool,
    /// The parameters too: they are public and tunable (ρ, a∞) between steps.
    pub(super) params: Option<RotorParams>,
    pub(super) inputs: Option<RotorInputs>,
    pub(super) x: Vec<f64>,
    pub(super) stall: Vec<f64>,
    pub(super) events: Vec<StallEvents>,
    pub(super) vortex: Vec<f64>,
    pub(super) lev: Vec<f64>,
    pub(super) elastic_generation: u64,
    pub(super) clamped: bool,
    pub(super) totals: RotorTotals,
    /// Keep no copy of the stall-layer arrays (`Workspace::keep_only_vouched_evaluations`);
    /// `arrays` says whether the stored key has them.
    pub(super) light: bool,
    pub(super) arrays: bool,
}

/// Bitwise equality of two event arrays, field by field without a branch per field (the derived
/// `==` short-circuits on each of the 13 fields of every section: 3.6 k of the 6.3 k instructions
/// of a cache hit). The destructuring names every field, so a field added to [`StallEvents`]
/// fails to compile here instead of being left out of the cache key. The f64 fields compare bit
/// for bit, as the state vectors do.
#[inline]
fn same_events(a: &[StallEvents], b: &[StallEvents]) -> bool {
    #[inline(always)]
    fn bits(e: &StallEvents) -> ([u64; 11], u32, [bool; 4]) {
        let StallEvents {
            armed,
            above,
            q_star,
            pulse_start,
            pulse_end,
            pulse_force,
            pulse_full,
            pulse_excess,
            lev_excess,
            hyst_on,
            hyst_weight,
            pulses,
            reverse,
            last_rate,
            last_alpha,
            pulse_clock,
        } = *e;
        (
            [
                q_star.to_bits(),
                pulse_start.to_bits(),
                pulse_end.to_bits(),
                pulse_force.to_bits(),
                pulse_full.to_bits(),
                pulse_excess.to_bits(),
                lev_excess.to_bits(),
                hyst_weight.to_bits(),
                last_rate.to_bits(),
                last_alpha.to_bits(),
                pulse_clock.to_bits(),
            ],
            pulses,
            [armed, above, hyst_on, reverse],
        )
    }
    // Differences OR-ed over blocks of eight sections (a block at a time, so a miss stops early
    // and a hit runs without a branch per section).
    a.len() == b.len()
        && a.chunks(8).zip(b.chunks(8)).all(|(xa, ya)| {
            let mut diff = 0u64;
            for (x, y) in xa.iter().zip(ya) {
                let ((fx, nx, bx), (fy, ny, by)) = (bits(x), bits(y));
                diff |= (nx ^ ny) as u64;
                for k in 0..11 {
                    diff |= fx[k] ^ fy[k];
                }
                for k in 0..4 {
                    diff |= (bx[k] ^ by[k]) as u64;
                }
            }
            diff == 0
        })
}

/// Bitwise equality of two f64 slices.
#[inline]
fn same_bits(a: &[f64], b: &[f64]) -> bool {
    // Differences OR-ed over blocks of 16 values (one vectorised block at a time: a miss, usually
    // in the first block, which holds the azimuth, stops early; `all` over single values would
    // test and branch at every value).
    a.len() == b.len()
        && a.chunks(16).zip(b.chunks(16)).all(|(xa, ya)| {
            xa.iter()
                .zip(ya)
                .fold(0u64, |d, (x, y)| d | (x.to_bits() ^ y.to_bits()))
                == 0
        })
}

impl EvalKey {
    pub(super) fn matches(
        &self,
        p: &RotorParams,
        inp: &RotorInputs,
        st: &RotorState,
        generation: u64,
        vouched: bool,
    ) -> bool {
        // Cheapest and most likely to differ first: x holds the azimuth, which moves with every
        // step, so a miss costs one comparison; the parameters (a few hundred numbers) last.
        // The state vectors compare bit for bit (blocks the compiler vectorises; stricter than
        // `==` only for ±0 and NaN, where an evaluation at the other bit pattern may differ).
        // A `vouched` state (the caller knows it is the stored one if its x is:
        // `Rotor::advance_into_vouched`) skips the stall-layer arrays.
        self.valid
            && self.elastic_generation == generation
            && same_bits(&self.x, &st.x)
            && self.inputs.as_ref() == Some(inp)
            && (vouched
                || (self.arrays
                    && same_bits(&self.vortex, &st.vortex)
                    && same_bits(&self.lev, &st.lev)
                    && same_bits(&self.stall, &st.stall)
                    && same_events(&self.events, &st.events)))
            && self.params.as_ref() == Some(p)
    }

    pub(super) fn store(
        &mut self,
        p: &RotorParams,
        inp: &RotorInputs,
        st: &RotorState,
        generation: u64,
    ) {
        self.valid = true;
        if self.params.as_ref() != Some(p) {
            self.params = Some(p.clone());
        }
        self.inputs = Some(*inp);
        self.elastic_generation = generation;
        self.x.clone_from(&st.x);
        self.arrays = !self.light;
        if self.arrays {
            self.stall.clone_from(&st.stall);
            self.events.clone_from(&st.events);
            self.vortex.clone_from(&st.vortex);
            self.lev.clone_from(&st.lev);
        }
    }
}

impl Workspace {
    /// For a caller that starts every step from the state it last read the outputs at, and says
    /// so ([`Rotor::advance_into_vouched`], as the FMU does): the evaluation cache then
    /// keeps no copy of the stall filters, events and vortex states (10 kB at 4 × 20, copied
    /// at every evaluation), and only vouched steps find their start evaluation in it; any
    /// other evaluation evaluates again (the same bits, one evaluation more).
    pub fn keep_only_vouched_evaluations(&mut self) {
        self.key.light = true;
        self.key.valid = false;
    }

    /// Sets the per-section structural inputs (lengths Q·K, or empty for rigid blades).
    pub fn set_elastic(&mut self, e: &ElasticInputs) {
        if &self.elastic != e {
            self.elastic.clone_from(e);
            self.elastic_generation += 1;
        }
    }
}

/// Scratch of the inflow right-hand side (forcing vector, matrix for the L solve).
#[derive(Debug, Clone, Default)]
pub struct InflowScratch {
    pub(super) tau: Vec<f64>,
    pub(super) mat: (Vec<f64>, Vec<f64>),
}

impl Rotor {
    pub fn workspace(&self) -> Workspace {
        let n = self.params.geometry.n_blades * self.params.geometry.n_segments;
        Workspace {
            sections: SectionOutputs::with_len(n),
            results_stale: false,
            lanes: Box::default(),
            rate: vec![0.0; self.layout.len],
            rate2: vec![0.0; self.layout.len],
            x: vec![0.0; self.layout.len],
            trial: None,
            pong: None,
            elastic: ElasticInputs::default(),
            elastic_generation: 0,
            key: EvalKey::default(),
            inflow: InflowScratch {
                tau: vec![0.0; self.layout.n_inflow],
                mat: (
                    Vec::with_capacity(self.layout.n_inflow * self.layout.n_inflow),
                    Vec::with_capacity(self.layout.n_inflow * self.layout.n_inflow),
                ),
            },
            clamp_events: 0,
            stall_batch: StallBatch::for_sections(n),
        }
    }
}
