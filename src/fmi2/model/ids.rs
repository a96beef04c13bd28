//! The identifiers the variable table points at: inputs, parameters by type, outputs (totals,
//! per section, per blade) and structural inputs, each with its name, unit, bounds, start,
//! description and where its value lives in the rotor's inputs and outputs.

use crate::fmi2::attributes::{Config, Variability};
use crate::rotor::{ElasticInputs, RotorInputs, RotorOutputs, Segments};

macro_rules! id_enum {
    ($name:ident { $($v:ident),* $(,)? }) => {
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
        pub enum $name { $($v),* }
        impl $name {
            pub const ALL: &'static [$name] = &[$($name::$v),*];
        }
    };
}

id_enum!(InputId {
    Collective,
    CyclicCos,
    CyclicSin,
    Omega,
    VInf,
    ShaftAngle
});

impl InputId {
    pub fn name(self) -> &'static str {
        match self {
            InputId::Collective => "collective",
            InputId::CyclicCos => "cyclic_cos",
            InputId::CyclicSin => "cyclic_sin",
            InputId::Omega => "Omega",
            InputId::VInf => "V_inf",
            InputId::ShaftAngle => "shaft_angle",
        }
    }
    pub fn unit(self) -> &'static str {
        match self {
            InputId::Omega => "rad/s",
            InputId::VInf => "m/s",
            _ => "rad",
        }
    }
    /// Declared bounds (inclusive); the FMU rejects values outside them.
    pub fn bounds(self) -> (f64, f64) {
        let d = |x: f64| x.to_radians();
        match self {
            InputId::Collective => (d(-20.0), d(40.0)),
            InputId::CyclicCos | InputId::CyclicSin => (d(-20.0), d(20.0)),
            // Ω must be positive: C_T, λ and the azimuth step are referred to ΩR.
            InputId::Omega => (1.0, 2000.0),
            InputId::VInf => (0.0, 200.0),
            InputId::ShaftAngle => (d(-90.0), d(90.0)),
        }
    }
    pub fn start(self) -> f64 {
        self.get(&RotorInputs::default())
    }
    pub fn description(self) -> &'static str {
        match self {
            InputId::Collective => "Collective pitch theta_0 at 0.75 R",
            InputId::CyclicCos => "Cyclic pitch theta_1c (pitch = ... + theta_1c cos psi)",
            InputId::CyclicSin => "Cyclic pitch theta_1s (pitch = ... + theta_1s sin psi)",
            InputId::Omega => "Rotor speed (counter-clockwise seen from above)",
            InputId::VInf => "Free-stream speed",
            InputId::ShaftAngle => "Shaft angle, positive nose-up (aft tilt)",
        }
    }
    pub fn get(self, i: &RotorInputs) -> f64 {
        match self {
            InputId::Collective => i.collective,
            InputId::CyclicCos => i.cyclic_cos,
            InputId::CyclicSin => i.cyclic_sin,
            InputId::Omega => i.omega,
            InputId::VInf => i.v_inf,
            InputId::ShaftAngle => i.shaft_angle,
        }
    }
    pub fn set(self, i: &mut RotorInputs, v: f64) {
        match self {
            InputId::Collective => i.collective = v,
            InputId::CyclicCos => i.cyclic_cos = v,
            InputId::CyclicSin => i.cyclic_sin = v,
            InputId::Omega => i.omega = v,
            InputId::VInf => i.v_inf = v,
            InputId::ShaftAngle => i.shaft_angle = v,
        }
    }
}

id_enum!(RealParamId {
    Radius,
    Chord,
    RootCutout,
    Twist,
    Rho,
    SpeedOfSound,
    MaxAzimuthStep,
    InflowM11,
    FlapInertia,
    FlapSpring,
    HingeOffset,
    Precone
});

