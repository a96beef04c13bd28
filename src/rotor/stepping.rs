//! The time stepping: the number of internal steps of a communication step, the one-evaluation
//! second-order integrator ([`Rotor::advance`]: Adams–Bashforth 2 on `x`, Heun at the first
//! step, the history shifted by an input jump, the stall filters advanced exactly), the cached
//! evaluation of the right-hand side and the outputs.

use super::inflow::{mass_flow, InflowModel};
use super::kinematics::RotorInputs;
use super::lanes::Lanes;
use super::loads::RotorTotals;
use super::model::Rotor;
use super::params::{describe_stall_state, ElasticInputs};
use super::stall_step::STALL_STEP_LIMIT;
use super::state::{all_finite, RotorOutputs, RotorState, SectionOutputs, StallView, StepError};
use super::workspace::{InflowScratch, Workspace};
use multiversion::multiversion;
use std::f64::consts::PI;

/// Right-hand side dx/dt at state `x`; returns whether the momentum closure was clamped, and
/// the totals. Compiled per instruction set (AVX2, baseline x86-64; chosen at the first call):
/// the section kernel, the forcing and the inflow solve inlined into it.
#[multiversion(targets("x86_64+avx2+fma"))]
#[allow(clippy::too_many_arguments)]
pub(super) fn rhs(
    rotor: &Rotor,
    inp: &RotorInputs,
    x: &[f64],
    st: StallView,
    elastic: &ElasticInputs,
    dx: &mut [f64],
    sections: &mut SectionOutputs,
    lanes: &mut Lanes,
    scratch: &mut InflowScratch,
    results: bool,
) -> (bool, RotorTotals) {
    let totals = rotor.eval_sections_lanes(inp, x, st, elastic, sections, lanes, results);
    let f_normal = &lanes.record.f_normal;
    (
        rotor.inflow_rhs(inp, x, &totals, dx, f_normal, &lanes.blade_trig, scratch),
        totals,
    )
}

impl Rotor {
    /// Number of internal steps for a communication step `h`: the azimuth limit, a
    /// stability/accuracy limit of the inflow dynamics (rate·dt ≤ ½) and the stall filters'
    /// turn over a step, ω·Δσ ≤ `STALL_STEP_LIMIT` on every section in the stall layer
    /// (`stall_step`: past it the exactly advanced filters and the explicitly advanced blade,
    /// inflow and flap states amplify a step-to-step alternation; it acts in deep stall only).
    pub fn substeps(&self, inp: &RotorInputs, state: &RotorState, h: f64) -> usize {
        let by_azimuth = inp.omega.abs() * h / self.params.max_azimuth_step;
        let l = self.layout;
        let r = self.params.geometry.radius;
        let si = &state.x[l.inflow..l.inflow + l.n_inflow];
        let rate = match &self.params.inflow {
            InflowModel::Uniform(u) => u.rate(
                r,
                inp.v_inplane(),
                inp.v_through(),
                si[0],
                self.tip_speed(inp),
            ),
            other => {
                // Largest decay rate of [M]⁻¹[V][L]⁻¹ (per unit V/R): 11.4 for Q_p = 4 in
                // hover (rotor-inflow.md §3.5), growing with Q_p; 4 + 3 Q_p bounds the sets used.
                let mf = mass_flow(
                    inp.v_inplane(),
                    inp.v_through(),
                    other.mean(si),
                    self.tip_speed(inp),
                );
                let qp = match other {
                    InflowModel::PetersHe(ph) => ph.set.qp as f64,
                    _ => 1.0,
                };
                (4.0 + 3.0 * qp) * mf.vt.max(mf.v) / r
            }
        };
        // Adams–Bashforth 2 is stable for rate·dt < 1 on the real axis; keep a factor 2 margin.
        let by_stall = self.stall_filter_rate(inp, state, h) * h / STALL_STEP_LIMIT;
        let n = by_azimuth.max(2.0 * rate * h).max(by_stall).ceil();
        if n.is_finite() {
            (n as usize).max(1)
        } else {
            1
        }
    }

