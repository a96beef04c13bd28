//! The communication step: the request checked (step size, communication point, stop time,
//! the number of internal steps), the model stepped into a scratch state and accepted only
//! when every output is finite; and the step that may return early at an internal step
//! boundary (FMI 3.0's intermediate update), which is the same step unless a return is asked for.

use super::{time_tolerance, within_max_time, Instance, MAX_INTERNAL_STEPS, MAX_TIME};
use crate::fmi2::attributes::VarType;
use crate::fmi2::ffi::*;
use crate::fmi2::log_format::Num;
use crate::rotor::{RotorOutputs, RotorState};

const F: &str = "fmi2DoStep";

/// A step computed from the state of record and not yet accepted: its state and outputs (in the
/// model's spare buffers), the clamp events it counted.
struct Trial {
    state: RotorState,
    outputs: RotorOutputs,
    clamps: u64,
    h: f64,
}

/// How a step that may return early ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepEnd {
    pub status: fmi2Status,
    /// The step stopped at an internal step boundary before `t + h`, as asked.
    pub early_return: bool,
}

impl Instance {
    /// fmi2DoStep: from the FMU time `t` to `t + h`, in internal steps of at most
    /// `max_azimuth_step`, landing on `t + h` exactly.
    pub fn do_step(&mut self, t: f64, h: f64) -> fmi2Status {
        if let Err(s) = self.check_step(t, h) {
            return s;
        }
        match self.trial(h) {
            Ok(trial) => self.accept(trial),
            Err(s) => s,
        }
    }

    /// The step of [`Self::do_step`], with `at_boundary` told the time of every internal step
    /// boundary inside it (t + k·h/n, k = 1 … n−1, n the number of internal steps the step
    /// starts with). `at_boundary` answers `None` to go on, or `Some(t_r)` to end the step
    /// early: at the last boundary not after `t_r`, at the boundary asked at if `t_r` is before
    /// it or not finite; a `t_r` at or past `t + h` asks for the whole step. After a request no
    /// more boundaries are told.
    ///
    /// The whole step is computed first, as [`Self::do_step`] computes it, and the boundaries
    /// are told then; without a request it is accepted, so that the result is bitwise that of
    /// [`Self::do_step`]. A request discards it and computes the step from `t` to the boundary
    /// instead (as [`Self::do_step`] with the shorter step would: its internal steps are those
    /// of the boundaries' grid up to rounding).
    pub fn do_step_with_boundaries(
        &mut self,
        t: f64,
        h: f64,
        mut at_boundary: impl FnMut(f64) -> Option<f64>,
    ) -> StepEnd {
        let done = |status| StepEnd {
            status,
            early_return: false,
        };
        let n = match self.check_step(t, h) {
            Ok(n) => n,
            Err(s) => return done(s),
        };
        let full = match self.trial(h) {
            Ok(trial) => trial,
            Err(s) => return done(s),
        };
        let now = self.model.state.time;
        let dt = h / n as f64;
        for k in 1..n {
            let Some(wanted) = at_boundary(now + k as f64 * dt) else {
                continue;
            };
            // The last boundary not after `wanted` (to rounding), never before the one asked at.
            let j = if wanted.is_finite() && wanted > now + k as f64 * dt {
                let last = ((wanted - now) / dt * (1.0 + 1e-12)).floor();
                (last.min(n as f64) as usize).max(k)
            } else {
                k
            };
            if j >= n {
                break;
            }
            self.discard(full);
            return match self.trial(j as f64 * dt) {
                Ok(trial) => StepEnd {
                    status: self.accept(trial),
                    early_return: true,
                },
                Err(s) => done(s),
            };
        }
        done(self.accept(full))
    }

    /// Checks a step request from `t` by `h`; the number of internal steps it takes.
    fn check_step(&mut self, t: f64, h: f64) -> Result<usize, fmi2Status> {
        let now = self.model.state.time;
        if !h.is_finite() || h <= 0.0 {
            return Err(self.fail(
                F,
                &format!("communicationStepSize {} must be finite and > 0", Num(h)),
            ));
        }
        if !t.is_finite() || (t - now).abs() > time_tolerance(now, h) {
            return Err(self.fail(
                F,
                &format!(
                    "currentCommunicationPoint {} does not match the FMU time {}",
                    Num(t),
                    Num(now)
                ),
            ));
        }
        // The step must move the time by itself (to 10⁻⁴ of it, which every step of 1 ms or
        // more does up to MAX_TIME) and stay within MAX_TIME.
        let next = now + h;
        if !within_max_time(next) || ((next - now) - h).abs() > 1e-4 * h {
            return Err(self.fail(
                F,
                &format!(
                    "a step of {} s from t = {} s cannot advance the time in floating point (it would move it by {} s; times are limited to +-{} s)",
                    Num(h),
                    Num(now),
                    Num(next - now),
                    Num(MAX_TIME)
                ),
            ));
        }
        if let Some(stop) = self.stop_time {
            if now + h > stop + time_tolerance(stop, h) {
                return Err(self.fail(
                    F,
                    &format!(
                        "a step to t = {} goes past the stop time {}",
                        Num(now + h),
                        Num(stop)
                    ),
                ));
            }
        }
        let Some(rotor) = &self.model.rotor else {
            return Err(self.fail(F, "the model is not initialised"));
        };
        let n_steps = rotor.substeps(&self.model.inputs, &self.model.state, h);
        if n_steps > MAX_INTERNAL_STEPS {
            let max_h = h * MAX_INTERNAL_STEPS as f64 / n_steps as f64;
            return Err(self.fail(
                F,
                &format!(
                    "a communication step of {} s from t = {} s needs about {} internal steps (azimuth step max_azimuth_step and the inflow dynamics); one fmi2DoStep takes at most {MAX_INTERNAL_STEPS}: take steps of at most {} s",
                    Num(h),
                    Num(now),
                    Num(n_steps as f64),
                    Num(max_h)
                ),
            ));
        }
        Ok(n_steps)
    }