impl RealParamId {
    pub fn name(self) -> &'static str {
        match self {
            RealParamId::Radius => "radius",
            RealParamId::Chord => "chord",
            RealParamId::RootCutout => "root_cutout",
            RealParamId::Twist => "twist",
            RealParamId::Rho => "rho",
            RealParamId::SpeedOfSound => "speed_of_sound",
            RealParamId::MaxAzimuthStep => "max_azimuth_step",
            RealParamId::InflowM11 => "inflow_m11",
            RealParamId::FlapInertia => "flap_inertia",
            RealParamId::FlapSpring => "flap_spring",
            RealParamId::HingeOffset => "hinge_offset",
            RealParamId::Precone => "precone",
        }
    }
    pub fn unit(self) -> &'static str {
        match self {
            RealParamId::Radius | RealParamId::Chord => "m",
            RealParamId::RootCutout | RealParamId::InflowM11 | RealParamId::HingeOffset => "",
            RealParamId::Twist | RealParamId::MaxAzimuthStep | RealParamId::Precone => "rad",
            RealParamId::Rho => "kg/m3",
            RealParamId::SpeedOfSound => "m/s",
            RealParamId::FlapInertia => "kg.m2",
            RealParamId::FlapSpring => "N.m/rad",
        }
    }
    pub fn bounds(self) -> (f64, f64) {
        match self {
            RealParamId::Radius => (0.05, 50.0),
            RealParamId::Chord => (1e-3, 5.0),
            RealParamId::RootCutout => (0.0, 0.9),
            RealParamId::Twist => ((-60f64).to_radians(), 60f64.to_radians()),
            RealParamId::Rho => (0.01, 3.0),
            RealParamId::SpeedOfSound => (100.0, 500.0),
            RealParamId::MaxAzimuthStep => (1e-4, 10f64.to_radians()),
            RealParamId::InflowM11 => (0.1, 2.0),
            RealParamId::FlapInertia => (1e-6, 1e5),
            RealParamId::FlapSpring => (0.0, 1e8),
            // Below the root cutout's bound (the hinge must lie inboard of the lifting blade:
            // checked against the root cutout at initialisation).
            RealParamId::HingeOffset => (0.0, 0.9),
            // ±20° (rotor::MAX_PRECONE), four times the precone of any rotor built; a literal,
            // so that every build writes the same XML.
            RealParamId::Precone => (-0.3490658503988659, 0.3490658503988659),
        }
    }
    pub fn variability(self) -> Variability {
        match self {
            RealParamId::Rho | RealParamId::SpeedOfSound | RealParamId::MaxAzimuthStep => {
                Variability::Tunable
            }
            _ => Variability::Fixed,
        }
    }
    pub fn description(self) -> &'static str {
        match self {
            RealParamId::Radius => "Rotor radius R",
            RealParamId::Chord => "Blade chord (constant)",
            RealParamId::RootCutout => "Root cutout as a fraction of R (the aerodynamic blade starts there)",
            RealParamId::Twist => "Linear twist per unit r/R (tip minus hub-centre pitch), zero at 0.75 R",
            RealParamId::Rho => "Air density",
            RealParamId::SpeedOfSound => "Speed of sound",
            RealParamId::MaxAzimuthStep => "Largest internal integration step in azimuth (Omega dt)",
            RealParamId::InflowM11 => "Apparent mass of the mean-inflow equation (Pitt-Peters 128/(75 pi); 8/(3 pi) for Peters-He)",
            RealParamId::FlapInertia => "Blade flap inertia about the hinge I_b (hinged_flap; the default gives Lock number 8 on the default rotor)",
            RealParamId::FlapSpring => "Flap hinge spring K_beta about the precone (hinged_flap; 0 = articulated)",
            RealParamId::HingeOffset => "Flap hinge offset e as a fraction of R (hinged_flap; inboard of the root cutout): the blade flaps about the hinge, which passes a hub moment; 0 = hinge on the shaft",
            RealParamId::Precone => "Precone, up: the rigid blades' cone angle, the angle at which a hinged blade's flap spring is relaxed",
        }
    }
}

