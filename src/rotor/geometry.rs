//! Blade geometry: segments (centre radius r_j, width dr_j), chord and twist per segment, from
//! the scalar parameters (constant chord, linear twist; rotor-inflow.md §2.1, §6) or from a blade
//! definition ([`super::blade`]: stations interpolated to the segment centres).

use super::blade::{BladeDefinition, SegmentSpacing, MAX_OFFSET_SLOPE};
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
    /// How the segments divide the blade (default: equal widths).
    #[serde(default)]
    pub spacing: SegmentSpacing,
    /// Flap hinge offset e = e_h/R (–) of hinged blades: the blade outboard of the hinge flaps
    /// about it (docs/blades.md, "Hub geometry"); 0 = the hinge on the shaft. Must lie inboard of
    /// the aerodynamic blade (e < root cutout).
    #[serde(default)]
    pub hinge_offset: f64,
    /// Precone β_p (rad, up): the rigid blade's cone angle, the free angle of a hinged blade's
    /// flap spring; 0 = blades in the disk plane.
    #[serde(default)]
    pub precone: f64,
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
            spacing: SegmentSpacing::Uniform,
            hinge_offset: 0.0,
            precone: 0.0,
        }
    }

    /// Solidity σ = Q c /(π R).
    pub fn solidity(&self) -> f64 {
        self.n_blades as f64 * self.chord / (std::f64::consts::PI * self.radius)
    }
}

/// Precomputed segment stations from the root cutout to the tip.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Segments {
    /// Segment centre radius r_j (m).
    pub r: Vec<f64>,
    /// Segment width dr_j (m).
    pub dr: Vec<f64>,
    /// r̄_j = r_j / R.
    pub rbar: Vec<f64>,
    /// Built-in pitch at the segment centre relative to the collective's station 0.75 R,
    /// θ_tw(r̄_j) − θ_tw(0.75) (rad): the section's pitch is collective + twist + cyclic.
    pub twist: Vec<f64>,
    /// Chord at the segment centre (m).
    pub chord: Vec<f64>,
    /// Quarter chord aft of the pitch axis (m) and below it (m), at the segment centre.
    pub sweep_offset: Vec<f64>,
    pub droop_offset: Vec<f64>,
    /// Local sweep angle Λ = atan(dx/dr) of the quarter-chord line (rad, positive swept aft).
    pub sweep: Vec<f64>,
    /// The airfoil table and the stall set of each segment (indices into the blade's lists).
    pub airfoil: Vec<u32>,
    pub stall_set: Vec<u32>,
}

/// Segment centres and widths in r̄ for a blade from `root` to the tip.
fn spacing(root: f64, n: usize, s: SegmentSpacing) -> (Vec<f64>, Vec<f64>) {
    if s == SegmentSpacing::Uniform {
        let w = (1.0 - root) / n as f64;
        let c = (0..n).map(|j| root + (j as f64 + 0.5) * w).collect();
        return (c, vec![w; n]);
    }
    let edge = |i: usize| {
        let f = i as f64 / n as f64;
        match s {
            SegmentSpacing::EqualArea => (root * root + f * (1.0 - root * root)).sqrt(),
            _ => root + (1.0 - root) * (0.5 * std::f64::consts::PI * f).sin(),
        }
    };
    let e: Vec<f64> = (0..=n)
        .map(|i| if i == n { 1.0 } else { edge(i) })
        .collect();
    (
        e.windows(2).map(|w| 0.5 * (w[0] + w[1])).collect(),
        e.windows(2).map(|w| w[1] - w[0]).collect(),
    )
}

impl Segments {
    /// The rectangular blade of the scalar parameters: constant chord, linear twist.
    pub fn new(g: &GeometryParams) -> Segments {
        let n = g.n_segments;
        let (rbar, w) = spacing(g.root_cutout, n, g.spacing);
        Segments {
            r: rbar.iter().map(|x| x * g.radius).collect(),
            dr: w.iter().map(|w| w * g.radius).collect(),
            twist: rbar.iter().map(|x| g.twist * (x - R_REF)).collect(),
            rbar,
            chord: vec![g.chord; n],
            sweep_offset: vec![0.0; n],
            droop_offset: vec![0.0; n],
            sweep: vec![0.0; n],
            airfoil: vec![0; n],
            stall_set: vec![0; n],
        }
    }

