//! Per-station stall sets (a blade definition's `stall_params` column): each section's stall
//! parameters, one index per section where the blade has several sets (no search), and the
//! stall layer's per-lane angle and coefficient passes that the kernel runs with either one set
//! for every lane or each lane's own.

use super::lanes::Lanes;
use super::model::Rotor;
use super::stall_layer;
use super::stall_passes::{self, RequestInputs, RequestOutputs};
use crate::airfoil::Coeffs;
use crate::section::StallParams;

impl Rotor {
    /// The stall parameters of section i (q·K + j): its station's set where the blade has
    /// several, else `p` (the rotor's one set).
    #[inline(always)]
    pub(super) fn stall_at<'a>(&'a self, i: usize, p: &'a StallParams) -> &'a StallParams {
        if self.section_stall.is_empty() {
            p
        } else {
            &self.params.stall_sets[self.section_stall[i] as usize]
        }
    }

    /// The stall layer's angles at lane j with the set `p` and semichord `b`.
    #[inline(always)]
    pub(super) fn stall_angle_lane(
        &self,
        p: &StallParams,
        sweep: bool,
        b: f64,
        j: usize,
        l: &mut Lanes,
    ) {
        let a = stall_layer::stall_angles(
            p,
            sweep,
            l.alpha[j],
            l.theta_dot[j],
            l.inv_speed[j],
            l.ut[j],
            l.ur[j],
            l.blend[j] * b,
            l.hysteresis[j],
            l.alpha0[j],
            l.alpha_stall[j],
            l.mach[j],
        );
        l.table_angle[j] = if l.stall[j] { a.table } else { l.alpha[j] };
        l.a_eff[j] = a.a_eff;
        l.look[j] = a.look;
        l.alpha_ss[j] = a.alpha_ss;
        l.slow_down[j] = a.slow_down;
    }

    /// The stall layer's coefficients at lane j with the set `p`.
    #[inline(always)]
    pub(super) fn stall_coefficient_lane(
        p: &StallParams,
        with_vortex: bool,
        j: usize,
        l: &mut Lanes,
    ) {
        let (c, def) = stall_layer::stall_coefficients(
            p,
            l.f_l[j],
            l.alpha[j],
            l.alpha0[j],
            l.cm0[j],
            l.look[j],
            Coeffs {
                cl: l.table_cl[j],
                cd: l.table_cd[j],
                cm: l.table_cm[j],
            },
            (l.d_cl[j], l.d_cm[j]),
            [l.held_l[j], l.held_m[j], l.held_s[j]],
            l.reverse[j],
            with_vortex.then_some(l.vortex[j]),
            (l.lev_l[j], l.lev_m[j]),
        );
        let on = l.stall[j];
        l.def_l[j] = def.lift;
        l.def_m[j] = def.moment;
        l.cl[j] = if on { c.cl } else { l.cl[j] };
        l.cm[j] = if on { c.cm } else { l.cm[j] };
    }

    /// The stall advance's first pass ([`stall_passes::primary_requests`]) with each section's
    /// set: one call per run of consecutive sections that share a set (a blade's stations
    /// change set a few times), so that each run keeps the vectorised pass.
    pub(super) fn primary_requests_by_set(
        &self,
        dt: f64,
        ratio: f64,
        i: &RequestInputs,
        o: &mut RequestOutputs,
    ) {
        let n = i.def_l.len();
        let sets = &self.section_stall[..n];
        let mut a = 0;
        while a < n {
            let k = sets[a];
            let b = (a..n).find(|&c| sets[c] != k).unwrap_or(n);
            stall_passes::primary_requests(
                &self.params.stall_sets[k as usize],
                &self.semichord[a..b],
                dt,
                ratio,
                &i.at(a..b),
                &mut o.at(a..b),
            );
            a = b;
        }
    }
}
