//! The FMU's model adapter: the FMU parameters as a plain struct, the identifiers that the
//! variable table points at, and the model (rotor, state, outputs) behind the C API. Nothing here
//! is `unsafe` or knows about C.

use super::attributes::{Config, Variability};
use crate::airfoil::AirfoilTable;
use crate::rotor::inflow::{InflowModel, PetersHe, PittPeters, UniformInflow};
use crate::rotor::{
    ElasticInputs, GeometryParams, Rotor, RotorInputs, RotorOutputs, RotorParams, RotorState,
    Workspace,
};
use crate::section::StallParams;
use serde::{Deserialize, Serialize};
use std::path::{Component, Path};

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
    FlapSpring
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
        }
    }
    pub fn unit(self) -> &'static str {
        match self {
            RealParamId::Radius | RealParamId::Chord => "m",
            RealParamId::RootCutout | RealParamId::InflowM11 => "",
            RealParamId::Twist | RealParamId::MaxAzimuthStep => "rad",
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
            RealParamId::FlapSpring => "Flap hinge spring K_beta (hinged_flap; 0 = articulated)",
        }
    }
}

id_enum!(IntParamId {
    NBlades,
    NSegments,
    InflowModel,
    InflowStates,
    RadialCoupling
});

impl IntParamId {
    pub fn name(self) -> &'static str {
        match self {
            IntParamId::NBlades => "n_blades",
            IntParamId::NSegments => "n_segments",
            IntParamId::InflowModel => "inflow_model",
            IntParamId::InflowStates => "inflow_states",
            IntParamId::RadialCoupling => "radial_coupling",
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
            BoolParamId::HingedFlap => "Rigid flapping blades, hinge at the centre (flap_inertia, flap_spring); false = rigid blades",
        }
    }
}

id_enum!(StrParamId {
    AirfoilFile,
    StallParamsFile
});

impl StrParamId {
    pub fn name(self) -> &'static str {
        match self {
            StrParamId::AirfoilFile => "airfoil_file",
            StrParamId::StallParamsFile => "stall_params_file",
        }
    }
    pub fn description(self) -> &'static str {
        match self {
            StrParamId::AirfoilFile => {
                "Static airfoil table (CSV or C81), a path relative to the FMU's resources folder"
            }
            StrParamId::StallParamsFile => "Stall-parameter file (JSON, as written by the identify tool), relative to the resources folder",
        }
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
            OutScalar::HubRoll => "Hub roll moment transmitted to the hub (rigid blades: lift moment; hinged: spring moments), positive for more lift on the advancing side",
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
                "Section pitching moment per span about the quarter chord, nose-up positive"
            }
            SectionQty::Sweep => "Section sweep (yaw) angle atan2(U_R, |U_T|)",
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
            BladeQty::FlapAngle => "Flap angle beta, positive up (hinged_flap; 0 for rigid blades)",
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

/// Every FMU parameter, as a plain value.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FmuParams {
    pub radius: f64,
    pub chord: f64,
    pub root_cutout: f64,
    pub twist: f64,
    pub rho: f64,
    pub speed_of_sound: f64,
    pub max_azimuth_step: f64,
    pub inflow_m11: f64,
    pub n_blades: i32,
    pub n_segments: i32,
    pub inflow_model: i32,
    pub inflow_states: i32,
    pub unsteady_sections: bool,
    pub dynamic_stall: bool,
    pub lift_stall: bool,
    pub moment_stall: bool,
    pub secondary_stall: bool,
    pub static_hysteresis: bool,
    pub sweep_stall_hooks: bool,
    pub inflow_blade_passage: bool,
    pub hinged_flap: bool,
    pub flap_inertia: f64,
    pub flap_spring: f64,
    pub radial_coupling: i32,
    pub airfoil_file: String,
    pub stall_params_file: String,
}

/// The default airfoil table shipped in `resources/`.
pub const DEFAULT_AIRFOIL: &str = "naca0012.csv";
/// The default stall parameters shipped in `resources/`: the NACA 0012 set identified on ten
/// McAlister frames, the same file the `section` CLI flies by default (resources/README.md).
pub const DEFAULT_STALL: &str = "naca0012_stall.json";

