//! Fixed-step classical Runge–Kutta (RK4) over a flat state slice, allocation-free: the caller
//! owns the stage buffers.

/// Stage buffers for [`rk4_step`], sized once for a state of length n.
#[derive(Debug, Clone, Default)]
pub struct Rk4Buffers {
    k: [Vec<f64>; 4],
    tmp: Vec<f64>,
}

impl Rk4Buffers {
    pub fn new(n: usize) -> Self {
        Rk4Buffers {
            k: [vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]],
            tmp: vec![0.0; n],
        }
    }
}

/// One RK4 step of dx/dt = f(t, x) from t to t + dt, in place. `f(t, x, dx)` writes dx.
pub fn rk4_step<F>(x: &mut [f64], t: f64, dt: f64, buf: &mut Rk4Buffers, mut f: F)
where
    F: FnMut(f64, &[f64], &mut [f64]),
{
    let n = x.len();
    let [k1, k2, k3, k4] = &mut buf.k;
    let tmp = &mut buf.tmp;
    f(t, x, k1);
    for i in 0..n {
        tmp[i] = x[i] + 0.5 * dt * k1[i];
    }
    f(t + 0.5 * dt, tmp, k2);
    for i in 0..n {
        tmp[i] = x[i] + 0.5 * dt * k2[i];
    }
    f(t + 0.5 * dt, tmp, k3);
    for i in 0..n {
        tmp[i] = x[i] + dt * k3[i];
    }
    f(t + dt, tmp, k4);
    for i in 0..n {
        x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Oracle: x' = −x has x(1) = e^{−1}; RK4's global error is O(dt⁴) — halving dt must cut
    /// it by about 16.
    #[test]
    fn fourth_order_convergence() {
        let err = |n: usize| {
            let mut x = [1.0];
            let mut b = Rk4Buffers::new(1);
            let dt = 1.0 / n as f64;
            for i in 0..n {
                rk4_step(&mut x, i as f64 * dt, dt, &mut b, |_, x, dx| dx[0] = -x[0]);
            }
            (x[0] - (-1.0f64).exp()).abs()
        };
        let ratio = err(10) / err(20);
        assert!((ratio - 16.0).abs() < 1.0, "{ratio}");
    }
}