id_enum!(IntParamId {
    NBlades,
    NSegments,
    InflowModel,
    InflowStates,
    RadialCoupling,
    SegmentSpacing
});

impl IntParamId {
    pub fn name(self) -> &'static str {
        match self {
            IntParamId::NBlades => "n_blades",
            IntParamId::NSegments => "n_segments",
            IntParamId::InflowModel => "inflow_model",
            IntParamId::InflowStates => "inflow_states",
            IntParamId::RadialCoupling => "radial_coupling",
            IntParamId::SegmentSpacing => "segment_spacing",
        }
    }
    /// Blade and segment counts are fixed by the build: the only accepted value is the built-in one.
    pub fn bounds(self, c: Config) -> (i32, i32) {
        match self {
            IntParamId::NBlades => (c.n_blades as i32, c.n_blades as i32),
            IntParamId::NSegments => (c.n_segments as i32, c.n_segments as i32),
            IntParamId::InflowModel => (0, 2),
            IntParamId::InflowStates => (3, 28),
            IntParamId::RadialCoupling => (0, 2),
            IntParamId::SegmentSpacing => (0, 2),
        }
    }
    pub fn description(self) -> &'static str {
        match self {
            IntParamId::NBlades => {
                "Number of blades (fixed when the FMU is packaged: fmu-pack --blades)"
            }
            IntParamId::NSegments => {
                "Segments per blade (fixed when the FMU is packaged: fmu-pack --segments)"
            }
            IntParamId::InflowModel => "Inflow model: 0 = dynamic uniform (Pitt-Peters mean-inflow row), 1 = Pitt-Peters (3 states), 2 = Peters-He",
            IntParamId::InflowStates => "Peters-He states: 3, 6, 10, 15, 21 or 28 (highest radial power 1..6)",
            IntParamId::RadialCoupling => "Radial coupling of the stall layer (a reconstruction): 0 = off (independent strips), 1 = sweep only (yawed-flow stall delay), 2 = sweep and spanwise convection of the shed stall vortex",
            IntParamId::SegmentSpacing => "Segment spacing from the root cutout to the tip: 0 = equal widths, 1 = equal annulus areas, 2 = cosine toward the tip",
        }
    }
}

id_enum!(BoolParamId {
    UnsteadySections,
    DynamicStall,
    LiftStall,
    MomentStall,
    SecondaryStall,
    Hysteresis,
    SweepHooks,
    InflowBladePassage,
    HingedFlap
});

impl BoolParamId {
    pub fn name(self) -> &'static str {
        match self {
            BoolParamId::UnsteadySections => "unsteady_sections",
            BoolParamId::DynamicStall => "dynamic_stall",
            BoolParamId::LiftStall => "lift_stall",
            BoolParamId::MomentStall => "moment_stall",
            BoolParamId::SecondaryStall => "secondary_stall",
            BoolParamId::Hysteresis => "static_hysteresis",
            BoolParamId::SweepHooks => "sweep_stall_hooks",
            BoolParamId::InflowBladePassage => "inflow_blade_passage",
            BoolParamId::HingedFlap => "hinged_flap",
        }
    }
    pub fn description(self) -> &'static str {
        match self {
            BoolParamId::UnsteadySections => "Add the attached-flow unsteady section terms (pitch rate, apparent mass) to the quasi-steady table loads",
            BoolParamId::DynamicStall => "Dynamic stall layer in every segment (parameters from stall_params_file); false = quasi-static stall on the table",
            BoolParamId::LiftStall => "Primary lift stall filter (Ahaus-Peters / ONERA)",
            BoolParamId::MomentStall => "Moment stall filter",
            BoolParamId::SecondaryStall => "Pulse-driven secondary lift stall",
            BoolParamId::Hysteresis => "Static hysteresis shift of the reattachment angle",
            BoolParamId::SweepHooks => "Sweep (yawed-flow) stall-delay hooks",
            BoolParamId::InflowBladePassage => "Peters-He: force the harmonics m >= n_blades with the raw blade sum (off: they alias each blade's own bound-vortex field onto a blade-locked inflow)",
            BoolParamId::HingedFlap => "Rigid flapping blades about a hinge at hinge_offset (flap_inertia, flap_spring, precone); false = rigid blades",
        }
    }
}