impl FmuParams {
    /// Defaults: the NASA Langley rotor (rotor-inflow.md §6.2).
    pub fn defaults(c: Config) -> FmuParams {
        let p = RotorParams::nasa_langley(c.n_blades, c.n_segments);
        FmuParams {
            radius: p.geometry.radius,
            chord: p.geometry.chord,
            root_cutout: p.geometry.root_cutout,
            twist: p.geometry.twist,
            rho: p.rho,
            speed_of_sound: p.speed_of_sound,
            max_azimuth_step: p.max_azimuth_step,
            inflow_m11: crate::rotor::inflow::uniform::M11_PITT_PETERS,
            n_blades: c.n_blades as i32,
            n_segments: c.n_segments as i32,
            // Peters–He with 15 states (rotor-inflow.md §3).
            inflow_model: 2,
            inflow_states: 15,
            unsteady_sections: p.unsteady_sections,
            dynamic_stall: true,
            lift_stall: true,
            moment_stall: true,
            secondary_stall: true,
            static_hysteresis: true,
            sweep_stall_hooks: true,
            inflow_blade_passage: false,
            hinged_flap: false,
            // Lock number γ = ρ a c R⁴ / I_b ≈ 8 with a = 5.73 on the default rotor
            // (ρ a c R⁴ = 0.2542 kg m²); a literal, so that every build writes the same XML.
            flap_inertia: 0.0318,
            flap_spring: 0.0,
            radial_coupling: 2,
            airfoil_file: DEFAULT_AIRFOIL.to_string(),
            stall_params_file: DEFAULT_STALL.to_string(),
        }
    }

    pub fn real(&self, id: RealParamId) -> f64 {
        match id {
            RealParamId::Radius => self.radius,
            RealParamId::Chord => self.chord,
            RealParamId::RootCutout => self.root_cutout,
            RealParamId::Twist => self.twist,
            RealParamId::Rho => self.rho,
            RealParamId::SpeedOfSound => self.speed_of_sound,
            RealParamId::MaxAzimuthStep => self.max_azimuth_step,
            RealParamId::InflowM11 => self.inflow_m11,
            RealParamId::FlapInertia => self.flap_inertia,
            RealParamId::FlapSpring => self.flap_spring,
        }
    }

    pub fn set_real(&mut self, id: RealParamId, v: f64) {
        match id {
            RealParamId::Radius => self.radius = v,
            RealParamId::Chord => self.chord = v,
            RealParamId::RootCutout => self.root_cutout = v,
            RealParamId::Twist => self.twist = v,
            RealParamId::Rho => self.rho = v,
            RealParamId::SpeedOfSound => self.speed_of_sound = v,
            RealParamId::MaxAzimuthStep => self.max_azimuth_step = v,
            RealParamId::InflowM11 => self.inflow_m11 = v,
            RealParamId::FlapInertia => self.flap_inertia = v,
            RealParamId::FlapSpring => self.flap_spring = v,
        }
    }

    pub fn int(&self, id: IntParamId) -> i32 {
        match id {
            IntParamId::NBlades => self.n_blades,
            IntParamId::NSegments => self.n_segments,
            IntParamId::InflowModel => self.inflow_model,
            IntParamId::InflowStates => self.inflow_states,
            IntParamId::RadialCoupling => self.radial_coupling,
        }
    }

    pub fn set_int(&mut self, id: IntParamId, v: i32) {
        match id {
            IntParamId::NBlades => self.n_blades = v,
            IntParamId::NSegments => self.n_segments = v,
            IntParamId::InflowModel => self.inflow_model = v,
            IntParamId::InflowStates => self.inflow_states = v,
            IntParamId::RadialCoupling => self.radial_coupling = v,
        }
    }

    pub fn boolean(&self, id: BoolParamId) -> bool {
        match id {
            BoolParamId::UnsteadySections => self.unsteady_sections,
            BoolParamId::DynamicStall => self.dynamic_stall,
            BoolParamId::LiftStall => self.lift_stall,
            BoolParamId::MomentStall => self.moment_stall,
            BoolParamId::SecondaryStall => self.secondary_stall,
            BoolParamId::Hysteresis => self.static_hysteresis,
            BoolParamId::SweepHooks => self.sweep_stall_hooks,
            BoolParamId::InflowBladePassage => self.inflow_blade_passage,
            BoolParamId::HingedFlap => self.hinged_flap,
        }
    }

    pub fn set_boolean(&mut self, id: BoolParamId, v: bool) {
        match id {
            BoolParamId::UnsteadySections => self.unsteady_sections = v,
            BoolParamId::DynamicStall => self.dynamic_stall = v,
            BoolParamId::LiftStall => self.lift_stall = v,
            BoolParamId::MomentStall => self.moment_stall = v,
            BoolParamId::SecondaryStall => self.secondary_stall = v,
            BoolParamId::Hysteresis => self.static_hysteresis = v,
            BoolParamId::SweepHooks => self.sweep_stall_hooks = v,
            BoolParamId::InflowBladePassage => self.inflow_blade_passage = v,
            BoolParamId::HingedFlap => self.hinged_flap = v,
        }
    }

