//! The rotor's stall layer over time (airloads-2d.md §5–6, rotor-inflow.md §4.3): the exact
//! advance of every section's stall filters over an internal step, the stall events, the restart
//! out of reverse flow, and the spanwise convection of the stall vortex (radial coupling
//! `Convect`). The physics of the filters, events and losses is that of
//! [`crate::section::stall`] (`advance_exact`, `update_events_at`, `pulse_mean`,
//! `quasi_static_state`), called per section; this file only schedules it on the rotor.

use super::model::Rotor;
use super::stall_batch;
use super::stall_passes;
use super::state::RotorState;
use super::workspace::Workspace;
use crate::airfoil::Coeffs;
use crate::section::stall::{Deficiency, StallEvents, StallParams, Transition, N_LEV, N_STALL};
use std::f64::consts::PI;

impl Rotor {
    /// Advances the stall layer of every section over dt from the evaluation at the start of the
    /// step (its columns `ws.lanes.record`): the filters exactly (airloads-2d.md §5, the transition of
    /// [`StallParams::advance_exact`]) with the deficiency extrapolated to mid-step from the
    /// previous step's — second order in dt, and no step-size limit however fast the filters
    /// are — then the events; on the way out of reverse flow the filters restart quasi-static.
    ///
    /// In passes over the sections: the lift/moment pairs' transition requests (mid-step
    /// deficiency, distance step, rate of α_eff, coefficients) in one vectorised loop
    /// (`stall_passes::primary_requests`); the events, restarts, pulse forcing and leading-edge
    /// vortex section by section, writing a request per moving pulse filter; all transitions in
    /// one vectorised loop (`stall_batch`); each section's filters moved by its transitions;
    /// then the vortex convection ([`Self::convect_vortex`]).
    ///
    /// Out of place: from the stall-layer states of `src` into those of `dst` (the filters,
    /// events, vortex and leading-edge-vortex states, and the history's deficiencies; what `dst`
    /// held is not read), each section's copied as the walk reaches it. `same_inputs`: the
    /// inputs are those of the last step, so its deficiencies extrapolate to mid-step.
    pub(super) fn advance_stall(
        &self,
        src: &RotorState,
        dst: &mut RotorState,
        dt: f64,
        ws: &mut Workspace,
        same_inputs: bool,
    ) {
        advance_stall_dispatched(self, src, dst, dt, ws, same_inputs)
    }
}

/// [`Rotor::advance_stall`] compiled per instruction set (AVX2, baseline x86-64; chosen at the
/// first call, as the kernel's). Its event walk and its application of the transitions are
/// scalar, but in the AVX encoding (three operands, no register copies) they run 2 % fewer
/// instructions a step. The same IEEE operations on every target (Rust never contracts to a
/// fused multiply-add), so the same bits (`stall_advance_versions_agree_bitwise`).
#[multiversion::multiversion(targets("x86_64+avx2+fma"))]
fn advance_stall_dispatched(
    rotor: &Rotor,
    src: &RotorState,
    dst: &mut RotorState,
    dt: f64,
    ws: &mut Workspace,
    same_inputs: bool,
) {
    advance_stall_body(rotor, src, dst, dt, ws, same_inputs)
}