id_enum!(StrParamId {
    AirfoilFile,
    StallParamsFile,
    BladeFile
});

impl StrParamId {
    pub fn name(self) -> &'static str {
        match self {
            StrParamId::AirfoilFile => "airfoil_file",
            StrParamId::StallParamsFile => "stall_params_file",
            StrParamId::BladeFile => "blade_file",
        }
    }
    pub fn description(self) -> &'static str {
        match self {
            StrParamId::AirfoilFile => {
                "Static airfoil table (CSV or C81), a path relative to the FMU's resources folder"
            }
            StrParamId::StallParamsFile => "Stall-parameter file (JSON, as written by the identify tool), relative to the resources folder",
            StrParamId::BladeFile => "Blade definition (CSV: r_R, chord, twist_deg, airfoil, stall_params[, sweep_offset, droop_offset] per station), relative to the resources folder; it wins over chord, twist, root_cutout, airfoil_file and stall_params_file. Empty = the rectangular blade of those parameters",
        }
    }
}

id_enum!(SegmentQty {
    Chord,
    Twist,
    SweepOffset,
    DroopOffset,
    Sweep
});

/// Per-segment geometry the FMU reports as calculated parameters `name[j]` (the blade it flies,
/// for a master that places the loads on a structural model).
impl SegmentQty {
    pub fn name(self) -> &'static str {
        match self {
            SegmentQty::Chord => "chord",
            SegmentQty::Twist => "twist",
            SegmentQty::SweepOffset => "sweep_offset",
            SegmentQty::DroopOffset => "droop_offset",
            SegmentQty::Sweep => "sweep_angle",
        }
    }
    pub fn unit(self) -> &'static str {
        match self {
            SegmentQty::Twist | SegmentQty::Sweep => "rad",
            _ => "m",
        }
    }
    pub fn description(self) -> &'static str {
        match self {
            SegmentQty::Chord => "Chord at the centre of segment",
            SegmentQty::Twist => "Built-in pitch relative to the collective (pitch = collective + twist + cyclic) at the centre of segment",
            SegmentQty::SweepOffset => "Quarter chord aft of the pitch axis at the centre of segment",
            SegmentQty::DroopOffset => "Quarter chord below the pitch axis at the centre of segment",
            SegmentQty::Sweep => "Local sweep angle of the quarter-chord line (positive aft) at segment",
        }
    }
    pub fn get(self, s: &Segments, j: usize) -> f64 {
        let col = match self {
            SegmentQty::Chord => &s.chord,
            SegmentQty::Twist => &s.twist,
            SegmentQty::SweepOffset => &s.sweep_offset,
            SegmentQty::DroopOffset => &s.droop_offset,
            SegmentQty::Sweep => &s.sweep,
        };
        col.get(j).copied().unwrap_or(0.0)
    }
}

id_enum!(OutScalar {
    Thrust,
    Ct,
    Torque,
    Power,
    InflowMean,
    HubRoll,
    HubPitch,
    Azimuth
});