    pub fn string(&self, id: StrParamId) -> &str {
        match id {
            StrParamId::AirfoilFile => &self.airfoil_file,
            StrParamId::StallParamsFile => &self.stall_params_file,
        }
    }

    pub fn set_string(&mut self, id: StrParamId, v: String) {
        match id {
            StrParamId::AirfoilFile => self.airfoil_file = v,
            StrParamId::StallParamsFile => self.stall_params_file = v,
        }
    }

    /// The rotor parameters these FMU parameters describe.
    pub fn rotor_params(&self) -> RotorParams {
        RotorParams {
            geometry: GeometryParams {
                n_blades: self.n_blades as usize,
                n_segments: self.n_segments as usize,
                radius: self.radius,
                chord: self.chord,
                root_cutout: self.root_cutout,
                twist: self.twist,
            },
            rho: self.rho,
            speed_of_sound: self.speed_of_sound,
            max_azimuth_step: self.max_azimuth_step,
            inflow: match self.inflow_model {
                0 => InflowModel::Uniform(UniformInflow {
                    m11: self.inflow_m11,
                }),
                1 => InflowModel::PittPeters(PittPeters {
                    m11: self.inflow_m11,
                }),
                _ => InflowModel::PetersHe(PetersHe::new(
                    crate::rotor::inflow::peters_he::StateSet::qp_for_states(
                        self.inflow_states as usize,
                    )
                    .unwrap_or(4),
                )),
            },
            unsteady_sections: self.unsteady_sections,
            inflow_blade_passage: self.inflow_blade_passage,
            flap: self.hinged_flap.then_some(crate::rotor::FlapParams {
                inertia: self.flap_inertia,
                spring: self.flap_spring,
            }),
            radial_coupling: match self.radial_coupling {
                0 => crate::rotor::RadialCoupling::Off,
                1 => crate::rotor::RadialCoupling::SweepOnly,
                _ => crate::rotor::RadialCoupling::Convect,
            },
            stall: None,
        }
    }
}

/// Resolves `file` inside the resources directory; absolute paths and `..` are refused, so a
/// parameter cannot reach outside the FMU.
pub fn resolve_resource(
    resources: Option<&Path>,
    variable: &str,
    file: &str,
) -> Result<std::path::PathBuf, String> {
    let rel = Path::new(file);
    if file.trim().is_empty() {
        return Err(format!("{variable} is empty"));
    }
    if rel.is_absolute()
        || rel
            .components()
            .any(|c| !matches!(c, Component::Normal(_) | Component::CurDir))
    {
        return Err(format!("{variable} '{file}' must be a relative path inside the resources folder (no '..', not absolute)"));
    }
    let dir = resources.ok_or_else(|| {
        format!("cannot load {variable} '{file}': the importer gave no usable fmuResourceLocation")
    })?;
    Ok(dir.join(rel))
}

/// Loads and validates the airfoil table `file` of the resources folder.
pub fn load_airfoil(resources: Option<&Path>, file: &str) -> Result<AirfoilTable, String> {
    let path = resolve_resource(resources, "airfoil_file", file)?;
    AirfoilTable::from_file(&path).map_err(|e| format!("airfoil table: {e}"))
}

/// Loads and parses the stall parameter file `file` of the resources folder.
pub fn load_stall_params(resources: Option<&Path>, file: &str) -> Result<StallParams, String> {
    let sp = resolve_resource(resources, "stall_params_file", file)?;
    let text = std::fs::read_to_string(&sp)
        .map_err(|e| format!("stall parameters {}: {e}", sp.display()))?;
    serde_json::from_str(&text)
        .map_err(|e| format!("stall parameters {}: line {}: {e}", sp.display(), e.line()))
}

/// The model behind one FMU instance.
#[derive(Debug, Clone)]
pub struct Model {
    pub config: Config,
    pub params: FmuParams,
    pub inputs: RotorInputs,
    /// Per-section structural inputs (`--structural-inputs` builds; empty otherwise).
    pub elastic: ElasticInputs,
    pub rotor: Option<Rotor>,
    pub state: RotorState,
    pub outputs: RotorOutputs,
    pub outputs_valid: bool,
    pub ws: Option<Workspace>,
    /// The workspace's cached evaluation is of `state` as it is now: `outputs` evaluated it
    /// there (at the end of a step or on a read) and nothing was evaluated or replaced since.
    /// The next step then vouches for its start state (`Rotor::advance_into_vouched`).
    /// Set only where the outputs are evaluated at `state`; cleared wherever `state` or `ws` is
    /// replaced, and at the start of a step (a failed step leaves the cache elsewhere).
    pub record_in_cache: bool,
    /// Scratch state and outputs for a step (buffers reused, see `Instance::do_step`).
    pub spare_state: RotorState,
    pub spare_outputs: RotorOutputs,
    /// The fixed parameters the current `rotor` was built from.
    built_from: Option<FmuParams>,
}

