//! The thread schedule of a multi-loop evaluation: the loops' simulations differ in cost by
//! an order of magnitude (the integrator's sub-step count goes as 1/k), and the threads of
//! [`Problem::evaluate_cases`] take them costliest first.

use super::{Case, Problem};

impl Case {
    /// Estimated RK4 sub-steps per output step plus one (the per-step work), the measure of
    /// a loop's simulation cost for the thread schedule: the integrator's sub-step count on
    /// the shed wake's rate (`oscillating::run`; the stall filters are rarely faster), with
    /// Δτ = 2π/(k · steps per cycle).
    pub fn integration_steps(&self, steps_per_cycle: usize) -> usize {
        let m = &self.motion;
        let dtau = 2.0 * std::f64::consts::PI / (m.k * steps_per_cycle.max(1) as f64);
        let rate =
            dtau * m.sweep.cos() * (1.0 + m.u_amp.abs()) * self.section.wake.spectral_radius();
        let sub = (rate / 0.5).ceil();
        if sub.is_finite() && sub >= 1.0 {
            sub.min(1e9) as usize + 1
        } else {
            2
        }
    }
}

impl Problem {
    /// The case indices, the costliest simulation first (see [`Case::integration_steps`]), so
    /// that the threads of [`Self::evaluate_cases`] end together whatever the order of the
    /// case file: of the ten McAlister loops' 88 units of [`Case::integration_steps`], the
    /// near-static frame 9210 (k 0.01) has 32; listed last, it would run alone on one of two
    /// cores after the other loops (60 units on the busier core); costliest first, 46.
    pub(super) fn longest_first(&self) -> Vec<usize> {
        let mut order: Vec<usize> = (0..self.cases.len()).collect();
        let cost: Vec<usize> = self
            .cases
            .iter()
            .map(|c| c.integration_steps(self.steps_per_cycle))
            .collect();
        // Stable: equal costs keep the file order.
        order.sort_by_key(|&i| std::cmp::Reverse(cost[i]));
        order
    }
}