impl OutScalar {
    pub fn name(self) -> &'static str {
        match self {
            OutScalar::Thrust => "thrust",
            OutScalar::Ct => "CT",
            OutScalar::Torque => "torque",
            OutScalar::Power => "power",
            OutScalar::InflowMean => "inflow_mean",
            OutScalar::HubRoll => "hub_roll_moment",
            OutScalar::HubPitch => "hub_pitch_moment",
            OutScalar::Azimuth => "azimuth",
        }
    }
    pub fn unit(self) -> &'static str {
        match self {
            OutScalar::Thrust => "N",
            OutScalar::Torque | OutScalar::HubRoll | OutScalar::HubPitch => "N.m",
            OutScalar::Power => "W",
            OutScalar::Azimuth => "rad",
            OutScalar::Ct | OutScalar::InflowMean => "",
        }
    }
    pub fn description(self) -> &'static str {
        match self {
            OutScalar::Thrust => "Rotor thrust along the shaft (sum of f_normal dr)",
            OutScalar::Ct => "Thrust coefficient T/(rho pi R^2 (Omega R)^2)",
            OutScalar::Torque => "Rotor (aerodynamic) torque",
            OutScalar::Power => "Rotor power Omega * torque",
            OutScalar::InflowMean => "Mean induced inflow ratio lambda_m, positive down",
            OutScalar::HubRoll => "Hub roll moment transmitted to the hub (rigid blades: lift moment; hinged: the hinges' spring moments and offset-hinge shear times the offset), positive for more lift on the advancing side",
            OutScalar::HubPitch => "Hub pitch moment, positive nose-up",
            OutScalar::Azimuth => "Azimuth of blade 1 in [0, 2 pi), 0 = downstream (tail); blade q leads by 2 pi (q-1)/Q",
        }
    }
    pub fn get(self, o: &RotorOutputs) -> f64 {
        match self {
            OutScalar::Thrust => o.totals.thrust,
            OutScalar::Ct => o.ct,
            OutScalar::Torque => o.totals.torque,
            OutScalar::Power => o.power,
            OutScalar::InflowMean => o.inflow_mean,
            OutScalar::HubRoll => o.hub_roll,
            OutScalar::HubPitch => o.hub_pitch,
            OutScalar::Azimuth => o.azimuth,
        }
    }
}

id_enum!(SectionQty {
    Cl,
    Cd,
    Cm,
    Alpha,
    FNormal,
    FInplane,
    MPitch,
    Sweep,
    Mach
});

impl SectionQty {
    pub fn name(self) -> &'static str {
        match self {
            SectionQty::Cl => "CL",
            SectionQty::Cd => "CD",
            SectionQty::Cm => "CM",
            SectionQty::Alpha => "alpha",
            SectionQty::FNormal => "f_normal",
            SectionQty::FInplane => "f_inplane",
            SectionQty::MPitch => "m_pitch",
            SectionQty::Sweep => "sweep",
            SectionQty::Mach => "mach",
        }
    }
    pub fn unit(self) -> &'static str {
        match self {
            SectionQty::Alpha | SectionQty::Sweep => "rad",
            SectionQty::FNormal | SectionQty::FInplane => "N/m",
            SectionQty::MPitch => "N.m/m",
            _ => "",
        }
    }
    pub fn description(self) -> &'static str {
        match self {
            SectionQty::Cl => "Section lift coefficient (local dynamic pressure)",
            SectionQty::Cd => "Section drag coefficient",
            SectionQty::Cm => "Section quarter-chord moment coefficient, nose-up positive",
            SectionQty::Alpha => "Section angle of attack",
            SectionQty::FNormal => {
                "Section force per span normal to the disk, positive along thrust"
            }
            SectionQty::FInplane => {
                "Section force per span in the disk plane, positive opposing the blade motion"
            }
            SectionQty::MPitch => {
                "Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade)"
            }
            SectionQty::Sweep => "Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j]",
            SectionQty::Mach => "Section Mach number",
        }
    }
    /// The quantity's column in [`Self::columns`] (the sweep is computed per read: none).
    pub fn column(self) -> Option<u8> {
        match self {
            SectionQty::Cl => Some(0),
            SectionQty::Cd => Some(1),
            SectionQty::Cm => Some(2),
            SectionQty::Alpha => Some(3),
            SectionQty::FNormal => Some(4),
            SectionQty::FInplane => Some(5),
            SectionQty::MPitch => Some(6),
            SectionQty::Mach => Some(7),
            SectionQty::Sweep => None,
        }
    }

    /// The outputs' columns in the order of [`Self::column`] (the one statement of which
    /// column holds which quantity; [`Self::get`] reads through it).
    #[inline]
    pub fn columns(o: &RotorOutputs) -> [&[f64]; 8] {
        let s = &o.sections;
        [
            &s.cl,
            &s.cd,
            &s.cm,
            &s.alpha,
            &s.f_normal,
            &s.f_inplane,
            &s.m_pitch,
            &s.mach,
        ]
    }

    /// The quantity at section i: its column of [`Self::columns`], or for the sweep (which has
    /// no column) computed from the section's kinematics.
    pub fn get(self, o: &RotorOutputs, i: usize) -> f64 {
        match self.column() {
            Some(c) => Self::columns(o)[c as usize][i],
            None => o.sections.get(i).kin.sweep(),
        }
    }
}

