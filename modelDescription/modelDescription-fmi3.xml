<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="RotorAirloads" instantiationToken="{51df65e1-287b-c7c0-2a97-17ebbadc33e6}" description="Rotor airloads with dynamic stall (Peters / Ahaus / Modarres line of work): 4 blades x 10 segments" version="0.4.0-dev" license="MIT" generationTool="rotor-airloads fmu-pack 0.4.0-dev" generationDateAndTime="2026-12-13T00:00:00Z" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="RotorAirloads" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" providesIntermediateUpdate="true" canReturnEarlyAfterIntermediateUpdate="true"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.m/m">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="s" unit="s"/>
    <Float64Type name="rad in deg" unit="rad" displayUnit="deg"/>
    <Float64Type name="rad/s in rpm" unit="rad/s" displayUnit="rpm"/>
    <Float64Type name="m/s" unit="m/s"/>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="kg/m3" unit="kg/m3"/>
    <Float64Type name="kg.m2" unit="kg.m2"/>
    <Float64Type name="N.m/rad" unit="N.m/rad"/>
    <Float64Type name="N" unit="N"/>
    <Float64Type name="N.m" unit="N.m"/>
    <Float64Type name="W" unit="W"/>
    <Float64Type name="N/m" unit="N/m"/>
    <Float64Type name="N.m/m" unit="N.m/m"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Information: initialisation, resource loading, configuration"/>
    <Category name="logStatusWarning" description="Warnings: e.g. the momentum closure hit its floor"/>
    <Category name="logStatusError" description="Errors: bad input, wrong calls, bad resources, divergence"/>
    <Category name="logStatusFatal" description="Fatal errors: internal failures"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="0.5" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="506" description="Simulation time" causality="independent" variability="continuous" declaredType="s"/>
    <Float64 name="collective" valueReference="0" description="Collective pitch theta_0 at 0.75 R" causality="input" variability="continuous" declaredType="rad in deg" min="-0.3490658503988659" max="0.6981317007977318" start="0.13962634015954636"/>
    <Float64 name="cyclic_cos" valueReference="1" description="Cyclic pitch theta_1c (pitch = ... + theta_1c cos psi)" causality="input" variability="continuous" declaredType="rad in deg" min="-0.3490658503988659" max="0.3490658503988659" start="0"/>
    <Float64 name="cyclic_sin" valueReference="2" description="Cyclic pitch theta_1s (pitch = ... + theta_1s sin psi)" causality="input" variability="continuous" declaredType="rad in deg" min="-0.3490658503988659" max="0.3490658503988659" start="0"/>
    <Float64 name="Omega" valueReference="3" description="Rotor speed (counter-clockwise seen from above)" causality="input" variability="continuous" declaredType="rad/s in rpm" min="1" max="2000" start="221.27"/>
    <Float64 name="V_inf" valueReference="4" description="Free-stream speed" causality="input" variability="continuous" declaredType="m/s" min="0" max="200" start="0"/>
    <Float64 name="shaft_angle" valueReference="5" description="Shaft angle, positive nose-up (aft tilt)" causality="input" variability="continuous" declaredType="rad in deg" min="-1.5707963267948966" max="1.5707963267948966" start="0"/>
    <Float64 name="radius" valueReference="6" description="Rotor radius R" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0.05" max="50" start="0.860552"/>
    <Float64 name="chord" valueReference="7" description="Blade chord (constant)" causality="parameter" variability="fixed" initial="exact" declaredType="m" min="0.001" max="5" start="0.06604"/>
    <Float64 name="root_cutout" valueReference="8" description="Root cutout as a fraction of R (the aerodynamic blade starts there)" causality="parameter" variability="fixed" initial="exact" min="0" max="0.9" start="0.2"/>
    <Float64 name="twist" valueReference="9" description="Linear twist per unit r/R (tip minus hub-centre pitch), zero at 0.75 R" causality="parameter" variability="fixed" initial="exact" declaredType="rad in deg" min="-1.0471975511965976" max="1.0471975511965976" start="-0.13962634015954636"/>
    <Float64 name="rho" valueReference="10" description="Air density" causality="parameter" variability="tunable" initial="exact" declaredType="kg/m3" min="0.01" max="3" start="1.225"/>
    <Float64 name="speed_of_sound" valueReference="11" description="Speed of sound" causality="parameter" variability="tunable" initial="exact" declaredType="m/s" min="100" max="500" start="340.3"/>
    <Float64 name="max_azimuth_step" valueReference="12" description="Largest internal integration step in azimuth (Omega dt)" causality="parameter" variability="tunable" initial="exact" declaredType="rad in deg" min="0.0001" max="0.17453292519943295" start="0.06981317007977318"/>
    <Float64 name="inflow_m11" valueReference="13" description="Apparent mass of the mean-inflow equation (Pitt-Peters 128/(75 pi); 8/(3 pi) for Peters-He)" causality="parameter" variability="fixed" initial="exact" min="0.1" max="2" start="0.5432488724203361"/>
    <Float64 name="flap_inertia" valueReference="14" description="Blade flap inertia about the hinge I_b (hinged_flap; the default gives Lock number 8 on the default rotor)" causality="parameter" variability="fixed" initial="exact" declaredType="kg.m2" min="0.000001" max="100000" start="0.0318"/>
    <Float64 name="flap_spring" valueReference="15" description="Flap hinge spring K_beta about the precone (hinged_flap; 0 = articulated)" causality="parameter" variability="fixed" initial="exact" declaredType="N.m/rad" min="0" max="100000000" start="0"/>
    <Float64 name="hinge_offset" valueReference="16" description="Flap hinge offset e as a fraction of R (hinged_flap; inboard of the root cutout): the blade flaps about the hinge, which passes a hub moment; 0 = hinge on the shaft" causality="parameter" variability="fixed" initial="exact" min="0" max="0.9" start="0"/>
    <Float64 name="precone" valueReference="17" description="Precone, up: the rigid blades' cone angle, the angle at which a hinged blade's flap spring is relaxed" causality="parameter" variability="fixed" initial="exact" declaredType="rad in deg" min="-0.3490658503988659" max="0.3490658503988659" start="0"/>
    <UInt64 name="n_blades" valueReference="18" description="Number of blades (fixed when the FMU is packaged: fmu-pack --blades)" causality="structuralParameter" variability="fixed" initial="exact" min="4" max="4" start="4"/>
    <UInt64 name="n_segments" valueReference="19" description="Segments per blade (fixed when the FMU is packaged: fmu-pack --segments)" causality="structuralParameter" variability="fixed" initial="exact" min="10" max="10" start="10"/>
    <Int32 name="inflow_model" valueReference="20" description="Inflow model: 0 = dynamic uniform (Pitt-Peters mean-inflow row), 1 = Pitt-Peters (3 states), 2 = Peters-He" causality="parameter" variability="fixed" initial="exact" min="0" max="2" start="2"/>
    <Int32 name="inflow_states" valueReference="21" description="Peters-He states: 3, 6, 10, 15, 21 or 28 (highest radial power 1..6)" causality="parameter" variability="fixed" initial="exact" min="3" max="28" start="15"/>
    <Int32 name="radial_coupling" valueReference="22" description="Radial coupling of the stall layer (a reconstruction): 0 = off (independent strips), 1 = sweep only (yawed-flow stall delay), 2 = sweep and spanwise convection of the shed stall vortex" causality="parameter" variability="fixed" initial="exact" min="0" max="2" start="2"/>
    <Int32 name="segment_spacing" valueReference="23" description="Segment spacing from the root cutout to the tip: 0 = equal widths, 1 = equal annulus areas, 2 = cosine toward the tip" causality="parameter" variability="fixed" initial="exact" min="0" max="2" start="0"/>
    <Boolean name="unsteady_sections" valueReference="24" description="Add the attached-flow unsteady section terms (pitch rate, apparent mass) to the quasi-steady table loads" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="dynamic_stall" valueReference="25" description="Dynamic stall layer in every segment (parameters from stall_params_file); false = quasi-static stall on the table" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="lift_stall" valueReference="26" description="Primary lift stall filter (Ahaus-Peters / ONERA)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="moment_stall" valueReference="27" description="Moment stall filter" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="secondary_stall" valueReference="28" description="Pulse-driven secondary lift stall" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="static_hysteresis" valueReference="29" description="Static hysteresis shift of the reattachment angle" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="sweep_stall_hooks" valueReference="30" description="Sweep (yawed-flow) stall-delay hooks" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="inflow_blade_passage" valueReference="31" description="Peters-He: force the harmonics m &gt;= n_blades with the raw blade sum (off: they alias each blade's own bound-vortex field onto a blade-locked inflow)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Boolean name="hinged_flap" valueReference="32" description="Rigid flapping blades about a hinge at hinge_offset (flap_inertia, flap_spring, precone); false = rigid blades" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <String name="airfoil_file" valueReference="33" description="Static airfoil table (CSV or C81), a path relative to the FMU's resources folder" causality="parameter" variability="fixed" initial="exact">
      <Start value="naca0012.csv"/>
    </String>
    <String name="stall_params_file" valueReference="34" description="Stall-parameter file (JSON, as written by the identify tool), relative to the resources folder" causality="parameter" variability="fixed" initial="exact">
      <Start value="naca0012_stall.json"/>
    </String>
    <String name="blade_file" valueReference="35" description="Blade definition (CSV: r_R, chord, twist_deg, airfoil, stall_params[, sweep_offset, droop_offset] per station), relative to the resources folder; it wins over chord, twist, root_cutout, airfoil_file and stall_params_file. Empty = the rectangular blade of those parameters" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <Float64 name="r" valueReference="36" description="Centre radius of each segment" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="m">
      <Dimension valueReference="19"/>
    </Float64>
    <Float64 name="dr" valueReference="46" description="Width of each segment" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="m">
      <Dimension valueReference="19"/>
    </Float64>
    <Float64 name="segment_chord" valueReference="56" description="Chord at the centre of segment (per segment)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="m">
      <Dimension valueReference="19"/>
    </Float64>
    <Float64 name="segment_twist" valueReference="66" description="Built-in pitch relative to the collective (pitch = collective + twist + cyclic) at the centre of segment (per segment)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="rad in deg">
      <Dimension valueReference="19"/>
    </Float64>
    <Float64 name="segment_sweep_offset" valueReference="76" description="Quarter chord aft of the pitch axis at the centre of segment (per segment)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="m">
      <Dimension valueReference="19"/>
    </Float64>
    <Float64 name="segment_droop_offset" valueReference="86" description="Quarter chord below the pitch axis at the centre of segment (per segment)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="m">
      <Dimension valueReference="19"/>
    </Float64>
    <Float64 name="segment_sweep_angle" valueReference="96" description="Local sweep angle of the quarter-chord line (positive aft) at segment (per segment)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="rad in deg">
      <Dimension valueReference="19"/>
    </Float64>
    <Float64 name="thrust" valueReference="106" description="Rotor thrust along the shaft (sum of f_normal dr)" causality="output" variability="continuous" initial="calculated" declaredType="N"/>
    <Float64 name="CT" valueReference="107" description="Thrust coefficient T/(rho pi R^2 (Omega R)^2)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="torque" valueReference="108" description="Rotor (aerodynamic) torque" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="power" valueReference="109" description="Rotor power Omega * torque" causality="output" variability="continuous" initial="calculated" declaredType="W"/>
    <Float64 name="inflow_mean" valueReference="110" description="Mean induced inflow ratio lambda_m, positive down" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="hub_roll_moment" valueReference="111" description="Hub roll moment transmitted to the hub (rigid blades: lift moment; hinged: the hinges' spring moments and offset-hinge shear times the offset), positive for more lift on the advancing side" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="hub_pitch_moment" valueReference="112" description="Hub pitch moment, positive nose-up" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Float64 name="azimuth" valueReference="113" description="Azimuth of blade 1 in [0, 2 pi), 0 = downstream (tail); blade q leads by 2 pi (q-1)/Q" causality="output" variability="continuous" initial="calculated" declaredType="rad in deg"/>
    <Float64 name="inflow_state" valueReference="114" description="Inflow states over Omega R (Peters-He order: cosine block by harmonic and radial index, then sine; Pitt-Peters: lambda_0, lambda_s, lambda_c; 0 when inactive)" causality="output" variability="continuous" initial="calculated">
      <Dimension start="28"/>
    </Float64>
    <Float64 name="flap_angle" valueReference="142" description="Flap angle beta from the disk plane, positive up (hinged_flap; rigid blades: the precone) (per blade)" causality="output" variability="continuous" initial="calculated" declaredType="rad in deg">
      <Dimension valueReference="18"/>
    </Float64>
    <Float64 name="CL" valueReference="146" description="Section lift coefficient (local dynamic pressure) (blade, segment)" causality="output" variability="continuous" initial="calculated">
      <Dimension valueReference="18"/>
      <Dimension valueReference="19"/>
    </Float64>
    <Float64 name="CD" valueReference="186" description="Section drag coefficient (blade, segment)" causality="output" variability="continuous" initial="calculated">
      <Dimension valueReference="18"/>
      <Dimension valueReference="19"/>
    </Float64>
    <Float64 name="CM" valueReference="226" description="Section quarter-chord moment coefficient, nose-up positive (blade, segment)" causality="output" variability="continuous" initial="calculated">
      <Dimension valueReference="18"/>
      <Dimension valueReference="19"/>
    </Float64>
    <Float64 name="alpha" valueReference="266" description="Section angle of attack (blade, segment)" causality="output" variability="continuous" initial="calculated" declaredType="rad in deg">
      <Dimension valueReference="18"/>
      <Dimension valueReference="19"/>
    </Float64>
    <Float64 name="f_normal" valueReference="306" description="Section force per span normal to the disk, positive along thrust (blade, segment)" causality="output" variability="continuous" initial="calculated" declaredType="N/m">
      <Dimension valueReference="18"/>
      <Dimension valueReference="19"/>
    </Float64>
    <Float64 name="f_inplane" valueReference="346" description="Section force per span in the disk plane, positive opposing the blade motion (blade, segment)" causality="output" variability="continuous" initial="calculated" declaredType="N/m">
      <Dimension valueReference="18"/>
      <Dimension valueReference="19"/>
    </Float64>
    <Float64 name="m_pitch" valueReference="386" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade) (blade, segment)" causality="output" variability="continuous" initial="calculated" declaredType="N.m/m">
      <Dimension valueReference="18"/>
      <Dimension valueReference="19"/>
    </Float64>
    <Float64 name="sweep" valueReference="426" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j] (blade, segment)" causality="output" variability="continuous" initial="calculated" declaredType="rad in deg">
      <Dimension valueReference="18"/>
      <Dimension valueReference="19"/>
    </Float64>
    <Float64 name="mach" valueReference="466" description="Section Mach number (blade, segment)" causality="output" variability="continuous" initial="calculated">
      <Dimension valueReference="18"/>
      <Dimension valueReference="19"/>
    </Float64>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="106"/>
    <Output valueReference="107"/>
    <Output valueReference="108"/>
    <Output valueReference="109"/>
    <Output valueReference="110"/>
    <Output valueReference="111"/>
    <Output valueReference="112"/>
    <Output valueReference="113"/>
    <Output valueReference="114"/>
    <Output valueReference="142"/>
    <Output valueReference="146"/>
    <Output valueReference="186"/>
    <Output valueReference="226"/>
    <Output valueReference="266"/>
    <Output valueReference="306"/>
    <Output valueReference="346"/>
    <Output valueReference="386"/>
    <Output valueReference="426"/>
    <Output valueReference="466"/>
    <InitialUnknown valueReference="36"/>
    <InitialUnknown valueReference="46"/>
    <InitialUnknown valueReference="56"/>
    <InitialUnknown valueReference="66"/>
    <InitialUnknown valueReference="76"/>
    <InitialUnknown valueReference="86"/>
    <InitialUnknown valueReference="96"/>
    <InitialUnknown valueReference="106"/>
    <InitialUnknown valueReference="107"/>
    <InitialUnknown valueReference="108"/>
    <InitialUnknown valueReference="109"/>
    <InitialUnknown valueReference="110"/>
    <InitialUnknown valueReference="111"/>
    <InitialUnknown valueReference="112"/>
    <InitialUnknown valueReference="113"/>
    <InitialUnknown valueReference="114"/>
    <InitialUnknown valueReference="142"/>
    <InitialUnknown valueReference="146"/>
    <InitialUnknown valueReference="186"/>
    <InitialUnknown valueReference="226"/>
    <InitialUnknown valueReference="266"/>
    <InitialUnknown valueReference="306"/>
    <InitialUnknown valueReference="346"/>
    <InitialUnknown valueReference="386"/>
    <InitialUnknown valueReference="426"/>
    <InitialUnknown valueReference="466"/>
  </ModelStructure>
</fmiModelDescription>