impl Model {
    pub fn new(config: Config) -> Model {
        Model {
            config,
            params: FmuParams::defaults(config),
            inputs: RotorInputs::default(),
            elastic: if config.structural_inputs {
                ElasticInputs::zeros(config.n_blades * config.n_segments)
            } else {
                ElasticInputs::default()
            },
            rotor: None,
            state: RotorState {
                time: 0.0,
                x: Vec::new(),
                stall: Vec::new(),
                events: Vec::new(),
                history: Default::default(),
                vortex: Vec::new(),
                lev: Vec::new(),
            },
            outputs: RotorOutputs::default(),
            outputs_valid: false,
            ws: None,
            record_in_cache: false,
            spare_state: RotorState::default(),
            spare_outputs: RotorOutputs::default(),
            built_from: None,
        }
    }

    /// Builds the rotor from the parameters (loading and validating the airfoil table), unless it
    /// was already built from the same fixed parameters. Tunable parameters are applied in place.
    pub fn build(&mut self, resources: Option<&Path>) -> Result<(), String> {
        let fixed_same = self.built_from.as_ref().is_some_and(|b| {
            let mut b = b.clone();
            b.rho = self.params.rho;
            b.speed_of_sound = self.params.speed_of_sound;
            b.max_azimuth_step = self.params.max_azimuth_step;
            b == self.params
        });
        if fixed_same {
            self.apply_tunables();
            return Ok(());
        }
        let table = load_airfoil(resources, &self.params.airfoil_file)?;
        let mut rp = self.params.rotor_params();
        if self.params.dynamic_stall {
            let mut stall = load_stall_params(resources, &self.params.stall_params_file)?;
            stall.provenance = None;
            // The FMU switches override the file's.
            stall.lift_stall &= self.params.lift_stall;
            stall.moment_stall &= self.params.moment_stall;
            stall.secondary_stall &= self.params.secondary_stall;
            stall.hysteresis &= self.params.static_hysteresis;
            stall.sweep_hooks &= self.params.sweep_stall_hooks;
            rp.stall = Some(stall);
        }
        let rotor = Rotor::new(rp, table);
        // Every step vouches for its start state where it can (`record_in_cache`): the cache
        // needs no copy of the stall-layer arrays.
        let mut ws = rotor.workspace();
        ws.keep_only_vouched_evaluations();
        self.ws = Some(ws);
        self.record_in_cache = false;
        self.rotor = Some(rotor);
        self.built_from = Some(self.params.clone());
        self.outputs_valid = false;
        Ok(())
    }

    /// Copies the tunable parameters into the built rotor.
    pub fn apply_tunables(&mut self) {
        if let Some(r) = &mut self.rotor {
            r.params.rho = self.params.rho;
            r.params.speed_of_sound = self.params.speed_of_sound;
            r.params.max_azimuth_step = self.params.max_azimuth_step;
        }
        self.outputs_valid = false;
    }

    /// The steady initial state at `time` for the current inputs.
    pub fn initialize(&mut self, time: f64) {
        let (Some(r), Some(ws)) = (&self.rotor, &mut self.ws) else {
            return;
        };
        ws.set_elastic(&self.elastic);
        self.state = r.initial_state(&self.inputs, time, ws);
        self.record_in_cache = false;
        self.outputs_valid = false;
    }

    /// Recomputes the outputs if inputs or state changed since the last evaluation.
    pub fn refresh_outputs(&mut self) {
        if self.outputs_valid {
            return;
        }
        if let (Some(r), Some(ws)) = (&self.rotor, &mut self.ws) {
            // A state restored from before initialisation has no state vector yet (found by the
            // property tests): keep the last outputs for debug reads until it is initialised.
            if self.state.x.len() == r.layout.len {
                ws.set_elastic(&self.elastic);
                r.outputs(&self.inputs, &self.state, ws, &mut self.outputs);
                self.outputs_valid = true;
                self.record_in_cache = true;
            }
        }
    }
}
