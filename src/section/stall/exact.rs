//! The exact integrator of the stall filters (docs/model.md §3, §6): the transition matrix of a
//! linear second-order filter pair with constant coefficients over a step.

/// exp(M h)·(g, s) for g' = s, s' = −r g − a s (primes per unit σ), by Cayley–Hamilton.
#[inline]
pub fn exact_pair(g: f64, s: f64, r: f64, a: f64, h: f64) -> (f64, f64) {
    Transition::new(r, a, h).apply(g, s)
}

/// Half-width of the band of the discriminant μ² − r (μ = −a/2) inside which a filter pair is
/// taken as critically damped: there the trigonometric and hyperbolic forms divide by
/// w = √|μ² − r| → 0, and their limit c = 1, q = h is exact to O(|μ² − r| h²).
pub const CRITICAL_BAND: f64 = 1e-14;

/// The transition matrix exp(M h), M = [[0, 1], [−r, −a]], as 2 × 2 entries (row-major).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Transition(pub [f64; 4]);

impl Transition {
    /// No step (h = 0).
    pub const IDENTITY: Transition = Transition([1.0, 0.0, 0.0, 1.0]);

    /// exp(M h) with the libm exp and sin/cos (or sinh/cosh) of the damping case.
    #[inline]
    pub fn new(r: f64, a: f64, h: f64) -> Transition {
        if h == 0.0 {
            return Transition::IDENTITY;
        }
        let mu = -0.5 * a;
        let disc = mu * mu - r;
        let (c, q) = if disc > CRITICAL_BAND {
            let w = disc.sqrt();
            ((w * h).cosh(), (w * h).sinh() / w)
        } else if disc < -CRITICAL_BAND {
            let w = (-disc).sqrt();
            let (sn, cs) = (w * h).sin_cos();
            (cs, sn / w)
        } else {
            (1.0, h)
        };
        Transition::assemble(r, a, (mu * h).exp(), c, q)
    }

    /// Cayley–Hamilton: exp(M h) = e^{μh} [c I + q (M − μ I)], μ = −a/2, with e = e^{μh} and
    /// (c, q) = (cos wh, sin(wh)/w) (under-damped, w = √(r − μ²)), (cosh wh, sinh(wh)/w)
    /// (over-damped, w = √(μ² − r)) or (1, h) (critical). The one place of this algebra: the
    /// rotor's batched transitions (`rotor::stall_batch`) assemble their entries here too.
    #[inline(always)]
    pub fn assemble(r: f64, a: f64, e: f64, c: f64, q: f64) -> Transition {
        let mu = -0.5 * a;
        Transition([e * (c - q * mu), e * q, -e * q * r, e * (c + q * (-a - mu))])
    }

    /// exp(M h)·(g, s).
    #[inline]
    pub fn apply(&self, g: f64, s: f64) -> (f64, f64) {
        let m = &self.0;
        (m[0] * g + m[1] * s, m[2] * g + m[3] * s)
    }
}