    /// Advances `state` by `h` seconds with inputs held constant (zero-order hold). On failure the
    /// state is unchanged.
    ///
    /// Each internal step evaluates the blade sections once, at its start (rotor-inflow.md §4.1:
    /// kinematics, section loads, forcing), and then
    /// * advances the stall filters exactly over the step (`Rotor::advance_stall`);
    /// * advances ψ, the inflow states (and any other states in `x`) with the variable-step
    ///   second-order Adams–Bashforth formula x += dt[(1 + r/2) f_n − (r/2) f_{n−1}],
    ///   r = dt/dt_{n−1}, whose history lives in the state (so save/restore stays exact). When the
    ///   inputs changed at the communication point, the history is shifted by the jump,
    ///   f_{n−1} + f(x_n, u) − f(x_n, u_old), with f(x_n, u_old) the evaluation the outputs at the
    ///   end of the last step came from (cached; evaluated if the master did not read them, so the
    ///   result does not depend on it), and the stall forcing is not extrapolated across the
    ///   change. With no history at all (the first step) it takes a Heun step (two evaluations).
    ///   tests/rotor_restart.rs: on a 2° collective step (4° steps against 0.25°) the thrust stays
    ///   within 0.05 % (hover) and 0.6 % (μ 0.23) of the response, and within 0.2 % of its range
    ///   when the collective changes at every communication point — as with the Heun restart it
    ///   replaces, at one evaluation with the new inputs instead of two.
    ///
    /// One evaluation per step instead of RK4's four: the section evaluation is the whole cost,
    /// and the inflow dynamics are slow on the step (rate·dt ≤ ½ is enforced in `substeps`).
    ///
    /// The step is made out of place ([`Self::advance_into`], into a buffer the workspace keeps),
    /// then swapped in: no copy of the state.
    pub fn advance(
        &self,
        inp: &RotorInputs,
        state: &mut RotorState,
        h: f64,
        ws: &mut Workspace,
    ) -> Result<(), StepError> {
        self.advance_swapped(inp, state, h, ws, false)
    }

    /// `state` stepped into the workspace's buffer, which is then swapped in on success (so on
    /// failure `state` is unchanged): [`Self::advance`], and with `vouched` the earlier
    /// [`Self::advance_in_place_vouched`].
    fn advance_swapped(
        &self,
        inp: &RotorInputs,
        state: &mut RotorState,
        h: f64,
        ws: &mut Workspace,
        vouched: bool,
    ) -> Result<(), StepError> {
        let mut next = ws.trial.take().unwrap_or_default();
        let res = self.advance_from(inp, state, &mut next, h, ws, vouched);
        if res.is_ok() {
            std::mem::swap(state, &mut next);
        }
        ws.trial = Some(next);
        res
    }

    /// [`Self::advance`] from `from` into `into` (whose buffers are reused; what it held before
    /// does not matter): `from` is only read, so on failure it is still the state of record and
    /// `into` holds nothing of use. The FMU steps its state of record into a scratch state this
    /// way and accepts it only when the outputs are finite, without copying the state first
    /// (the passes write each value once; as fast as the copy and the step in place were,
    /// docs/model.md §7).
    pub fn advance_into(
        &self,
        inp: &RotorInputs,
        from: &RotorState,
        into: &mut RotorState,
        h: f64,
        ws: &mut Workspace,
    ) -> Result<(), StepError> {
        self.advance_from(inp, from, into, h, ws, false)
    }

    /// [`Self::advance_into`] for a caller that vouches that `from` is, unchanged, the state
    /// the workspace's last evaluation was of — it read [`Self::outputs`] at `from` (with these
    /// inputs or others) and evaluated nothing since, as the FMU does between two steps. The
    /// step's start evaluation is then recognised in the cache by the inputs, the parameters,
    /// the structural inputs and the state vector `x` alone, without the bitwise compare of
    /// the stall filters, events, vortex and leading-edge-vortex states (some 5 k
    /// instructions, 5 % of a step at 4 × 20). With a state other than the vouched one the
    /// step is wrong unless its `x` differs (it holds the azimuth, which moves every step).
    pub fn advance_into_vouched(
        &self,
        inp: &RotorInputs,
        from: &RotorState,
        into: &mut RotorState,
        h: f64,
        ws: &mut Workspace,
    ) -> Result<(), StepError> {
        self.advance_from(inp, from, into, h, ws, true)
    }

    /// [`Self::advance`] under its earlier name (kept for its callers; the state is now left
    /// unchanged on failure, where it used to stop at the failing internal step).
    #[deprecated(note = "use `advance` (or `advance_into` to step into a state of your own)")]
    pub fn advance_in_place(
        &self,
        inp: &RotorInputs,
        st: &mut RotorState,
        h: f64,
        ws: &mut Workspace,
    ) -> Result<(), StepError> {
        self.advance(inp, st, h, ws)
    }