/// The body of [`Rotor::advance_stall`] (inlined into each version, and into the test's
/// baseline caller).
#[inline(always)]
fn advance_stall_body(
    rotor: &Rotor,
    src: &RotorState,
    dst: &mut RotorState,
    dt: f64,
    ws: &mut Workspace,
    same_inputs: bool,
) {
    // The deficiency history: the previous step's with the same inputs, none otherwise; the
    // first pass below replaces it by this step's.
    let h = &mut dst.history;
    h.deficiency.clear();
    if same_inputs {
        h.deficiency.extend_from_slice(&src.history.deficiency);
    }
    // Each stall-layer array at its length in `src` (no-ops once `dst` has been stepped into).
    dst.stall.resize(src.stall.len(), 0.0);
    dst.events.resize(src.events.len(), StallEvents::default());
    dst.vortex.resize(src.vortex.len(), 0.0);
    dst.lev.resize(src.lev.len(), 0.0);
    let Some(p0) = &rotor.params.stall else {
        // No stall layer: the arrays carry over (empty but for a state built by hand).
        dst.stall.copy_from_slice(&src.stall);
        dst.events.copy_from_slice(&src.events);
        dst.vortex.copy_from_slice(&src.vortex);
        dst.lev.copy_from_slice(&src.lev);
        return;
    };
    let c = &ws.lanes.record;
    let n = c.speed.len();
    // The columns at length n (no bounds check per read below).
    let (active, speed) = (&c.stall_active[..n], &c.speed[..n]);
    let (def_l, def_m) = (&c.def_l[..n], &c.def_m[..n]);
    let (alpha_eff_col, alpha_ss_col, slow_down_col) =
        (&c.alpha_eff[..n], &c.alpha_ss[..n], &c.slow_down[..n]);
    let batch = &mut ws.stall_batch;
    let (moves, mid_col) = (&mut batch.moves[..n], &mut batch.mid[..n]);
    let primary = &mut batch.primary;
    let (r_col, a_col, h_col) = (
        &mut primary.r[..n],
        &mut primary.a[..n],
        &mut primary.h[..n],
    );
    let pulse = &mut batch.pulse;
    let (pulse_r, pulse_a, pulse_h) = (&mut pulse.r[..n], &mut pulse.a[..n], &mut pulse.h[..n]);
    let (pulse_section, pulse_force) = (&mut batch.pulse_section[..n], &mut batch.pulse_force[..n]);
    let rate_col = &mut batch.rate[..n];
    let mut n_pulse = 0;
    let h0 = &src.history;
    let h = &mut dst.history;
    let extrapolate = h0.valid && h.deficiency.len() == n && h0.dt > 0.0;
    let ratio = if extrapolate { 0.5 * dt / h0.dt } else { 0.0 };
    h.deficiency.resize(n, Deficiency::default());
    // First pass, branch-free over all sections (`stall_passes::primary_requests`,
    // vectorised): the deficiency history, the mid-step deficiency, the distance step, the
    // rate of α_eff and the lift/moment pair's request; the events' last α_eff and reverse
    // flag gathered into columns for it first.
    let (last_alpha, reverse) = (&mut batch.last_alpha[..n], &mut batch.reverse[..n]);
    for ((l, r), ev) in last_alpha
        .iter_mut()
        .zip(reverse.iter_mut())
        .zip(&src.events[..n])
    {
        (*l, *r) = (ev.last_alpha, ev.reverse);
    }
    // The rate of α_eff over the last step, for the events: across an input change (the
    // master's zero-order hold) α_eff jumps at the communication point, and that jump over the
    // step's Δσ is no pitch rate of the motion (it would grow as the step shrinks, and the
    // vortex and pulse strengths with it): the rate is then that of α_eff with the inputs
    // before the change, evaluated at this step's start.
    let motion_alpha = if !same_inputs && batch.before_change_valid {
        &batch.alpha_before_change[..n]
    } else {
        alpha_eff_col
    };
    let inputs = stall_passes::RequestInputs {
        def_l,
        def_m,
        speed,
        alpha_eff: motion_alpha,
        last_alpha,
        slow_down: slow_down_col,
        active,
        reverse,
    };
    let mut outputs = stall_passes::RequestOutputs {
        prev: &mut h.deficiency[..n],
        mid: mid_col,
        rate: rate_col,
        r: r_col,
        a: a_col,
        h: h_col,
        moves,
        offset_l: &mut batch.offset_l[..n],
        offset_m: &mut batch.offset_m[..n],
    };
    if rotor.section_stall.is_empty() {
        let b = &rotor.semichord[..n];
        stall_passes::primary_requests(p0, b, dt, ratio, &inputs, &mut outputs);
    } else {
        rotor.primary_requests_by_set(dt, ratio, &inputs, &mut outputs);
    }
    // Second pass, section by section: events, restarts, the pulse window and the
    // leading-edge vortex. The sections' own states walked alongside the columns (no index
    // arithmetic and bounds check per access); the leading-edge-vortex states only when the
    // model has them.
    // Each section's states copied from `src` as the walk reaches it (in the cache lines it
    // reads anyway), then moved in `dst`.
    let has_lev = !src.lev.is_empty();
    let mut lev = dst
        .lev
        .chunks_exact_mut(N_LEV)
        .zip(src.lev.chunks_exact(N_LEV));
    let sections = dst.stall[..n * N_STALL]
        .chunks_exact_mut(N_STALL)
        .zip(src.stall[..n * N_STALL].chunks_exact(N_STALL))
        .zip(dst.events[..n].iter_mut().zip(&src.events[..n]));
    for (i, ((xs, xs0), (ev, ev0))) in sections.enumerate() {
        xs.copy_from_slice(xs0);
        *ev = *ev0;
        let p = rotor.stall_at(i, p0);
        let xl = if has_lev {
            lev.next().map(|(xl, xl0)| {
                xl.copy_from_slice(xl0);
                xl
            })
        } else {
            None
        };
        let alpha_eff = alpha_eff_col[i];
        if !active[i] {
            ev.reverse = true;
            continue;
        }
        if ev.reverse {
            let deficiency = Deficiency {
                lift: def_l[i],
                moment: def_m[i],
            };
            p.quasi_static_state(deficiency, 1.0, xs);
            if let Some(xl) = xl {
                p.lev_rest(xl);
            }
            ev.reverse = false;
            ev.last_alpha = alpha_eff;
            continue;
        }
        let (alpha_ss, slow_down) = (alpha_ss_col[i], slow_down_col[i]);
        // The rate of the motion over the last step (first pass; across an input change
        // without the jump). Where no evaluation before the change exists (a first step) the
        // rate of the step before.
        let dsigma = h_col[i];
        let rate = if same_inputs || batch.before_change_valid {
            rate_col[i]
        } else {
            ev.last_rate
        };
        // Events at the start of the step, with an upward crossing of α_ss located inside
        // the last step by linear interpolation of the motion's α_eff (second order in the
        // step, like the rest; a crossing made by an input jump is at the communication
        // point itself); the pulse clock counts semichords travelled by this section.
        let clock = ev.pulse_clock;
        let moved = motion_alpha[i];
        let tau_cross = if rate > 0.0 && alpha_eff >= alpha_ss && ev.last_alpha < alpha_ss {
            clock - ((moved - alpha_ss).max(0.0) / rate).clamp(0.0, dsigma)
        } else {
            clock
        };
        ev.last_rate = rate;
        ev.last_alpha = alpha_eff;
        let armed = ev.armed;
        p.update_events_at(ev, clock, tau_cross, alpha_eff, rate, alpha_ss);
        // The filters over [t, t + dt], with the pulse window's mean over the step: the
        // transitions of the lift/moment pair (shared, requested in the first pass) and of
        // the pulse filter if it moves (the pulse state is not touched by the pair, so the
        // test can come first).
        let f_s = p.pulse_mean(ev, clock, dsigma);
        if p.pulse_moves(xs, f_s) {
            // n_pulse ≤ i < n: within the columns.
            (pulse_r[n_pulse], pulse_a[n_pulse]) = p.pulse_rates(slow_down);
            pulse_h[n_pulse] = dsigma;
            pulse_section[n_pulse] = i;
            pulse_force[n_pulse] = f_s;
            n_pulse += 1;
        }
        if let Some(xl) = xl {
            // A leading-edge vortex starts at the upward stall crossing (the event that
            // disarms), with the pitch rate recorded there, as in the section model.
            // It forms from the crossing located inside the last step, not from this step's
            // start: advanced over the distance since the crossing first, so that its timing
            // does not depend on the step.
            // Its forcing gathers as the excess of α_eff over α_ss grows (none for a crossing
            // that only just happens, and the same whichever step sees the crossing first: the
            // loads are continuous where it appears or moves from one step to the next).
            let excess = alpha_eff - alpha_ss;
            if armed && !ev.armed {
                p.lev_start(xl, ev, excess, rate);
                p.lev_advance_exact(xl, clock - tau_cross, slow_down);
            }
            // At rest with no vortex over the chord the advance is the identity (it returns at
            // once): tested here, so that the call is not made for every section and step
            // (some 30 instructions a section, callgrind).
            let at_rest = xl[2] >= p.lev_length && xl[0] == 0.0 && xl[1] == 0.0;
            if !at_rest {
                p.lev_grow(xl, ev, excess, rate);
                p.lev_advance_exact(xl, dsigma, slow_down);
            }
        }
        ev.pulse_clock += dsigma;
    }
    primary.solve(n);
    pulse.solve(n_pulse);
    // Each moving lift/moment pair by its transition, walking the columns side by side.
    let [m0, m1, m2, m3] = primary.entries(n);
    let (offset_l, offset_m) = (&batch.offset_l[..n], &batch.offset_m[..n]);
    let stall = &mut dst.stall[..n * N_STALL];
    for i in 0..n {
        if moves[i] {
            let xs = &mut stall[i * N_STALL..(i + 1) * N_STALL];
            let offsets = (offset_l[i], offset_m[i]);
            let t = Transition([m0[i], m1[i], m2[i], m3[i]]);
            rotor
                .stall_at(i, p0)
                .apply_primary_offsets(xs, mid_col[i], offsets, &t);
        }
    }
    for k in 0..n_pulse {
        let i = batch.pulse_section[k];
        let xs = &mut dst.stall[i * N_STALL..(i + 1) * N_STALL];
        rotor
            .stall_at(i, p0)
            .apply_pulse(xs, batch.pulse_force[k], &pulse.transition(k));
    }
    if !src.vortex.is_empty() {
        rotor.convect_vortex(p0, &src.vortex, dst, dt, ws);
    }
}