    /// The step by `h` from the state of record into a scratch state (buffers reused: no
    /// allocation per step, and no copy), with its outputs, all of them checked finite.
    fn trial(&mut self, h: f64) -> Result<Trial, fmi2Status> {
        let now = self.model.state.time;
        let (Some(rotor), Some(ws)) = (&self.model.rotor, &mut self.model.ws) else {
            return Err(self.fail(F, "the model is not initialised"));
        };
        let mut state = std::mem::take(&mut self.model.spare_state);
        ws.set_elastic(&self.model.elastic);
        let clamps_before = ws.clamp_events;
        // Where the cache holds the evaluation of the state of record the step vouches for it;
        // from here on the cache moves with the step.
        let vouched = std::mem::replace(&mut self.model.record_in_cache, false);
        let (inp, from) = (&self.model.inputs, &self.model.state);
        let res = if vouched {
            rotor.advance_into_vouched(inp, from, &mut state, h, ws)
        } else {
            rotor.advance_into(inp, from, &mut state, h, ws)
        };
        let clamps = ws.clamp_events - clamps_before;
        if let Err(e) = res {
            self.model.spare_state = state;
            return Err(self.fail(F, &format!("{e}; the state stays at t = {}", Num(now))));
        }
        // Never a NaN or infinite output: every output of the table is checked before the step
        // is accepted (columns scanned at a time, the scan vectorises).
        let mut outputs = std::mem::take(&mut self.model.spare_outputs);
        rotor.outputs(&self.model.inputs, &state, ws, &mut outputs);
        if let Some(vr) = self.output_check.first_non_finite(&self.table, &outputs) {
            self.model.spare_state = state;
            self.model.spare_outputs = outputs;
            let name = self
                .table
                .lookup(VarType::Real, vr)
                .map_or("an output", |v| v.name.as_str())
                .to_string();
            return Err(self.fail(
                F,
                &format!(
                    "the output '{name}' became non-finite at t = {}; the state stays at t = {}",
                    Num(now + h),
                    Num(now)
                ),
            ));
        }
        Ok(Trial {
            state,
            outputs,
            clamps,
            h,
        })
    }

    /// Makes `trial` the state of record, with a warning if the momentum closure was clamped.
    fn accept(&mut self, trial: Trial) -> fmi2Status {
        let now = self.model.state.time;
        let Trial {
            state,
            outputs,
            clamps,
            h,
        } = trial;
        self.model.spare_state = std::mem::replace(&mut self.model.state, state);
        self.model.spare_outputs = std::mem::replace(&mut self.model.outputs, outputs);
        self.model.outputs_valid = true;
        // The outputs were evaluated at the state just accepted.
        self.model.record_in_cache = true;
        if clamps > 0 {
            self.logger.log(
                fmi2Warning,
                "logStatusWarning",
                &format!(
                    "{F}: the momentum closure hit its floor in {clamps} evaluations between t = {} and {} (vortex-ring state or near-zero mass flow) with V_inf {} m/s, shaft_angle {} rad, Omega {} rad/s, collective {} rad, cyclic_cos {} rad, cyclic_sin {} rad; results there are not physical",
                    Num(now),
                    Num(now + h),
                    Num(self.model.inputs.v_inf),
                    Num(self.model.inputs.shaft_angle),
                    Num(self.model.inputs.omega),
                    Num(self.model.inputs.collective),
                    Num(self.model.inputs.cyclic_cos),
                    Num(self.model.inputs.cyclic_sin)
                ),
            );
            return fmi2Warning;
        }
        fmi2OK
    }

    /// Drops `trial`: its buffers back to the spares, its clamp events uncounted. The state of
    /// record is as before the trial; the evaluation cache is not of it (the trial moved it).
    fn discard(&mut self, trial: Trial) {
        if let Some(ws) = &mut self.model.ws {
            ws.clamp_events -= trial.clamps;
        }
        self.model.spare_state = trial.state;
        self.model.spare_outputs = trial.outputs;
        self.model.record_in_cache = false;
    }
}
