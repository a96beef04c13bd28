//! The kinematic state of one blade section as the section model sees it: velocities, pitch,
//! inflow angle, angle of attack and Mach number (rotor-inflow.md §2). Who computes it — the
//! rotor's blade-element kinematics, a prescribed 2-D motion — is not the section's business.

/// Kinematic state of one blade section (dimensional, SI).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SectionKinematics {
    /// Tangential velocity U_T (m/s), positive from leading to trailing edge (normal flow).
    pub ut: f64,
    /// Normal velocity U_P (m/s), positive down through the disk.
    pub up: f64,
    /// Radial velocity U_R (m/s), positive outboard.
    pub ur: f64,
    /// Resultant in the blade-normal plane, √(U_T² + U_P²) (m/s).
    pub speed: f64,
    /// Inflow angle φ = atan2(U_P, U_T) (rad), in (−π, π].
    pub phi: f64,
    /// Blade pitch θ (rad) and its rate θ̇ (rad/s).
    pub theta: f64,
    pub theta_dot: f64,
    /// Angle of attack α = θ − φ wrapped into [−π, π] (rad).
    pub alpha: f64,
    /// Section Mach number √(U_T² + U_P² + U_R²)/a∞.
    pub mach: f64,
}

impl SectionKinematics {
    /// Sweep angle Λ = atan2(U_R, |U_T|) (rad), §2.3 (the hot path uses cos Λ from the
    /// velocities instead).
    pub fn sweep(&self) -> f64 {
        self.ur.atan2(self.ut.abs())
    }
}