impl Rotor {
    /// Radial coupling `Convect` (rotor-inflow.md §4.3, a reconstruction): the stall-vortex lift
    /// g of each segment obeys ∂g/∂t + U_R ∂g/∂r = (Γ_s − g)/T_v, i.e. it relaxes to the
    /// segment's own secondary-stall lift Γ_s with the vortex time T_v = b/(ω_s U) of the pulse
    /// filter and is carried spanwise by the radial flow U_R. Discretised upwind on the segment
    /// grid and advanced exactly over the step with the upwind value already updated (sweeping
    /// from the upwind end, an implicit upwind scheme): stable for any step. At the upwind end no
    /// vortex enters from outside the blade. Sections out of the stall layer (reverse flow, low
    /// speed) carry g = Γ_s.
    ///
    /// The rates and their exponentials e^{−rate·dt} do not depend on g: they are computed for
    /// all sections first (the exps in one vectorised loop, `stall_batch::exp_batch`), then the
    /// upwind sweep runs. Inlined into the stall advance (compiled per instruction set).
    #[inline(always)]
    /// From the vortex lifts `vortex0` of the step's start into `state.vortex` (every section
    /// written), with the sources Γ_s of `state`'s filters already advanced.
    pub(super) fn convect_vortex(
        &self,
        p: &StallParams,
        vortex0: &[f64],
        state: &mut RotorState,
        dt: f64,
        ws: &mut Workspace,
    ) {
        let g = &self.params.geometry;
        let (nq, nk) = (g.n_blades, g.n_segments);
        let c = &ws.lanes.record;
        let n = c.speed.len();
        let batch = &mut ws.stall_batch;
        let (decay, carry) = (&mut batch.decay[..n], &mut batch.carry[..n]);
        let (exp_arg, exp_val) = (&mut batch.exp_arg[..n], &mut batch.exp_val[..n]);
        stall_passes::convection_rates(
            &stall_passes::ConvectionInputs {
                pulse_omega: p.pulse_omega,
                pulse_omega_sections: &self.pulse_omega,
                b: &self.semichord[..n],
                dt,
                dr: &self.segments.dr[..nk],
                active: &c.stall_active[..n],
                speed: &c.speed[..n],
                slow_down: &c.slow_down[..n],
                ur: &c.ur[..n],
            },
            nq,
            decay,
            carry,
            exp_arg,
        );
        stall_batch::exp_batch(exp_arg, exp_val);
        // Exactly over the step with g_up held, g ← g_eq + (g − g_eq) E, E = e^{−(decay+carry)dt},
        // g_eq = (decay Γ_s + carry g_up)/(decay + carry): affine in g_up, g ← C + D g_up, with
        // C and D computed here for every section (`stall_passes::convection_affine`, a loop over
        // columns that vectorises), so that the sweep below is one multiply-add per segment — it
        // is a chain, each segment waiting for its upwind neighbour. Out of the stall layer
        // C = Γ_s, D = 0. The sources Γ_s gathered into a column first (they are every sixth
        // filter state).
        let source = &mut batch.gamma_s[..n];
        for (s, xs) in source.iter_mut().zip(state.stall.chunks_exact(N_STALL)) {
            *s = xs[4];
        }
        let (affine_c, affine_d) = (&mut batch.affine_c[..n], &mut batch.affine_d[..n]);
        let (decay, carry, exp_val) = (&decay[..n], &carry[..n], &exp_val[..n]);
        let (active, source) = (&c.stall_active[..n], &source[..n]);
        stall_passes::convection_affine(
            [decay, carry, exp_val, source, &vortex0[..n]],
            active,
            affine_c,
            affine_d,
        );
        // Four blades swept side by side, a segment of each in turn, so that their chains
        // overlap. Each blade from its upwind end: segment 0 (root) where the radial flow is
        // outboard (U_R ≥ 0 at the root), else segment K − 1.
        const SIDE_BY_SIDE: usize = 4;
        let vortex = &mut state.vortex[..n];
        for q0 in (0..nq).step_by(SIDE_BY_SIDE) {
            let nb = (nq - q0).min(SIDE_BY_SIDE);
            let mut inward = [false; SIDE_BY_SIDE];
            let mut g = [0.0f64; SIDE_BY_SIDE];
            for b in 0..nb {
                let root = (q0 + b) * nk;
                // Written so that a NaN radial flow counts as inward (the sweep then starts at
                // the tip, as for any U_R < 0).
                let outward = c.ur[root] >= 0.0;
                inward[b] = !outward;
                let i = if inward[b] { root + nk - 1 } else { root };
                // No vortex enters at the upwind end: there g_up = Γ_s of the segment.
                g[b] = affine_c[i] + affine_d[i] * source[i];
                vortex[i] = g[b];
            }
            for step in 1..nk {
                for b in 0..nb {
                    let k = if inward[b] { nk - 1 - step } else { step };
                    let i = (q0 + b) * nk + k;
                    g[b] = affine_c[i] + affine_d[i] * g[b];
                    vortex[i] = g[b];
                }
            }
        }
    }
}

