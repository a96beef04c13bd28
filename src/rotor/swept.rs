//! Swept sections in the kernel (independence principle, airloads-2d.md §6,
//! `src/section/sweep.rs`; docs/blades.md): the flow rotated into the normal plane of a swept
//! segment before φ and α, and the section forces rotated back after the loads. Only a blade with
//! a swept, offset or drooped segment runs these passes.

use super::fast_math;
use super::lanes::Lanes;
use super::model::Rotor;
use crate::section;

impl Rotor {
    /// The run's in-plane flow (U_T, U_R) rotated by each segment's geometric sweep Λ into its
    /// normal plane, U_T' = U_T cos Λ − U_R sin Λ, U_R' = U_R cos Λ + U_T sin Λ, so that the yaw
    /// angle atan2(U_R', U_T') is the flow's plus Λ; the section's speed and φ (α follows) are
    /// those of the normal plane; the Mach number stays that of the whole flow.
    #[inline(always)]
    // The lanes' columns and the segments' columns indexed in lockstep.
    #[allow(clippy::needless_range_loop)]
    pub(super) fn swept_flow_lanes(&self, run: std::ops::Range<usize>, l: &mut Lanes) {
        let m = run.len();
        let cs = &self.sweep_cs[run];
        for j in 0..m {
            let (c, s) = cs[j];
            let (ut, ur, up) = (l.ut[j], l.ur[j], l.up[j]);
            let ut_n = ut * c - ur * s;
            let speed = (ut_n * ut_n + up * up).sqrt();
            l.ut[j] = ut_n;
            l.ur[j] = ur * c + ut * s;
            l.speed[j] = speed;
            l.phi[j] = fast_math::atan2_lane(up, ut_n);
            l.phi_exact[j] = fast_math::atan2_lane_exact(up, ut_n);
            l.inv_speed[j] = 1.0 / speed.max(section::MIN_SPEED);
        }
    }

    /// A swept section's in-plane force lies in its normal plane: its tangential component
    /// f cos Λ opposes the blade's motion and f sin Λ points inboard; the pitching moment is
    /// taken about the pitch axis, the forces acting at the quarter chord x aft of it and d
    /// below it: m_pitch − x f_normal − d f_inplane (docs/blades.md, "Offsets"). The chord is
    /// the streamwise one and the loads are per unit radius, so the normal-plane chord c cos Λ
    /// and the swept length dr/cos Λ cancel.
    #[inline(always)]
    // The lanes' columns and the segments' columns indexed in lockstep.
    #[allow(clippy::needless_range_loop)]
    pub(super) fn swept_load_lanes(&self, j0: usize, m: usize, l: &mut Lanes) {
        let cs = &self.sweep_cs[j0..j0 + m];
        let x = &self.segments.sweep_offset[j0..j0 + m];
        let d = &self.segments.droop_offset[j0..j0 + m];
        for j in 0..m {
            let (c, s) = cs[j];
            let f = l.f_inplane[j];
            l.f_inplane[j] = f * c;
            l.f_radial[j] = -f * s;
            l.m_pitch[j] -= x[j] * l.f_normal[j] + d[j] * l.f_inplane[j];
        }
    }
}