id_enum!(BladeQty { FlapAngle });

impl BladeQty {
    pub fn name(self) -> &'static str {
        match self {
            BladeQty::FlapAngle => "flap_angle",
        }
    }
    pub fn unit(self) -> &'static str {
        "rad"
    }
    pub fn description(self) -> &'static str {
        match self {
            BladeQty::FlapAngle => "Flap angle beta from the disk plane, positive up (hinged_flap; rigid blades: the precone)",
        }
    }
    pub fn get(self, o: &RotorOutputs, q: usize) -> f64 {
        match self {
            BladeQty::FlapAngle => o.flap.get(q).copied().unwrap_or(0.0),
        }
    }
}

id_enum!(ElasticQty {
    TwistElastic,
    TwistRate,
    VNormal,
    VInplane
});

impl ElasticQty {
    pub fn name(self) -> &'static str {
        match self {
            ElasticQty::TwistElastic => "twist_elastic",
            ElasticQty::TwistRate => "twist_rate",
            ElasticQty::VNormal => "v_normal",
            ElasticQty::VInplane => "v_inplane",
        }
    }
    pub fn unit(self) -> &'static str {
        match self {
            ElasticQty::TwistElastic => "rad",
            ElasticQty::TwistRate => "rad/s",
            ElasticQty::VNormal | ElasticQty::VInplane => "m/s",
        }
    }
    /// Declared bounds: generous physical limits (an elastic twist beyond ±60° or a section
    /// velocity beyond 300 m/s is an error in the coupling, not a blade).
    pub fn bounds(self) -> (f64, f64) {
        match self {
            ElasticQty::TwistElastic => ((-60f64).to_radians(), 60f64.to_radians()),
            ElasticQty::TwistRate => (-1e4, 1e4),
            ElasticQty::VNormal | ElasticQty::VInplane => (-300.0, 300.0),
        }
    }
    pub fn description(self) -> &'static str {
        match self {
            ElasticQty::TwistElastic => "Elastic twist from the structural model, nose-up, added to the pitch",
            ElasticQty::TwistRate => "Elastic twist rate, added to the pitch rate",
            ElasticQty::VNormal => "Section velocity from blade deformation normal to the disk, positive up (along thrust)",
            ElasticQty::VInplane => "Section velocity from blade deformation in the disk plane, positive in the direction of rotation",
        }
    }
    fn values(self, e: &ElasticInputs) -> &Vec<f64> {
        match self {
            ElasticQty::TwistElastic => &e.twist,
            ElasticQty::TwistRate => &e.twist_rate,
            ElasticQty::VNormal => &e.v_normal,
            ElasticQty::VInplane => &e.v_inplane,
        }
    }
    pub fn get(self, e: &ElasticInputs, i: usize) -> f64 {
        self.values(e).get(i).copied().unwrap_or(0.0)
    }
    pub fn set(self, e: &mut ElasticInputs, i: usize, x: f64) {
        let v = match self {
            ElasticQty::TwistElastic => &mut e.twist,
            ElasticQty::TwistRate => &mut e.twist_rate,
            ElasticQty::VNormal => &mut e.v_normal,
            ElasticQty::VInplane => &mut e.v_inplane,
        };
        if let Some(v) = v.get_mut(i) {
            *v = x;
        }
    }
}