    /// [`Self::advance_into_vouched`] stepping `st` itself, under its earlier name (kept for
    /// its callers; `st` is left unchanged on failure).
    #[deprecated(note = "use `advance_into_vouched`")]
    pub fn advance_in_place_vouched(
        &self,
        inp: &RotorInputs,
        st: &mut RotorState,
        h: f64,
        ws: &mut Workspace,
    ) -> Result<(), StepError> {
        self.advance_swapped(inp, st, h, ws, true)
    }

    fn advance_from(
        &self,
        inp: &RotorInputs,
        from: &RotorState,
        into: &mut RotorState,
        h: f64,
        ws: &mut Workspace,
        vouched: bool,
    ) -> Result<(), StepError> {
        let t0 = from.time;
        let mut n = self.substeps(inp, from, h);
        let mut dt = h / n as f64;
        // Inputs that changed at this communication point (or a first step) change the
        // deficiencies the stall bound was taken from: after the first internal step, whose
        // evaluation had the new inputs, the rest of the step is bounded again.
        let jumped = from.history.inputs.as_ref() != Some(inp);
        let mut t = t0;
        let mut clamps = 0u64;
        // The first internal step from `from` into `into`; each later one from `into` into the
        // workspace's second buffer, the two then swapped (a swap of pointers).
        let mut pong = if n > 1 || jumped {
            ws.pong.take().unwrap_or_default()
        } else {
            RotorState::default()
        };
        let mut res = Ok(());
        let mut i = 0;
        while i < n {
            // Only the first internal step starts from the caller's state.
            let step = if i == 0 {
                self.internal_step(inp, from, into, dt, ws, vouched)
            } else {
                let s = self.internal_step(inp, into, &mut pong, dt, ws, false);
                std::mem::swap(into, &mut pong);
                s
            };
            match step {
                Ok(clamped) => clamps += clamped,
                Err(what) => {
                    res = Err(StepError::NonFinite { time: t + dt, what });
                    break;
                }
            }
            i += 1;
            t += dt;
            if jumped && i == 1 && n > 1 {
                let left = h - dt;
                let m = self.substeps(inp, into, left);
                if m > n - 1 {
                    (n, dt) = (m + 1, left / m as f64);
                }
            }
        }
        if n > 1 || jumped {
            ws.pong = Some(pong);
        }
        res?;
        // Keep the azimuth in [0, 2π) so that long runs keep full precision.
        into.x[self.layout.azimuth] = into.x[self.layout.azimuth].rem_euclid(2.0 * PI);
        into.time = t0 + h;
        ws.clamp_events += clamps;
        Ok(())
    }

