//! The sweep and Mach hooks (docs/model.md §3 "Sweep", "Mach hooks"; airloads-2d.md §6): the
//! stretch of the static stall angle and the slow-down of the stall filters.

use super::params::StallParams;

impl StallParams {
    /// Sweep factors (stall-angle stretch α_ss(Λ)/α_ss(0), filter slow-down f_d).
    #[inline]
    pub fn sweep_factors(&self, sweep: f64) -> (f64, f64) {
        if !self.sweep_hooks || sweep == 0.0 {
            return (1.0, 1.0);
        }
        self.sweep_factors_sec(1.0 / sweep.cos().abs())
    }

    /// [`Self::sweep_factors`] from 1/cos Λ (the rotor has it from the velocities, in one
    /// division, without trigonometry), with cos Λ floored at 10⁻³.
    #[inline]
    pub fn sweep_factors_sec(&self, sec_sweep: f64) -> (f64, f64) {
        if !self.sweep_hooks {
            return (1.0, 1.0);
        }
        let s = sec_sweep.min(1e3) - 1.0;
        (1.0 + self.k_sweep_stall * s, 1.0 + self.k_sweep_delay * s)
    }

    /// Mach-hook factors (stall-angle stretch, filter slow-down) at the local Mach number:
    /// 1 + k s with s = mach_hook_ref − M, M held inside [mach_hook_low, mach_hook_ref] (no
    /// branch; exactly (1, 1) with the hooks at 0, so older parameter files give the same bits).
    #[inline(always)]
    pub fn mach_factors(&self, mach: f64) -> (f64, f64) {
        let s = self.mach_hook_ref - mach.abs().max(self.mach_hook_low).min(self.mach_hook_ref);
        (1.0 + self.k_mach_stall * s, 1.0 + self.k_mach_delay * s)
    }

    /// The sweep factors of [`Self::sweep_factors`] times the Mach factors of
    /// [`Self::mach_factors`] at the local Mach number.
    #[inline]
    pub fn hook_factors(&self, sweep: f64, mach: f64) -> (f64, f64) {
        let (st, d) = self.sweep_factors(sweep);
        let (ms, md) = self.mach_factors(mach);
        (st * ms, d * md)
    }
}
