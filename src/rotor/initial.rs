//! The initial state (rotor-inflow.md §4.2): the steady inflow of the revolution-averaged loads
//! by bisection on the momentum balance, the fixed point of the Pitt–Peters / Peters–He steady
//! solution, the coning angle of hinged blades and the stall filters at their quasi-static
//! values.

use super::inflow::{self, mass_flow, InflowModel};
use super::kernel::eval_sections;
use super::kinematics::RotorInputs;
use super::loads::RotorTotals;
use super::model::Rotor;
use super::params::RadialCoupling;
use super::state::{History, RotorState, StallView};
use super::workspace::Workspace;
use crate::section::stall::{StallEvents, N_LEV, N_STALL};
use std::f64::consts::PI;

impl Rotor {
    /// Azimuth-averaged steady forcing target of the inflow states at `x` (initialisation).
    pub(super) fn steady_target(
        &self,
        inp: &RotorInputs,
        x: &[f64],
        ws: &mut Workspace,
        out: &mut [f64],
    ) {
        const N_PSI: usize = 24;
        let q = self.params.geometry.n_blades as f64;
        let l = self.layout;
        let p = &self.params;
        let r = p.geometry.radius;
        let mut xx = x.to_vec();
        let n = l.n_inflow;
        let mut acc = vec![0.0; n.max(3)];
        let mut tau = vec![0.0; n];
        for i in 0..N_PSI {
            xx[l.azimuth] = 2.0 * PI / q * i as f64 / N_PSI as f64;
            let t = self.quasi_static(inp, &xx, ws);
            match &p.inflow {
                InflowModel::PetersHe(_) => {
                    self.ph_forcing(&ws.lanes.blade_trig, &ws.lanes.record.f_normal, &mut tau);
                    for k in 0..n {
                        acc[k] += tau[k] / N_PSI as f64;
                    }
                }
                _ => {
                    let a = p.rho * PI * r.powi(3);
                    acc[0] += t.thrust / a / N_PSI as f64;
                    acc[1] += t.hub_roll / (a * r) / N_PSI as f64;
                    acc[2] += -t.hub_pitch / (a * r) / N_PSI as f64;
                }
            }
        }
        let si = &x[l.inflow..l.inflow + n];
        let mf = mass_flow(
            inp.v_inplane(),
            inp.v_through(),
            p.inflow.mean(si),
            self.tip_speed(inp),
        );
        match &p.inflow {
            InflowModel::Uniform(_) => out[0] = si[0],
            InflowModel::PittPeters(pp) => {
                pp.steady(&[acc[0], acc[1], acc[2]], mf.vt, mf.v, mf.x, r, out)
            }
            InflowModel::PetersHe(ph) => ph.steady(&acc, mf.vt, mf.v, mf.x, r, out),
        }
    }

    /// The sections at state `x` without the stall layer (the table with the attached-flow
    /// terms), for the initial-state solves; the rotor totals.
    fn quasi_static(&self, inp: &RotorInputs, x: &[f64], ws: &mut Workspace) -> RotorTotals {
        eval_sections(
            self,
            inp,
            x,
            StallView::NONE,
            &ws.elastic,
            &mut ws.sections,
            &mut ws.lanes,
        )
    }

    /// Revolution-averaged thrust at a frozen mean inflow `v` (m/s), starting azimuth `psi0`.
    pub(super) fn mean_thrust(
        &self,
        inp: &RotorInputs,
        v: f64,
        psi0: f64,
        ws: &mut Workspace,
    ) -> f64 {
        const N_PSI: usize = 24;
        let q = self.params.geometry.n_blades as f64;
        let mut x = vec![0.0; self.layout.len];
        let mut sum = 0.0;
        for i in 0..N_PSI {
            x[self.layout.azimuth] = psi0 + 2.0 * PI / q * i as f64 / N_PSI as f64;
            self.params
                .inflow
                .uniform_states(v, &mut x[self.layout.inflow..]);
            sum += self.quasi_static(inp, &x, ws).thrust;
        }
        sum / N_PSI as f64
    }