    /// The segments of a blade definition: the blade from its first station to the tip (the
    /// file's root cutout wins over `g.root_cutout`, its chord and twist over `g.chord` and
    /// `g.twist`), chord, twist and offsets interpolated linearly to the segment centres, airfoil
    /// and stall set those of the nearest station (ties inboard), as AeroDyn assigns per node.
    pub fn from_blade(g: &GeometryParams, b: &BladeDefinition) -> Result<Segments, String> {
        let st = &b.stations;
        let ns = st.len();
        if ns < 2 {
            return Err(format!("{}: fewer than two stations", b.name));
        }
        let line = |i: usize| b.lines.get(i).copied().unwrap_or(0);
        for i in 0..ns - 1 {
            let span = (st[i + 1].r_r - st[i].r_r) * g.radius;
            for (col, d) in [
                ("sweep_offset", st[i + 1].sweep_offset - st[i].sweep_offset),
                ("droop_offset", st[i + 1].droop_offset - st[i].droop_offset),
            ] {
                if (d / span).abs() > MAX_OFFSET_SLOPE {
                    return Err(format!(
                        "{}: line {}, column '{col}': the offset changes by {d} m over the {span} m from line {}, a slope of {:.3} (more than {MAX_OFFSET_SLOPE}, a 45° sweep or droop: the kinematics of a straight blade with offsets no longer hold)",
                        b.name,
                        line(i + 1),
                        line(i),
                        d / span
                    ));
                }
            }
        }
        let n = g.n_segments;
        let (rbar, w) = spacing(st[0].r_r, n, g.spacing);
        // The interval [s_i, s_{i+1}] holding x (extrapolated at the ends).
        let interval = |x: f64| (0..ns - 1).rfind(|&i| st[i].r_r <= x).unwrap_or(0);
        let theta: Vec<f64> = st.iter().map(|s| s.twist_deg.to_radians()).collect();
        let slope = |i: usize| (theta[i + 1] - theta[i]) / (st[i + 1].r_r - st[i].r_r);
        let kref = interval(R_REF);
        let theta_ref = theta[kref] + slope(kref) * (R_REF - st[kref].r_r);
        let mut s = Segments {
            r: rbar.iter().map(|x| x * g.radius).collect(),
            dr: w.iter().map(|w| w * g.radius).collect(),
            rbar: rbar.clone(),
            twist: Vec::with_capacity(n),
            chord: Vec::with_capacity(n),
            sweep_offset: Vec::with_capacity(n),
            droop_offset: Vec::with_capacity(n),
            sweep: Vec::with_capacity(n),
            airfoil: Vec::with_capacity(n),
            stall_set: Vec::with_capacity(n),
        };
        for &x in &rbar {
            let i = interval(x);
            let (a, z) = (&st[i], &st[i + 1]);
            let t = (x - a.r_r) / (z.r_r - a.r_r);
            let lerp = |p: f64, q: f64| p + t * (q - p);
            // Within the interval of 0.75 R the twist relative to it is slope·(r̄ − 0.75), so
            // that a linear twist gives the parameter path's θ_tw (r̄ − 0.75) (the same bits
            // where the slope is).
            s.twist.push(if i == kref {
                slope(i) * (x - R_REF)
            } else {
                (theta[i] + slope(i) * (x - a.r_r)) - theta_ref
            });
            s.chord.push(lerp(a.chord, z.chord));
            s.sweep_offset.push(lerp(a.sweep_offset, z.sweep_offset));
            s.droop_offset.push(lerp(a.droop_offset, z.droop_offset));
            let span = (z.r_r - a.r_r) * g.radius;
            s.sweep
                .push(((z.sweep_offset - a.sweep_offset) / span).atan());
            let near = if x - a.r_r <= z.r_r - x { a } else { z };
            s.airfoil.push(near.airfoil as u32);
            s.stall_set.push(near.stall_params as u32);
        }
        Ok(s)
    }

    /// The blade's mean chord weighted by the segment widths (m).
    pub fn mean_chord(&self) -> f64 {
        let span: f64 = self.dr.iter().sum();
        self.chord
            .iter()
            .zip(&self.dr)
            .map(|(c, d)| c * d)
            .sum::<f64>()
            / span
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