    /// One internal step of `dt` from `src` into `dst` (see [`Self::advance`]): every field of
    /// `dst` is written from `src` and the step, nothing of what `dst` held is read. Returns the
    /// number of evaluations with `inp` whose momentum closure was clamped, or the name of the
    /// first non-finite state.
    fn internal_step(
        &self,
        inp: &RotorInputs,
        src: &RotorState,
        dst: &mut RotorState,
        dt: f64,
        ws: &mut Workspace,
        vouched: bool,
    ) -> Result<u64, String> {
        // Every field of the state, named so that a new one does not compile until this step
        // writes it: `time` by the caller, `x` and `history` below, the stall-layer arrays
        // (`stall`, `events`, `vortex`, `lev`, and the history's deficiencies) by the stall
        // advance.
        let RotorState {
            time: _,
            x: _,
            stall: _,
            events: _,
            history: _,
            vortex: _,
            lev: _,
        } = src;
        let mut clamps = 0;
        let len = self.layout.len;
        let same_inputs = src.history.inputs.as_ref() == Some(inp);
        let history = src.history.valid && src.history.rate.len() == len;
        // Inputs changed at this communication point: the derivative at the start with the
        // old inputs, f(x_n, u_old) — the evaluation the outputs of the last step were read
        // from, so in co-simulation the cache holds it — into rate2 (see the shifted
        // history below). Diagnostics (clamps) count only the evaluations with `inp`.
        let shifted = match src.history.inputs {
            Some(old) if history && !same_inputs => {
                self.evaluate_at(&old, src, ws, false, vouched);
                ws.rate2.clone_from(&ws.rate);
                // Its α_eff too: the stall events' rate is that of the motion, without the jump.
                let (a, b) = (
                    &ws.lanes.record.alpha_eff,
                    &mut ws.stall_batch.alpha_before_change,
                );
                let n = a.len().min(b.len());
                b[..n].copy_from_slice(&a[..n]);
                ws.stall_batch.before_change_valid = n == a.len();
                true
            }
            _ => {
                ws.stall_batch.before_change_valid = false;
                false
            }
        };
        if self.evaluate_at(inp, src, ws, false, vouched) {
            clamps += 1;
        }
        let multistep = history && same_inputs;
        // Stall filters over [t, t + dt] from the evaluation at t (the deficiency history
        // dropped when the inputs changed: the forcing is not extrapolated across the change).
        self.advance_stall(src, dst, dt, ws, same_inputs);
        let (x0, h0) = (&src.x[..len], &src.history);
        dst.x.resize(len, 0.0);
        let x = &mut dst.x[..len];
        if multistep {
            let r = dt / h0.dt;
            let (a, b) = (1.0 + 0.5 * r, 0.5 * r);
            for k in 0..len {
                x[k] = x0[k] + dt * (a * ws.rate[k] - b * h0.rate[k]);
            }
        } else if shifted {
            // Adams–Bashforth with the history shifted by the input jump: f_{n−1} + (f_n −
            // f_n,old) stands for the derivative the new inputs would have given at x_{n−1},
            // so the formula becomes x += dt[f_n + (r/2)(f_n,old − f_{n−1})] — the new
            // derivative plus the trend of the old inputs between two states, second order
            // for small and large changes alike, with one evaluation with the new inputs.
            let r = dt / h0.dt;
            for k in 0..len {
                x[k] = x0[k] + dt * (ws.rate[k] + 0.5 * r * (ws.rate2[k] - h0.rate[k]));
            }
        } else {
            // Heun: predictor, then the trapezoidal corrector with the derivative there (the
            // other states those of the end of the step, the stall layer's already advanced).
            ws.x.clear();
            ws.x.extend(x0.iter().zip(&ws.rate).map(|(x, f)| x + dt * f));
            let xp = std::mem::take(&mut ws.x);
            if self.evaluate_predictor(inp, &xp, dst, ws) {
                clamps += 1;
            }
            ws.x = xp;
            let x = &mut dst.x[..len];
            for k in 0..len {
                x[k] = x0[k] + 0.5 * dt * (ws.rate[k] + ws.rate2[k]);
            }
        }
        let h = &mut dst.history;
        h.rate.clear();
        h.rate.extend_from_slice(&ws.rate);
        h.dt = dt;
        h.inputs = Some(*inp);
        h.valid = true;
        // A branch-free scan first (it vectorises; `position` stops to test every value),
        // the position only when something is not finite.
        if all_finite(&dst.x) && all_finite(&dst.stall) {
            return Ok(clamps);
        }
        // Named (the first non-finite value found is often a victim: the names say which part
        // of the model to look at).
        let nk = self.params.geometry.n_segments;
        let what = dst
            .x
            .iter()
            .position(|v| !v.is_finite())
            .map(|k| self.layout.describe(k))
            .or_else(|| {
                dst.stall
                    .iter()
                    .position(|v| !v.is_finite())
                    .map(|k| describe_stall_state(k, nk))
            });
        Err(what.unwrap_or_default())
    }

    /// Evaluates the sections and the derivative at `st` into the workspace (`ws.rate`, the
    /// kernel's columns and, with `results`, the section results `ws.sections`), unless it
    /// already holds exactly that evaluation; returns whether the momentum closure was clamped.
    /// A step evaluates without the results (only the outputs read them); asked for them
    /// later, a cached evaluation without them is evaluated again (the same bits: nothing has
    /// been evaluated since, or the cache would not hold it).
    pub(super) fn evaluate(
        &self,
        inp: &RotorInputs,
        st: &RotorState,
        ws: &mut Workspace,
        results: bool,
    ) -> bool {
        self.evaluate_at(inp, st, ws, results, false)
    }

    /// [`Self::evaluate`]; with `vouched` the caller vouches that `st` is the state the cache
    /// was stored for if its `x` is (see [`Self::advance_into_vouched`]).
    fn evaluate_at(
        &self,
        inp: &RotorInputs,
        st: &RotorState,
        ws: &mut Workspace,
        results: bool,
        vouched: bool,
    ) -> bool {
        if ws
            .key
            .matches(&self.params, inp, st, ws.elastic_generation, vouched)
        {
            if results && ws.results_stale {
                self.rhs_into(inp, &st.x, st, ws, false, true);
            }
            return ws.key.clamped;
        }
        let (clamped, totals) = self.rhs_into(inp, &st.x, st, ws, false, results);
        let generation = ws.elastic_generation;
        ws.key.store(&self.params, inp, st, generation);
        ws.key.clamped = clamped;
        ws.key.totals = totals;
        clamped
    }