/// The stall layer's angles at a section in forward flow at full speed (airloads-2d.md §5):
/// the ¾-chord angle α_eff = α + b θ̇/U (pitch axis at c/4, blended at low speed), the look-up
/// angle shifted by the hysteresis latch, the table angle stretched by the sweep, the static
/// stall angle at this Mach number and sweep and the filters' sweep slow-down.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct StallAngles {
    pub(super) a_eff: f64,
    pub(super) look: f64,
    /// The angle at which the table is read: α_0 + (look − α_0)/stretch.
    pub(super) table: f64,
    pub(super) alpha_ss: f64,
    pub(super) slow_down: f64,
}

/// [`StallAngles`] of one section (a lane of the kernel: no branches but selects). `inv_speed` =
/// 1/max(U, U_min), `wb` = low-speed blend × semichord, `hysteresis` the latch's look-up shift, `sweep` whether radial coupling
/// (and so the sweep stretch, §2.3) is on, (α_0, α_ss) the table's at this Mach number, `mach`
/// the local Mach number (for the Mach hooks).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(super) fn stall_angles(
    p: &StallParams,
    sweep: bool,
    alpha: f64,
    theta_dot: f64,
    inv_speed: f64,
    ut: f64,
    ur: f64,
    wb: f64,
    hysteresis: f64,
    alpha0: f64,
    alpha_stall: f64,
    mach: f64,
) -> StallAngles {
    let a_eff = alpha + wb * theta_dot * inv_speed;
    let look = a_eff + hysteresis;
    // 1/cos Λ = √(U_T² + U_R²)/|U_T| (Λ = atan2(U_R, |U_T|), §2.3): one division.
    let sec_sweep = (ut * ut + ur * ur).sqrt() / ut.abs();
    let (stretch, delay) = if sweep {
        p.sweep_factors_sec(sec_sweep)
    } else {
        (1.0, 1.0)
    };
    // The Mach hooks at the section's local Mach number (exactly 1 when they are off): the
    // stretch moves only the stall onset of the events (α_ss), not the table, so the
    // quasi-static loads stay the static table at every Mach number.
    let (ms, md) = p.mach_factors(mach);
    StallAngles {
        a_eff,
        look,
        table: alpha0 + (look - alpha0) / stretch,
        alpha_ss: alpha0 + (alpha_stall - alpha0) * (stretch * ms),
        slow_down: delay * md,
    }
}

