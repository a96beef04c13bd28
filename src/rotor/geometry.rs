//! Blade geometry: segments (centre radius r_j, width dr_j), chord and linear twist
//! (rotor-inflow.md §2.1, §6).

use serde::{Deserialize, Serialize};

/// Reference station of the collective and the zero of the twist law (NASA convention).
pub const R_REF: f64 = 0.75;

/// Rotor geometry parameters (SI; `root_cutout` as a fraction of the radius).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GeometryParams {
    pub n_blades: usize,
    pub n_segments: usize,
    /// Rotor radius R (m).
    pub radius: f64,
    /// Constant blade chord c (m).
    pub chord: f64,
    /// Root cutout r̄_0 = r_0/R (–): the aerodynamic blade starts there.
    pub root_cutout: f64,
    /// Linear twist θ_tw (rad per unit r̄): θ_tw(r̄) = twist·(r̄ − 0.75), tip minus hub-centre value.
    pub twist: f64,
}

impl GeometryParams {
    /// The NASA Langley 4-bladed laser-velocimeter rotor (rotor-inflow.md §6.2).
    pub fn nasa_langley(n_blades: usize, n_segments: usize) -> Self {
        GeometryParams {
            n_blades,
            n_segments,
            radius: 0.860552,
            chord: 0.06604,
            root_cutout: 0.2,
            twist: (-8.0f64).to_radians(),
        }
    }

    /// Solidity σ = Q c /(π R).
    pub fn solidity(&self) -> f64 {
        self.n_blades as f64 * self.chord / (std::f64::consts::PI * self.radius)
    }
}

/// Precomputed segment stations: equal widths from the root cutout to the tip.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Segments {
    /// Segment centre radius r_j (m).
    pub r: Vec<f64>,
    /// Segment width dr_j (m).
    pub dr: Vec<f64>,
    /// r̄_j = r_j / R.
    pub rbar: Vec<f64>,
    /// Built-in twist at the segment centre, θ_tw(r̄_j) (rad).
    pub twist: Vec<f64>,
}

impl Segments {
    pub fn new(g: &GeometryParams) -> Segments {
        let n = g.n_segments;
        let w = (1.0 - g.root_cutout) / n as f64;
        let rbar: Vec<f64> = (0..n)
            .map(|j| g.root_cutout + (j as f64 + 0.5) * w)
            .collect();
        Segments {
            r: rbar.iter().map(|x| x * g.radius).collect(),
            dr: vec![w * g.radius; n],
            twist: rbar.iter().map(|x| g.twist * (x - R_REF)).collect(),
            rbar,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn segments_cover_the_blade_exactly() {
        let g = GeometryParams::nasa_langley(4, 10);
        let s = Segments::new(&g);
        let span: f64 = s.dr.iter().sum();
        assert!((span - g.radius * (1.0 - g.root_cutout)).abs() < 1e-14);
        assert!((s.r[0] - s.dr[0] / 2.0 - g.root_cutout * g.radius).abs() < 1e-14);
        assert!((s.r[9] + s.dr[9] / 2.0 - g.radius).abs() < 1e-14);
        // Twist is zero at 0.75 R and −8°·(r̄ − 0.75) elsewhere.
        for (t, x) in s.twist.iter().zip(&s.rbar) {
            assert!((t - (-8f64).to_radians() * (x - 0.75)).abs() < 1e-15);
        }
        // Segment 7 of 10 is centred at r̄ = 0.2 + 6.5·0.08 = 0.72.
        assert!((s.rbar[6] - 0.72).abs() < 1e-12);
        assert!((g.solidity() - 0.0977).abs() < 1e-4);
    }
}