    /// The initial state: azimuth 0 and the steady inflow of the revolution-averaged loads
    /// (rotor-inflow.md §4.2), found by bisection on the momentum balance
    /// T̄(v)/(ρπR³) = 2 V_T(v) v / R.
    pub fn initial_state(&self, inp: &RotorInputs, time: f64, ws: &mut Workspace) -> RotorState {
        // The solves below overwrite `ws.sections` with trial evaluations: whatever the cache
        // key says, the sections no longer belong to the state it names (a master that reads
        // outputs in initialization mode, re-sets a value and exits would otherwise read the
        // last trial's section loads).
        ws.key.valid = false;
        let mut x = vec![0.0; self.layout.len];
        let tip = self.tip_speed(inp);
        let p = &self.params;
        let r = p.geometry.radius;
        let g = |v: f64, ws: &mut Workspace| {
            let t = self.mean_thrust(inp, v, 0.0, ws);
            let (vt, _) =
                inflow::uniform::mass_flow_total(inp.v_inplane(), inp.v_through(), v, tip);
            t / (p.rho * PI * r.powi(3)) - 2.0 * vt * v / r
        };
        // Bracket the root, widening symmetrically about 0 up to the tip speed.
        let mut a = 0.02 * tip.max(1e-6);
        let (mut lo, mut hi) = (-a, a);
        let (mut glo, mut ghi) = (g(lo, ws), g(hi, ws));
        while glo.signum() == ghi.signum() && a < 2.0 * tip {
            a *= 2.0;
            lo = -a;
            hi = a;
            glo = g(lo, ws);
            ghi = g(hi, ws);
        }
        let v = if glo.signum() == ghi.signum() || !glo.is_finite() || !ghi.is_finite() {
            0.0
        } else {
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if hi - lo <= 1e-13 * tip.max(1.0) {
                    break;
                }
                let gm = g(mid, ws);
                if gm.signum() == glo.signum() {
                    lo = mid;
                    glo = gm;
                } else {
                    hi = mid;
                }
            }
            0.5 * (lo + hi)
        };
        self.params
            .inflow
            .uniform_states(v, &mut x[self.layout.inflow..]);
        // Pitt–Peters / Peters–He: under-relaxed fixed point on the steady solution with the
        // azimuth-averaged loads (rotor-inflow.md §3.5: 0.3 converges in ~40 iterations).
        if !matches!(self.params.inflow, InflowModel::Uniform(_)) {
            let n = self.layout.n_inflow;
            let mut target = vec![0.0; n];
            for _ in 0..120 {
                self.steady_target(inp, &x, ws, &mut target);
                let mut change: f64 = 0.0;
                for k in 0..n {
                    let xi = &mut x[self.layout.inflow + k];
                    let d = 0.3 * (target[k] - *xi);
                    change = change.max(d.abs());
                    *xi += d;
                }
                if !change.is_finite() || change < 1e-10 * tip.max(1.0) {
                    break;
                }
            }
            if x.iter().any(|v| !v.is_finite()) {
                self.params
                    .inflow
                    .uniform_states(v, &mut x[self.layout.inflow..]);
            }
        }
        if let Some(f) = &self.params.flap {
            // Flap: start at the coning angle of the azimuth-averaged flap moment,
            // β_0 = (M̄ + K_β β_p)/(I_b Ω² (1 + e S_β/I_b) + K_β) (β̈ = 0 in
            // `flap_acceleration`), no rate; the 1/rev flapping settles in a few revolutions
            // (aerodynamic damping γ/8 per radian).
            let mut m = 0.0;
            const N_PSI: usize = 24;
            let mut xx = x.clone();
            for k in 0..N_PSI {
                xx[self.layout.azimuth] = 2.0 * PI * k as f64 / N_PSI as f64;
                self.quasi_static(inp, &xx, ws);
                m += self.blade_flap_moment(&ws.lanes.record.f_normal, 0) / N_PSI as f64;
            }
            // β_0 makes `flap_acceleration` zero, β_0 = (M̄ + K_β β_p)/k (M̄/k to the bit
            // where the hub has no precone).
            let k = f.inertia * inp.omega * inp.omega * self.flap_stiffening() + f.spring;
            let precone = self.params.geometry.precone;
            let m = if precone != 0.0 {
                m + f.spring * precone
            } else {
                m
            };
            let beta0 = m / k;
            for q in 0..self.params.geometry.n_blades {
                x[self.layout.flap + 2 * q] = beta0;
            }
        }
        let mut st = RotorState {
            time,
            x,
            stall: Vec::new(),
            events: Vec::new(),
            history: History::default(),
            vortex: Vec::new(),
            lev: Vec::new(),
        };
        if let Some(p) = &self.params.stall {
            // Stall filters at their quasi-static values for the initial kinematics.
            let n = self.params.geometry.n_blades * self.params.geometry.n_segments;
            st.stall = vec![0.0; n * N_STALL];
            st.events = vec![StallEvents::default(); n];
            if self.params.radial_coupling == RadialCoupling::Convect && p.secondary_stall {
                st.vortex = vec![0.0; n];
            }
            if p.lev {
                // No vortex over any chord at the start.
                st.lev = vec![0.0; n * N_LEV];
                for i in 0..n {
                    self.stall_at(i, p)
                        .lev_rest(&mut st.lev[i * N_LEV..(i + 1) * N_LEV]);
                }
            }
            eval_sections(
                self,
                inp,
                &st.x,
                // The quasi-static start of the filters: no convected vortex yet.
                StallView {
                    vortex: &[],
                    ..st.stall_view()
                },
                &ws.elastic,
                &mut ws.sections,
                &mut ws.lanes,
            );
            for (i, s) in ws.sections.iter().enumerate() {
                let ev = &mut st.events[i];
                ev.last_alpha = s.alpha_eff;
                ev.reverse = !s.stall_active;
                if s.stall_active {
                    self.stall_at(i, p).quasi_static_state(
                        s.deficiency,
                        1.0,
                        &mut st.stall[i * N_STALL..(i + 1) * N_STALL],
                    );
                }
            }
        }
        st
    }
}