    /// The derivative at the Heun predictor `x` (other states from `st`) into `ws.rate2`; the
    /// section results then belong to no state of record.
    pub(super) fn evaluate_predictor(
        &self,
        inp: &RotorInputs,
        x: &[f64],
        st: &RotorState,
        ws: &mut Workspace,
    ) -> bool {
        ws.key.valid = false;
        self.rhs_into(inp, x, st, ws, true, false).0
    }

    /// [`rhs`] at `x` (other states from `st`) into `ws.rate`, or `ws.rate2` if `second`; the
    /// section results into `ws.sections` if `results`.
    pub(super) fn rhs_into(
        &self,
        inp: &RotorInputs,
        x: &[f64],
        st: &RotorState,
        ws: &mut Workspace,
        second: bool,
        results: bool,
    ) -> (bool, RotorTotals) {
        let mut dx = std::mem::take(if second { &mut ws.rate2 } else { &mut ws.rate });
        let r = rhs(
            self,
            inp,
            x,
            st.stall_view(),
            &ws.elastic,
            &mut dx,
            &mut ws.sections,
            &mut ws.lanes,
            &mut ws.inflow,
            results,
        );
        *(if second { &mut ws.rate2 } else { &mut ws.rate }) = dx;
        ws.results_stale = !results;
        r
    }

    /// Outputs at `state` (the evaluation of the right-hand side, reused by the next step when it
    /// starts from this state with the same inputs).
    pub fn outputs(
        &self,
        inp: &RotorInputs,
        state: &RotorState,
        ws: &mut Workspace,
        out: &mut RotorOutputs,
    ) {
        self.evaluate(inp, state, ws, true);
        let totals = ws.key.totals;
        let g = &self.params.geometry;
        let tip = self.tip_speed(inp);
        let area = PI * g.radius * g.radius;
        out.totals = totals;
        out.ct = totals.thrust / (self.params.rho * area * tip * tip);
        out.power = inp.omega * totals.torque;
        let l = self.layout;
        let si = &state.x[l.inflow..l.inflow + l.n_inflow];
        out.inflow_mean = self.params.inflow.mean(si) / tip;
        out.inflow_states.clear();
        out.inflow_states.extend(si.iter().map(|v| v / tip));
        out.azimuth = state.x[l.azimuth].rem_euclid(2.0 * PI);
        // The section results are handed over, not copied (14 kB at 4 × 20): the caller's buffer
        // becomes the workspace's, which the next evaluation with results overwrites whole. The
        // rest of a step reads the kernel's own columns of the evaluation (`Lanes::record`).
        if out.sections.len() != ws.sections.len() {
            out.sections.resize(ws.sections.len());
        }
        std::mem::swap(&mut out.sections, &mut ws.sections);
        ws.results_stale = true;
        out.flap.clear();
        // Hub moments: rigid blades pass the lift moments to the hub; hinged blades the moment
        // their hinge transmits, per blade N_q = K_β (β_q − β_p) + e R F_q (same signs: a blade
        // held up on the advancing side rolls the hub like lift there).
        match &self.params.flap {
            None => {
                out.hub_roll = totals.hub_roll;
                out.hub_pitch = totals.hub_pitch;
                // The rigid blade's out-of-plane angle is its precone.
                if g.precone != 0.0 {
                    out.flap.resize(g.n_blades, g.precone);
                }
            }
            Some(f) => {
                let (mut roll, mut pitch) = (0.0, 0.0);
                let hinge = g.hinge_offset * g.radius;
                let f_normal = &ws.lanes.record.f_normal;
                for q in 0..g.n_blades {
                    let beta = state.x[l.flap + 2 * q];
                    out.flap.push(beta);
                    let psi = state.x[l.azimuth] + 2.0 * PI * q as f64 / g.n_blades as f64;
                    let (sn, cs) = psi.sin_cos();
                    let mut moment = f.spring * (beta - g.precone);
                    if hinge != 0.0 {
                        moment += hinge * self.hinge_shear(f, f_normal, q, beta, inp.omega);
                    }
                    roll += moment * sn;
                    pitch -= moment * cs;
                }
                out.hub_roll = roll;
                out.hub_pitch = pitch;
            }
        }
    }
}