/// The stall layer's coefficients at one section (airloads-2d.md §5, a lane of the kernel):
/// C_L = C_L,att − Γ_L − Γ_s with C_L,att = 2π f_L(α − α_0) + the unsteady terms, C_M = C_M0 +
/// ΔC_M − Γ_M − κ_Ms Γ_s, C_D from the table at the look-up angle; and the static deficiencies
/// there. `held` = the section's filter states (Γ_L, Γ_M, Γ_s); a section just back from reverse
/// flow or the low-speed zone (`reverse`) restarts its filters quasi-static at the next stall
/// update (advance_stall), so until then it uses the quasi-static state it is about to get (and
/// no convected vortex).
/// `vortex` = the convected vortex lift (radial coupling `Convect`), which replaces the section's
/// own secondary-stall lift; `lev` = the leading-edge vortex's (ΔC_L, ΔC_M), already in the
/// losses' sign convention (C_L += Γ_v, C_M −= x_cp Γ_v).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(super) fn stall_coefficients(
    p: &StallParams,
    f_l: f64,
    alpha: f64,
    alpha0: f64,
    cm0: f64,
    look: f64,
    table: Coeffs,
    (d_cl, d_cm): (f64, f64),
    held: [f64; 3],
    reverse: bool,
    vortex: Option<f64>,
    (lev_l, lev_m): (f64, f64),
) -> (Coeffs, Deficiency) {
    let def = Deficiency {
        lift: 2.0 * PI * f_l * (look - alpha0) - table.cl,
        moment: cm0 - table.cm,
    };
    let fresh = p.quasi_static_outputs(def);
    let (gl, gm, gs) = if reverse {
        fresh
    } else {
        let (gl, gm) = p.held_outputs(held[0], held[1], def);
        (gl, gm, vortex.unwrap_or(held[2]))
    };
    let (loss_l, loss_m) = p.losses_from(gl, gm, gs);
    let c = Coeffs {
        cl: 2.0 * PI * f_l * (alpha - alpha0) + d_cl - loss_l + lev_l,
        cd: table.cd,
        cm: cm0 + d_cm - loss_m + lev_m,
    };
    (c, def)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::airfoil::AirfoilTable;
    use crate::rotor::inflow::{InflowModel, PetersHe};
    use crate::rotor::{RotorInputs, RotorParams};

    /// The stall advance's dispatched version (AVX2 where the CPU has it) and its baseline body
    /// (this test's own target features) give the same bits: every operation is the same IEEE
    /// operation. Over a revolution and a half of the high-thrust pitch law with the section
    /// stall parameters (secondary pulse, leading-edge vortex, convected vortex), where
    /// sections cross into stall, pulse, restart out of reverse flow and leave the layer.
    #[test]
    fn stall_advance_versions_agree_bitwise() {
        let t =
            AirfoilTable::from_str("naca0012.csv", include_str!("../../resources/naca0012.csv"))
                .unwrap();
        let mut p = RotorParams::nasa_langley(4, 20);
        p.inflow = InflowModel::PetersHe(PetersHe::new(4));
        p.stall = Some(
            serde_json::from_str(include_str!("../../resources/naca0012_stall.json")).unwrap(),
        );
        let rotor = Rotor::new(p, t);
        let inp = RotorInputs::high_thrust_pitch_law();
        let mut ws = rotor.workspace();
        let mut st = rotor.initial_state(&inp, 0.0, &mut ws);
        let dt = 2.0 * PI / inp.omega / 90.0;
        let (mut pulses, mut restarts) = (false, false);
        for _ in 0..135 {
            rotor.evaluate(&inp, &st, &mut ws, false);
            let (mut sa, mut wa) = (RotorState::default(), ws.clone());
            let (mut sb, mut wb) = (RotorState::default(), ws.clone());
            advance_stall_dispatched(&rotor, &st, &mut sa, dt, &mut wa, true);
            advance_stall_body(&rotor, &st, &mut sb, dt, &mut wb, true);
            // Only the stall layer's states are the advance's (x and the rest are the step's).
            let stall_part = |s: &RotorState| {
                (
                    s.stall.clone(),
                    s.events.clone(),
                    s.vortex.clone(),
                    s.lev.clone(),
                    s.history.deficiency.clone(),
                )
            };
            // Debug prints each f64 in its shortest round-trip form: equal strings, equal bits.
            assert_eq!(
                format!("{:?}", stall_part(&sa)),
                format!("{:?}", stall_part(&sb)),
                "t = {}",
                st.time
            );
            pulses |= sa.events.iter().any(|e| e.pulses > 0);
            restarts |= st
                .events
                .iter()
                .zip(&sa.events)
                .any(|(a, b)| a.reverse && !b.reverse);
            rotor.advance(&inp, &mut st, dt, &mut ws).unwrap();
        }
        assert!(pulses, "no secondary pulse");
        assert!(restarts, "no restart out of reverse flow");
        assert!(st.lev.iter().any(|&v| v != 0.0), "no leading-edge vortex");
        assert!(st.vortex.iter().any(|&v| v != 0.0), "no convected vortex");
    }
}
