<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="RotorAirloads" guid="{64f2f367-aaa3-4f6a-a06d-d18813685e28}" description="Rotor airloads with dynamic stall (Peters / Ahaus / Modarres line of work): 4 blades x 10 segments" version="0.4.0-dev" license="MIT" generationTool="rotor-airloads fmu-pack 0.4.0-dev" generationDateAndTime="2026-12-13T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="RotorAirloads" canHandleVariableCommunicationStepSize="true" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true"/>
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
  <LogCategories>
    <Category name="logEvents" description="Information: initialisation, resource loading, configuration"/>
    <Category name="logStatusWarning" description="Warnings: e.g. the momentum closure hit its floor"/>
    <Category name="logStatusError" description="Errors: bad input, wrong calls, bad resources, divergence"/>
    <Category name="logStatusFatal" description="Fatal errors: internal failures"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="0.5" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="collective" valueReference="0" description="Collective pitch theta_0 at 0.75 R" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-0.3490658503988659" max="0.6981317007977318" start="0.13962634015954636"/>
    </ScalarVariable>
    <ScalarVariable name="cyclic_cos" valueReference="1" description="Cyclic pitch theta_1c (pitch = ... + theta_1c cos psi)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-0.3490658503988659" max="0.3490658503988659" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="cyclic_sin" valueReference="2" description="Cyclic pitch theta_1s (pitch = ... + theta_1s sin psi)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-0.3490658503988659" max="0.3490658503988659" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="Omega" valueReference="3" description="Rotor speed (counter-clockwise seen from above)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" min="1" max="2000" start="221.27"/>
    </ScalarVariable>
    <ScalarVariable name="V_inf" valueReference="4" description="Free-stream speed" causality="input" variability="continuous">
      <Real unit="m/s" min="0" max="200" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="shaft_angle" valueReference="5" description="Shaft angle, positive nose-up (aft tilt)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="radius" valueReference="6" description="Rotor radius R" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.05" max="50" start="0.860552"/>
    </ScalarVariable>
    <ScalarVariable name="chord" valueReference="7" description="Blade chord (constant)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="5" start="0.06604"/>
    </ScalarVariable>
    <ScalarVariable name="root_cutout" valueReference="8" description="Root cutout as a fraction of R (the aerodynamic blade starts there)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.9" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="twist" valueReference="9" description="Linear twist per unit r/R (tip minus hub-centre pitch), zero at 0.75 R" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1.0471975511965976" max="1.0471975511965976" start="-0.13962634015954636"/>
    </ScalarVariable>
    <ScalarVariable name="rho" valueReference="10" description="Air density" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg/m3" min="0.01" max="3" start="1.225"/>
    </ScalarVariable>
    <ScalarVariable name="speed_of_sound" valueReference="11" description="Speed of sound" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" min="100" max="500" start="340.3"/>
    </ScalarVariable>
    <ScalarVariable name="max_azimuth_step" valueReference="12" description="Largest internal integration step in azimuth (Omega dt)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0001" max="0.17453292519943295" start="0.06981317007977318"/>
    </ScalarVariable>
    <ScalarVariable name="inflow_m11" valueReference="13" description="Apparent mass of the mean-inflow equation (Pitt-Peters 128/(75 pi); 8/(3 pi) for Peters-He)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2" start="0.5432488724203361"/>
    </ScalarVariable>
    <ScalarVariable name="flap_inertia" valueReference="14" description="Blade flap inertia about the hinge I_b (hinged_flap; the default gives Lock number 8 on the default rotor)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.000001" max="100000" start="0.0318"/>
    </ScalarVariable>
    <ScalarVariable name="flap_spring" valueReference="15" description="Flap hinge spring K_beta about the precone (hinged_flap; 0 = articulated)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" max="100000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hinge_offset" valueReference="16" description="Flap hinge offset e as a fraction of R (hinged_flap; inboard of the root cutout): the blade flaps about the hinge, which passes a hub moment; 0 = hinge on the shaft" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.9" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="precone" valueReference="17" description="Precone, up: the rigid blades' cone angle, the angle at which a hinged blade's flap spring is relaxed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-0.3490658503988659" max="0.3490658503988659" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="n_blades" valueReference="18" description="Number of blades (fixed when the FMU is packaged: fmu-pack --blades)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="4" max="4" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="n_segments" valueReference="19" description="Segments per blade (fixed when the FMU is packaged: fmu-pack --segments)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="10" max="10" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="inflow_model" valueReference="20" description="Inflow model: 0 = dynamic uniform (Pitt-Peters mean-inflow row), 1 = Pitt-Peters (3 states), 2 = Peters-He" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="inflow_states" valueReference="21" description="Peters-He states: 3, 6, 10, 15, 21 or 28 (highest radial power 1..6)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="3" max="28" start="15"/>
    </ScalarVariable>
    <ScalarVariable name="radial_coupling" valueReference="22" description="Radial coupling of the stall layer (a reconstruction): 0 = off (independent strips), 1 = sweep only (yawed-flow stall delay), 2 = sweep and spanwise convection of the shed stall vortex" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="segment_spacing" valueReference="23" description="Segment spacing from the root cutout to the tip: 0 = equal widths, 1 = equal annulus areas, 2 = cosine toward the tip" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="unsteady_sections" valueReference="24" description="Add the attached-flow unsteady section terms (pitch rate, apparent mass) to the quasi-steady table loads" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="dynamic_stall" valueReference="25" description="Dynamic stall layer in every segment (parameters from stall_params_file); false = quasi-static stall on the table" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="lift_stall" valueReference="26" description="Primary lift stall filter (Ahaus-Peters / ONERA)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="moment_stall" valueReference="27" description="Moment stall filter" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="secondary_stall" valueReference="28" description="Pulse-driven secondary lift stall" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="static_hysteresis" valueReference="29" description="Static hysteresis shift of the reattachment angle" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="sweep_stall_hooks" valueReference="30" description="Sweep (yawed-flow) stall-delay hooks" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="inflow_blade_passage" valueReference="31" description="Peters-He: force the harmonics m &gt;= n_blades with the raw blade sum (off: they alias each blade's own bound-vortex field onto a blade-locked inflow)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="hinged_flap" valueReference="32" description="Rigid flapping blades about a hinge at hinge_offset (flap_inertia, flap_spring, precone); false = rigid blades" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="airfoil_file" valueReference="33" description="Static airfoil table (CSV or C81), a path relative to the FMU's resources folder" causality="parameter" variability="fixed" initial="exact">
      <String start="naca0012.csv"/>
    </ScalarVariable>
    <ScalarVariable name="stall_params_file" valueReference="34" description="Stall-parameter file (JSON, as written by the identify tool), relative to the resources folder" causality="parameter" variability="fixed" initial="exact">
      <String start="naca0012_stall.json"/>
    </ScalarVariable>
    <ScalarVariable name="blade_file" valueReference="35" description="Blade definition (CSV: r_R, chord, twist_deg, airfoil, stall_params[, sweep_offset, droop_offset] per station), relative to the resources folder; it wins over chord, twist, root_cutout, airfoil_file and stall_params_file. Empty = the rectangular blade of those parameters" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="r[1]" valueReference="36" description="Centre radius of segment 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r[2]" valueReference="37" description="Centre radius of segment 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r[3]" valueReference="38" description="Centre radius of segment 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r[4]" valueReference="39" description="Centre radius of segment 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r[5]" valueReference="40" description="Centre radius of segment 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r[6]" valueReference="41" description="Centre radius of segment 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r[7]" valueReference="42" description="Centre radius of segment 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r[8]" valueReference="43" description="Centre radius of segment 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r[9]" valueReference="44" description="Centre radius of segment 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="r[10]" valueReference="45" description="Centre radius of segment 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dr[1]" valueReference="46" description="Width of segment 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dr[2]" valueReference="47" description="Width of segment 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dr[3]" valueReference="48" description="Width of segment 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dr[4]" valueReference="49" description="Width of segment 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dr[5]" valueReference="50" description="Width of segment 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dr[6]" valueReference="51" description="Width of segment 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dr[7]" valueReference="52" description="Width of segment 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dr[8]" valueReference="53" description="Width of segment 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dr[9]" valueReference="54" description="Width of segment 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dr[10]" valueReference="55" description="Width of segment 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="chord[1]" valueReference="56" description="Chord at the centre of segment 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="chord[2]" valueReference="57" description="Chord at the centre of segment 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="chord[3]" valueReference="58" description="Chord at the centre of segment 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="chord[4]" valueReference="59" description="Chord at the centre of segment 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="chord[5]" valueReference="60" description="Chord at the centre of segment 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="chord[6]" valueReference="61" description="Chord at the centre of segment 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="chord[7]" valueReference="62" description="Chord at the centre of segment 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="chord[8]" valueReference="63" description="Chord at the centre of segment 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="chord[9]" valueReference="64" description="Chord at the centre of segment 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="chord[10]" valueReference="65" description="Chord at the centre of segment 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="twist[1]" valueReference="66" description="Built-in pitch relative to the collective (pitch = collective + twist + cyclic) at the centre of segment 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="twist[2]" valueReference="67" description="Built-in pitch relative to the collective (pitch = collective + twist + cyclic) at the centre of segment 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="twist[3]" valueReference="68" description="Built-in pitch relative to the collective (pitch = collective + twist + cyclic) at the centre of segment 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="twist[4]" valueReference="69" description="Built-in pitch relative to the collective (pitch = collective + twist + cyclic) at the centre of segment 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="twist[5]" valueReference="70" description="Built-in pitch relative to the collective (pitch = collective + twist + cyclic) at the centre of segment 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="twist[6]" valueReference="71" description="Built-in pitch relative to the collective (pitch = collective + twist + cyclic) at the centre of segment 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="twist[7]" valueReference="72" description="Built-in pitch relative to the collective (pitch = collective + twist + cyclic) at the centre of segment 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="twist[8]" valueReference="73" description="Built-in pitch relative to the collective (pitch = collective + twist + cyclic) at the centre of segment 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="twist[9]" valueReference="74" description="Built-in pitch relative to the collective (pitch = collective + twist + cyclic) at the centre of segment 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="twist[10]" valueReference="75" description="Built-in pitch relative to the collective (pitch = collective + twist + cyclic) at the centre of segment 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep_offset[1]" valueReference="76" description="Quarter chord aft of the pitch axis at the centre of segment 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sweep_offset[2]" valueReference="77" description="Quarter chord aft of the pitch axis at the centre of segment 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sweep_offset[3]" valueReference="78" description="Quarter chord aft of the pitch axis at the centre of segment 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sweep_offset[4]" valueReference="79" description="Quarter chord aft of the pitch axis at the centre of segment 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sweep_offset[5]" valueReference="80" description="Quarter chord aft of the pitch axis at the centre of segment 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sweep_offset[6]" valueReference="81" description="Quarter chord aft of the pitch axis at the centre of segment 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sweep_offset[7]" valueReference="82" description="Quarter chord aft of the pitch axis at the centre of segment 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sweep_offset[8]" valueReference="83" description="Quarter chord aft of the pitch axis at the centre of segment 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sweep_offset[9]" valueReference="84" description="Quarter chord aft of the pitch axis at the centre of segment 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sweep_offset[10]" valueReference="85" description="Quarter chord aft of the pitch axis at the centre of segment 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="droop_offset[1]" valueReference="86" description="Quarter chord below the pitch axis at the centre of segment 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="droop_offset[2]" valueReference="87" description="Quarter chord below the pitch axis at the centre of segment 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="droop_offset[3]" valueReference="88" description="Quarter chord below the pitch axis at the centre of segment 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="droop_offset[4]" valueReference="89" description="Quarter chord below the pitch axis at the centre of segment 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="droop_offset[5]" valueReference="90" description="Quarter chord below the pitch axis at the centre of segment 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="droop_offset[6]" valueReference="91" description="Quarter chord below the pitch axis at the centre of segment 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="droop_offset[7]" valueReference="92" description="Quarter chord below the pitch axis at the centre of segment 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="droop_offset[8]" valueReference="93" description="Quarter chord below the pitch axis at the centre of segment 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="droop_offset[9]" valueReference="94" description="Quarter chord below the pitch axis at the centre of segment 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="droop_offset[10]" valueReference="95" description="Quarter chord below the pitch axis at the centre of segment 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="sweep_angle[1]" valueReference="96" description="Local sweep angle of the quarter-chord line (positive aft) at segment 1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep_angle[2]" valueReference="97" description="Local sweep angle of the quarter-chord line (positive aft) at segment 2" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep_angle[3]" valueReference="98" description="Local sweep angle of the quarter-chord line (positive aft) at segment 3" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep_angle[4]" valueReference="99" description="Local sweep angle of the quarter-chord line (positive aft) at segment 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep_angle[5]" valueReference="100" description="Local sweep angle of the quarter-chord line (positive aft) at segment 5" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep_angle[6]" valueReference="101" description="Local sweep angle of the quarter-chord line (positive aft) at segment 6" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep_angle[7]" valueReference="102" description="Local sweep angle of the quarter-chord line (positive aft) at segment 7" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep_angle[8]" valueReference="103" description="Local sweep angle of the quarter-chord line (positive aft) at segment 8" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep_angle[9]" valueReference="104" description="Local sweep angle of the quarter-chord line (positive aft) at segment 9" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep_angle[10]" valueReference="105" description="Local sweep angle of the quarter-chord line (positive aft) at segment 10" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="thrust" valueReference="106" description="Rotor thrust along the shaft (sum of f_normal dr)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="CT" valueReference="107" description="Thrust coefficient T/(rho pi R^2 (Omega R)^2)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="torque" valueReference="108" description="Rotor (aerodynamic) torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="power" valueReference="109" description="Rotor power Omega * torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="W"/>
    </ScalarVariable>
    <ScalarVariable name="inflow_mean" valueReference="110" description="Mean induced inflow ratio lambda_m, positive down" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="hub_roll_moment" valueReference="111" description="Hub roll moment transmitted to the hub (rigid blades: lift moment; hinged: the hinges' spring moments and offset-hinge shear times the offset), positive for more lift on the advancing side" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="hub_pitch_moment" valueReference="112" description="Hub pitch moment, positive nose-up" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="azimuth" valueReference="113" description="Azimuth of blade 1 in [0, 2 pi), 0 = downstream (tail); blade q leads by 2 pi (q-1)/Q" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="inflow_state[1]" valueReference="114" description="Inflow state 1 over Omega R (Peters-He order: cosine block by harmonic and radial index, then sine; Pitt-Peters: lambda_0, lambda_s, lambda_c; 0 when inactive)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="inflow_state[2]" valueReference="115" description="Inflow state 2 over Omega R (Peters-He order: cosine block by harmonic and radial index, then sine; Pitt-Peters: lambda_0, lambda_s, lambda_c; 0 when inactive)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="inflow_state[3]" valueReference="116" description="Inflow state 3 over Omega R (Peters-He order: cosine block by harmonic and radial index, then sine; Pitt-Peters: lambda_0, lambda_s, lambda_c; 0 when inactive)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="inflow_state[4]" valueReference="117" description="Inflow state 4 over Omega R (Peters-He order: cosine block by harmonic and radial index, then sine; Pitt-Peters: lambda_0, lambda_s, lambda_c; 0 when inactive)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="inflow_state[5]" valueReference="118" description="Inflow state 5 over Omega R (Peters-He order: cosine block by harmonic and radial index, then sine; Pitt-Peters: lambda_0, lambda_s, lambda_c; 0 when inactive)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="inflow_state[6]" valueReference="119" description="Inflow state 6 over Omega R (Peters-He order: cosine block by harmonic and radial index, then sine; Pitt-Peters: lambda_0, lambda_s, lambda_c; 0 when inactive)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="inflow_state[7]" valueReference="120" description="Inflow state 7 over Omega R (Peters-He order: cosine block by harmonic and radial index, then sine; Pitt-Peters: lambda_0, lambda_s, lambda_c; 0 when inactive)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="inflow_state[8]" valueReference="121" description="Inflow state 8 over Omega R (Peters-He order: cosine block by harmonic and radial index, then sine; Pitt-Peters: lambda_0, lambda_s, lambda_c; 0 when inactive)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="inflow_state[9]" valueReference="122" description="Inflow state 9 over Omega R (Peters-He order: cosine block by harmonic and radial index, then sine; Pitt-Peters: lambda_0, lambda_s, lambda_c; 0 when inactive)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="inflow_state[10]" valueReference="123" description="Inflow state 10 over Omega R (Peters-He order: cosine block by harmonic and radial index, then sine; Pitt-Peters: lambda_0, lambda_s, lambda_c; 0 when inactive)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="inflow_state[11]" valueReference="124" description="Inflow state 11 over Omega R (Peters-He order: cosine block by harmonic and radial index, then sine; Pitt-Peters: lambda_0, lambda_s, lambda_c; 0 when inactive)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="inflow_state[12]" valueReference="125" description="Inflow state 12 over Omega R (Peters-He order: cosine block by harmonic and radial index, then sine; Pitt-Peters: lambda_0, lambda_s, lambda_c; 0 when inactive)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="inflow_state[13]" valueReference="126" description="Inflow state 13 over Omega R (Peters-He order: cosine block by harmonic and radial index, then sine; Pitt-Peters: lambda_0, lambda_s, lambda_c; 0 when inactive)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="inflow_state[14]" valueReference="127" description="Inflow state 14 over Omega R (Peters-He order: cosine block by harmonic and radial index, then sine; Pitt-Peters: lambda_0, lambda_s, lambda_c; 0 when inactive)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="inflow_state[15]" valueReference="128" description="Inflow state 15 over Omega R (Peters-He order: cosine block by harmonic and radial index, then sine; Pitt-Peters: lambda_0, lambda_s, lambda_c; 0 when inactive)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="inflow_state[16]" valueReference="129" description="Inflow state 16 over Omega R (Peters-He order: cosine block by harmonic and radial index, then sine; Pitt-Peters: lambda_0, lambda_s, lambda_c; 0 when inactive)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="inflow_state[17]" valueReference="130" description="Inflow state 17 over Omega R (Peters-He order: cosine block by harmonic and radial index, then sine; Pitt-Peters: lambda_0, lambda_s, lambda_c; 0 when inactive)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="inflow_state[18]" valueReference="131" description="Inflow state 18 over Omega R (Peters-He order: cosine block by harmonic and radial index, then sine; Pitt-Peters: lambda_0, lambda_s, lambda_c; 0 when inactive)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="inflow_state[19]" valueReference="132" description="Inflow state 19 over Omega R (Peters-He order: cosine block by harmonic and radial index, then sine; Pitt-Peters: lambda_0, lambda_s, lambda_c; 0 when inactive)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="inflow_state[20]" valueReference="133" description="Inflow state 20 over Omega R (Peters-He order: cosine block by harmonic and radial index, then sine; Pitt-Peters: lambda_0, lambda_s, lambda_c; 0 when inactive)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="inflow_state[21]" valueReference="134" description="Inflow state 21 over Omega R (Peters-He order: cosine block by harmonic and radial index, then sine; Pitt-Peters: lambda_0, lambda_s, lambda_c; 0 when inactive)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="inflow_state[22]" valueReference="135" description="Inflow state 22 over Omega R (Peters-He order: cosine block by harmonic and radial index, then sine; Pitt-Peters: lambda_0, lambda_s, lambda_c; 0 when inactive)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="inflow_state[23]" valueReference="136" description="Inflow state 23 over Omega R (Peters-He order: cosine block by harmonic and radial index, then sine; Pitt-Peters: lambda_0, lambda_s, lambda_c; 0 when inactive)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="inflow_state[24]" valueReference="137" description="Inflow state 24 over Omega R (Peters-He order: cosine block by harmonic and radial index, then sine; Pitt-Peters: lambda_0, lambda_s, lambda_c; 0 when inactive)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="inflow_state[25]" valueReference="138" description="Inflow state 25 over Omega R (Peters-He order: cosine block by harmonic and radial index, then sine; Pitt-Peters: lambda_0, lambda_s, lambda_c; 0 when inactive)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="inflow_state[26]" valueReference="139" description="Inflow state 26 over Omega R (Peters-He order: cosine block by harmonic and radial index, then sine; Pitt-Peters: lambda_0, lambda_s, lambda_c; 0 when inactive)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="inflow_state[27]" valueReference="140" description="Inflow state 27 over Omega R (Peters-He order: cosine block by harmonic and radial index, then sine; Pitt-Peters: lambda_0, lambda_s, lambda_c; 0 when inactive)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="inflow_state[28]" valueReference="141" description="Inflow state 28 over Omega R (Peters-He order: cosine block by harmonic and radial index, then sine; Pitt-Peters: lambda_0, lambda_s, lambda_c; 0 when inactive)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="flap_angle[1]" valueReference="142" description="Flap angle beta from the disk plane, positive up (hinged_flap; rigid blades: the precone), blade 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="flap_angle[2]" valueReference="143" description="Flap angle beta from the disk plane, positive up (hinged_flap; rigid blades: the precone), blade 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="flap_angle[3]" valueReference="144" description="Flap angle beta from the disk plane, positive up (hinged_flap; rigid blades: the precone), blade 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="flap_angle[4]" valueReference="145" description="Flap angle beta from the disk plane, positive up (hinged_flap; rigid blades: the precone), blade 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="CL[1,1]" valueReference="146" description="Section lift coefficient (local dynamic pressure), blade 1, segment 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[1,2]" valueReference="147" description="Section lift coefficient (local dynamic pressure), blade 1, segment 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[1,3]" valueReference="148" description="Section lift coefficient (local dynamic pressure), blade 1, segment 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[1,4]" valueReference="149" description="Section lift coefficient (local dynamic pressure), blade 1, segment 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[1,5]" valueReference="150" description="Section lift coefficient (local dynamic pressure), blade 1, segment 5" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[1,6]" valueReference="151" description="Section lift coefficient (local dynamic pressure), blade 1, segment 6" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[1,7]" valueReference="152" description="Section lift coefficient (local dynamic pressure), blade 1, segment 7" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[1,8]" valueReference="153" description="Section lift coefficient (local dynamic pressure), blade 1, segment 8" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[1,9]" valueReference="154" description="Section lift coefficient (local dynamic pressure), blade 1, segment 9" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[1,10]" valueReference="155" description="Section lift coefficient (local dynamic pressure), blade 1, segment 10" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[2,1]" valueReference="156" description="Section lift coefficient (local dynamic pressure), blade 2, segment 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[2,2]" valueReference="157" description="Section lift coefficient (local dynamic pressure), blade 2, segment 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[2,3]" valueReference="158" description="Section lift coefficient (local dynamic pressure), blade 2, segment 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[2,4]" valueReference="159" description="Section lift coefficient (local dynamic pressure), blade 2, segment 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[2,5]" valueReference="160" description="Section lift coefficient (local dynamic pressure), blade 2, segment 5" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[2,6]" valueReference="161" description="Section lift coefficient (local dynamic pressure), blade 2, segment 6" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[2,7]" valueReference="162" description="Section lift coefficient (local dynamic pressure), blade 2, segment 7" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[2,8]" valueReference="163" description="Section lift coefficient (local dynamic pressure), blade 2, segment 8" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[2,9]" valueReference="164" description="Section lift coefficient (local dynamic pressure), blade 2, segment 9" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[2,10]" valueReference="165" description="Section lift coefficient (local dynamic pressure), blade 2, segment 10" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[3,1]" valueReference="166" description="Section lift coefficient (local dynamic pressure), blade 3, segment 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[3,2]" valueReference="167" description="Section lift coefficient (local dynamic pressure), blade 3, segment 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[3,3]" valueReference="168" description="Section lift coefficient (local dynamic pressure), blade 3, segment 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[3,4]" valueReference="169" description="Section lift coefficient (local dynamic pressure), blade 3, segment 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[3,5]" valueReference="170" description="Section lift coefficient (local dynamic pressure), blade 3, segment 5" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[3,6]" valueReference="171" description="Section lift coefficient (local dynamic pressure), blade 3, segment 6" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[3,7]" valueReference="172" description="Section lift coefficient (local dynamic pressure), blade 3, segment 7" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[3,8]" valueReference="173" description="Section lift coefficient (local dynamic pressure), blade 3, segment 8" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[3,9]" valueReference="174" description="Section lift coefficient (local dynamic pressure), blade 3, segment 9" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[3,10]" valueReference="175" description="Section lift coefficient (local dynamic pressure), blade 3, segment 10" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[4,1]" valueReference="176" description="Section lift coefficient (local dynamic pressure), blade 4, segment 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[4,2]" valueReference="177" description="Section lift coefficient (local dynamic pressure), blade 4, segment 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[4,3]" valueReference="178" description="Section lift coefficient (local dynamic pressure), blade 4, segment 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[4,4]" valueReference="179" description="Section lift coefficient (local dynamic pressure), blade 4, segment 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[4,5]" valueReference="180" description="Section lift coefficient (local dynamic pressure), blade 4, segment 5" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[4,6]" valueReference="181" description="Section lift coefficient (local dynamic pressure), blade 4, segment 6" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[4,7]" valueReference="182" description="Section lift coefficient (local dynamic pressure), blade 4, segment 7" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[4,8]" valueReference="183" description="Section lift coefficient (local dynamic pressure), blade 4, segment 8" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[4,9]" valueReference="184" description="Section lift coefficient (local dynamic pressure), blade 4, segment 9" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CL[4,10]" valueReference="185" description="Section lift coefficient (local dynamic pressure), blade 4, segment 10" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[1,1]" valueReference="186" description="Section drag coefficient, blade 1, segment 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[1,2]" valueReference="187" description="Section drag coefficient, blade 1, segment 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[1,3]" valueReference="188" description="Section drag coefficient, blade 1, segment 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[1,4]" valueReference="189" description="Section drag coefficient, blade 1, segment 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[1,5]" valueReference="190" description="Section drag coefficient, blade 1, segment 5" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[1,6]" valueReference="191" description="Section drag coefficient, blade 1, segment 6" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[1,7]" valueReference="192" description="Section drag coefficient, blade 1, segment 7" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[1,8]" valueReference="193" description="Section drag coefficient, blade 1, segment 8" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[1,9]" valueReference="194" description="Section drag coefficient, blade 1, segment 9" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[1,10]" valueReference="195" description="Section drag coefficient, blade 1, segment 10" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[2,1]" valueReference="196" description="Section drag coefficient, blade 2, segment 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[2,2]" valueReference="197" description="Section drag coefficient, blade 2, segment 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[2,3]" valueReference="198" description="Section drag coefficient, blade 2, segment 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[2,4]" valueReference="199" description="Section drag coefficient, blade 2, segment 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[2,5]" valueReference="200" description="Section drag coefficient, blade 2, segment 5" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[2,6]" valueReference="201" description="Section drag coefficient, blade 2, segment 6" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[2,7]" valueReference="202" description="Section drag coefficient, blade 2, segment 7" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[2,8]" valueReference="203" description="Section drag coefficient, blade 2, segment 8" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[2,9]" valueReference="204" description="Section drag coefficient, blade 2, segment 9" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[2,10]" valueReference="205" description="Section drag coefficient, blade 2, segment 10" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[3,1]" valueReference="206" description="Section drag coefficient, blade 3, segment 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[3,2]" valueReference="207" description="Section drag coefficient, blade 3, segment 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[3,3]" valueReference="208" description="Section drag coefficient, blade 3, segment 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[3,4]" valueReference="209" description="Section drag coefficient, blade 3, segment 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[3,5]" valueReference="210" description="Section drag coefficient, blade 3, segment 5" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[3,6]" valueReference="211" description="Section drag coefficient, blade 3, segment 6" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[3,7]" valueReference="212" description="Section drag coefficient, blade 3, segment 7" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[3,8]" valueReference="213" description="Section drag coefficient, blade 3, segment 8" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[3,9]" valueReference="214" description="Section drag coefficient, blade 3, segment 9" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[3,10]" valueReference="215" description="Section drag coefficient, blade 3, segment 10" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[4,1]" valueReference="216" description="Section drag coefficient, blade 4, segment 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[4,2]" valueReference="217" description="Section drag coefficient, blade 4, segment 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[4,3]" valueReference="218" description="Section drag coefficient, blade 4, segment 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[4,4]" valueReference="219" description="Section drag coefficient, blade 4, segment 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[4,5]" valueReference="220" description="Section drag coefficient, blade 4, segment 5" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[4,6]" valueReference="221" description="Section drag coefficient, blade 4, segment 6" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[4,7]" valueReference="222" description="Section drag coefficient, blade 4, segment 7" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[4,8]" valueReference="223" description="Section drag coefficient, blade 4, segment 8" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[4,9]" valueReference="224" description="Section drag coefficient, blade 4, segment 9" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CD[4,10]" valueReference="225" description="Section drag coefficient, blade 4, segment 10" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[1,1]" valueReference="226" description="Section quarter-chord moment coefficient, nose-up positive, blade 1, segment 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[1,2]" valueReference="227" description="Section quarter-chord moment coefficient, nose-up positive, blade 1, segment 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[1,3]" valueReference="228" description="Section quarter-chord moment coefficient, nose-up positive, blade 1, segment 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[1,4]" valueReference="229" description="Section quarter-chord moment coefficient, nose-up positive, blade 1, segment 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[1,5]" valueReference="230" description="Section quarter-chord moment coefficient, nose-up positive, blade 1, segment 5" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[1,6]" valueReference="231" description="Section quarter-chord moment coefficient, nose-up positive, blade 1, segment 6" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[1,7]" valueReference="232" description="Section quarter-chord moment coefficient, nose-up positive, blade 1, segment 7" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[1,8]" valueReference="233" description="Section quarter-chord moment coefficient, nose-up positive, blade 1, segment 8" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[1,9]" valueReference="234" description="Section quarter-chord moment coefficient, nose-up positive, blade 1, segment 9" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[1,10]" valueReference="235" description="Section quarter-chord moment coefficient, nose-up positive, blade 1, segment 10" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[2,1]" valueReference="236" description="Section quarter-chord moment coefficient, nose-up positive, blade 2, segment 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[2,2]" valueReference="237" description="Section quarter-chord moment coefficient, nose-up positive, blade 2, segment 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[2,3]" valueReference="238" description="Section quarter-chord moment coefficient, nose-up positive, blade 2, segment 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[2,4]" valueReference="239" description="Section quarter-chord moment coefficient, nose-up positive, blade 2, segment 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[2,5]" valueReference="240" description="Section quarter-chord moment coefficient, nose-up positive, blade 2, segment 5" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[2,6]" valueReference="241" description="Section quarter-chord moment coefficient, nose-up positive, blade 2, segment 6" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[2,7]" valueReference="242" description="Section quarter-chord moment coefficient, nose-up positive, blade 2, segment 7" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[2,8]" valueReference="243" description="Section quarter-chord moment coefficient, nose-up positive, blade 2, segment 8" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[2,9]" valueReference="244" description="Section quarter-chord moment coefficient, nose-up positive, blade 2, segment 9" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[2,10]" valueReference="245" description="Section quarter-chord moment coefficient, nose-up positive, blade 2, segment 10" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[3,1]" valueReference="246" description="Section quarter-chord moment coefficient, nose-up positive, blade 3, segment 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[3,2]" valueReference="247" description="Section quarter-chord moment coefficient, nose-up positive, blade 3, segment 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[3,3]" valueReference="248" description="Section quarter-chord moment coefficient, nose-up positive, blade 3, segment 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[3,4]" valueReference="249" description="Section quarter-chord moment coefficient, nose-up positive, blade 3, segment 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[3,5]" valueReference="250" description="Section quarter-chord moment coefficient, nose-up positive, blade 3, segment 5" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[3,6]" valueReference="251" description="Section quarter-chord moment coefficient, nose-up positive, blade 3, segment 6" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[3,7]" valueReference="252" description="Section quarter-chord moment coefficient, nose-up positive, blade 3, segment 7" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[3,8]" valueReference="253" description="Section quarter-chord moment coefficient, nose-up positive, blade 3, segment 8" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[3,9]" valueReference="254" description="Section quarter-chord moment coefficient, nose-up positive, blade 3, segment 9" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[3,10]" valueReference="255" description="Section quarter-chord moment coefficient, nose-up positive, blade 3, segment 10" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[4,1]" valueReference="256" description="Section quarter-chord moment coefficient, nose-up positive, blade 4, segment 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[4,2]" valueReference="257" description="Section quarter-chord moment coefficient, nose-up positive, blade 4, segment 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[4,3]" valueReference="258" description="Section quarter-chord moment coefficient, nose-up positive, blade 4, segment 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[4,4]" valueReference="259" description="Section quarter-chord moment coefficient, nose-up positive, blade 4, segment 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[4,5]" valueReference="260" description="Section quarter-chord moment coefficient, nose-up positive, blade 4, segment 5" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[4,6]" valueReference="261" description="Section quarter-chord moment coefficient, nose-up positive, blade 4, segment 6" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[4,7]" valueReference="262" description="Section quarter-chord moment coefficient, nose-up positive, blade 4, segment 7" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[4,8]" valueReference="263" description="Section quarter-chord moment coefficient, nose-up positive, blade 4, segment 8" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[4,9]" valueReference="264" description="Section quarter-chord moment coefficient, nose-up positive, blade 4, segment 9" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="CM[4,10]" valueReference="265" description="Section quarter-chord moment coefficient, nose-up positive, blade 4, segment 10" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="alpha[1,1]" valueReference="266" description="Section angle of attack, blade 1, segment 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[1,2]" valueReference="267" description="Section angle of attack, blade 1, segment 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[1,3]" valueReference="268" description="Section angle of attack, blade 1, segment 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[1,4]" valueReference="269" description="Section angle of attack, blade 1, segment 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[1,5]" valueReference="270" description="Section angle of attack, blade 1, segment 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[1,6]" valueReference="271" description="Section angle of attack, blade 1, segment 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[1,7]" valueReference="272" description="Section angle of attack, blade 1, segment 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[1,8]" valueReference="273" description="Section angle of attack, blade 1, segment 8" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[1,9]" valueReference="274" description="Section angle of attack, blade 1, segment 9" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[1,10]" valueReference="275" description="Section angle of attack, blade 1, segment 10" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[2,1]" valueReference="276" description="Section angle of attack, blade 2, segment 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[2,2]" valueReference="277" description="Section angle of attack, blade 2, segment 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[2,3]" valueReference="278" description="Section angle of attack, blade 2, segment 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[2,4]" valueReference="279" description="Section angle of attack, blade 2, segment 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[2,5]" valueReference="280" description="Section angle of attack, blade 2, segment 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[2,6]" valueReference="281" description="Section angle of attack, blade 2, segment 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[2,7]" valueReference="282" description="Section angle of attack, blade 2, segment 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[2,8]" valueReference="283" description="Section angle of attack, blade 2, segment 8" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[2,9]" valueReference="284" description="Section angle of attack, blade 2, segment 9" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[2,10]" valueReference="285" description="Section angle of attack, blade 2, segment 10" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[3,1]" valueReference="286" description="Section angle of attack, blade 3, segment 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[3,2]" valueReference="287" description="Section angle of attack, blade 3, segment 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[3,3]" valueReference="288" description="Section angle of attack, blade 3, segment 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[3,4]" valueReference="289" description="Section angle of attack, blade 3, segment 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[3,5]" valueReference="290" description="Section angle of attack, blade 3, segment 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[3,6]" valueReference="291" description="Section angle of attack, blade 3, segment 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[3,7]" valueReference="292" description="Section angle of attack, blade 3, segment 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[3,8]" valueReference="293" description="Section angle of attack, blade 3, segment 8" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[3,9]" valueReference="294" description="Section angle of attack, blade 3, segment 9" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[3,10]" valueReference="295" description="Section angle of attack, blade 3, segment 10" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[4,1]" valueReference="296" description="Section angle of attack, blade 4, segment 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[4,2]" valueReference="297" description="Section angle of attack, blade 4, segment 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[4,3]" valueReference="298" description="Section angle of attack, blade 4, segment 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[4,4]" valueReference="299" description="Section angle of attack, blade 4, segment 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[4,5]" valueReference="300" description="Section angle of attack, blade 4, segment 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[4,6]" valueReference="301" description="Section angle of attack, blade 4, segment 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[4,7]" valueReference="302" description="Section angle of attack, blade 4, segment 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[4,8]" valueReference="303" description="Section angle of attack, blade 4, segment 8" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[4,9]" valueReference="304" description="Section angle of attack, blade 4, segment 9" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha[4,10]" valueReference="305" description="Section angle of attack, blade 4, segment 10" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[1,1]" valueReference="306" description="Section force per span normal to the disk, positive along thrust, blade 1, segment 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[1,2]" valueReference="307" description="Section force per span normal to the disk, positive along thrust, blade 1, segment 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[1,3]" valueReference="308" description="Section force per span normal to the disk, positive along thrust, blade 1, segment 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[1,4]" valueReference="309" description="Section force per span normal to the disk, positive along thrust, blade 1, segment 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[1,5]" valueReference="310" description="Section force per span normal to the disk, positive along thrust, blade 1, segment 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[1,6]" valueReference="311" description="Section force per span normal to the disk, positive along thrust, blade 1, segment 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[1,7]" valueReference="312" description="Section force per span normal to the disk, positive along thrust, blade 1, segment 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[1,8]" valueReference="313" description="Section force per span normal to the disk, positive along thrust, blade 1, segment 8" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[1,9]" valueReference="314" description="Section force per span normal to the disk, positive along thrust, blade 1, segment 9" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[1,10]" valueReference="315" description="Section force per span normal to the disk, positive along thrust, blade 1, segment 10" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[2,1]" valueReference="316" description="Section force per span normal to the disk, positive along thrust, blade 2, segment 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[2,2]" valueReference="317" description="Section force per span normal to the disk, positive along thrust, blade 2, segment 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[2,3]" valueReference="318" description="Section force per span normal to the disk, positive along thrust, blade 2, segment 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[2,4]" valueReference="319" description="Section force per span normal to the disk, positive along thrust, blade 2, segment 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[2,5]" valueReference="320" description="Section force per span normal to the disk, positive along thrust, blade 2, segment 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[2,6]" valueReference="321" description="Section force per span normal to the disk, positive along thrust, blade 2, segment 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[2,7]" valueReference="322" description="Section force per span normal to the disk, positive along thrust, blade 2, segment 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[2,8]" valueReference="323" description="Section force per span normal to the disk, positive along thrust, blade 2, segment 8" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[2,9]" valueReference="324" description="Section force per span normal to the disk, positive along thrust, blade 2, segment 9" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[2,10]" valueReference="325" description="Section force per span normal to the disk, positive along thrust, blade 2, segment 10" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[3,1]" valueReference="326" description="Section force per span normal to the disk, positive along thrust, blade 3, segment 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[3,2]" valueReference="327" description="Section force per span normal to the disk, positive along thrust, blade 3, segment 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[3,3]" valueReference="328" description="Section force per span normal to the disk, positive along thrust, blade 3, segment 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[3,4]" valueReference="329" description="Section force per span normal to the disk, positive along thrust, blade 3, segment 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[3,5]" valueReference="330" description="Section force per span normal to the disk, positive along thrust, blade 3, segment 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[3,6]" valueReference="331" description="Section force per span normal to the disk, positive along thrust, blade 3, segment 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[3,7]" valueReference="332" description="Section force per span normal to the disk, positive along thrust, blade 3, segment 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[3,8]" valueReference="333" description="Section force per span normal to the disk, positive along thrust, blade 3, segment 8" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[3,9]" valueReference="334" description="Section force per span normal to the disk, positive along thrust, blade 3, segment 9" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[3,10]" valueReference="335" description="Section force per span normal to the disk, positive along thrust, blade 3, segment 10" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[4,1]" valueReference="336" description="Section force per span normal to the disk, positive along thrust, blade 4, segment 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[4,2]" valueReference="337" description="Section force per span normal to the disk, positive along thrust, blade 4, segment 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[4,3]" valueReference="338" description="Section force per span normal to the disk, positive along thrust, blade 4, segment 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[4,4]" valueReference="339" description="Section force per span normal to the disk, positive along thrust, blade 4, segment 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[4,5]" valueReference="340" description="Section force per span normal to the disk, positive along thrust, blade 4, segment 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[4,6]" valueReference="341" description="Section force per span normal to the disk, positive along thrust, blade 4, segment 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[4,7]" valueReference="342" description="Section force per span normal to the disk, positive along thrust, blade 4, segment 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[4,8]" valueReference="343" description="Section force per span normal to the disk, positive along thrust, blade 4, segment 8" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[4,9]" valueReference="344" description="Section force per span normal to the disk, positive along thrust, blade 4, segment 9" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_normal[4,10]" valueReference="345" description="Section force per span normal to the disk, positive along thrust, blade 4, segment 10" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[1,1]" valueReference="346" description="Section force per span in the disk plane, positive opposing the blade motion, blade 1, segment 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[1,2]" valueReference="347" description="Section force per span in the disk plane, positive opposing the blade motion, blade 1, segment 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[1,3]" valueReference="348" description="Section force per span in the disk plane, positive opposing the blade motion, blade 1, segment 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[1,4]" valueReference="349" description="Section force per span in the disk plane, positive opposing the blade motion, blade 1, segment 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[1,5]" valueReference="350" description="Section force per span in the disk plane, positive opposing the blade motion, blade 1, segment 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[1,6]" valueReference="351" description="Section force per span in the disk plane, positive opposing the blade motion, blade 1, segment 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[1,7]" valueReference="352" description="Section force per span in the disk plane, positive opposing the blade motion, blade 1, segment 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[1,8]" valueReference="353" description="Section force per span in the disk plane, positive opposing the blade motion, blade 1, segment 8" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[1,9]" valueReference="354" description="Section force per span in the disk plane, positive opposing the blade motion, blade 1, segment 9" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[1,10]" valueReference="355" description="Section force per span in the disk plane, positive opposing the blade motion, blade 1, segment 10" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[2,1]" valueReference="356" description="Section force per span in the disk plane, positive opposing the blade motion, blade 2, segment 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[2,2]" valueReference="357" description="Section force per span in the disk plane, positive opposing the blade motion, blade 2, segment 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[2,3]" valueReference="358" description="Section force per span in the disk plane, positive opposing the blade motion, blade 2, segment 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[2,4]" valueReference="359" description="Section force per span in the disk plane, positive opposing the blade motion, blade 2, segment 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[2,5]" valueReference="360" description="Section force per span in the disk plane, positive opposing the blade motion, blade 2, segment 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[2,6]" valueReference="361" description="Section force per span in the disk plane, positive opposing the blade motion, blade 2, segment 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[2,7]" valueReference="362" description="Section force per span in the disk plane, positive opposing the blade motion, blade 2, segment 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[2,8]" valueReference="363" description="Section force per span in the disk plane, positive opposing the blade motion, blade 2, segment 8" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[2,9]" valueReference="364" description="Section force per span in the disk plane, positive opposing the blade motion, blade 2, segment 9" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[2,10]" valueReference="365" description="Section force per span in the disk plane, positive opposing the blade motion, blade 2, segment 10" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[3,1]" valueReference="366" description="Section force per span in the disk plane, positive opposing the blade motion, blade 3, segment 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[3,2]" valueReference="367" description="Section force per span in the disk plane, positive opposing the blade motion, blade 3, segment 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[3,3]" valueReference="368" description="Section force per span in the disk plane, positive opposing the blade motion, blade 3, segment 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[3,4]" valueReference="369" description="Section force per span in the disk plane, positive opposing the blade motion, blade 3, segment 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[3,5]" valueReference="370" description="Section force per span in the disk plane, positive opposing the blade motion, blade 3, segment 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[3,6]" valueReference="371" description="Section force per span in the disk plane, positive opposing the blade motion, blade 3, segment 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[3,7]" valueReference="372" description="Section force per span in the disk plane, positive opposing the blade motion, blade 3, segment 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[3,8]" valueReference="373" description="Section force per span in the disk plane, positive opposing the blade motion, blade 3, segment 8" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[3,9]" valueReference="374" description="Section force per span in the disk plane, positive opposing the blade motion, blade 3, segment 9" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[3,10]" valueReference="375" description="Section force per span in the disk plane, positive opposing the blade motion, blade 3, segment 10" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[4,1]" valueReference="376" description="Section force per span in the disk plane, positive opposing the blade motion, blade 4, segment 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[4,2]" valueReference="377" description="Section force per span in the disk plane, positive opposing the blade motion, blade 4, segment 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[4,3]" valueReference="378" description="Section force per span in the disk plane, positive opposing the blade motion, blade 4, segment 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[4,4]" valueReference="379" description="Section force per span in the disk plane, positive opposing the blade motion, blade 4, segment 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[4,5]" valueReference="380" description="Section force per span in the disk plane, positive opposing the blade motion, blade 4, segment 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[4,6]" valueReference="381" description="Section force per span in the disk plane, positive opposing the blade motion, blade 4, segment 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[4,7]" valueReference="382" description="Section force per span in the disk plane, positive opposing the blade motion, blade 4, segment 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[4,8]" valueReference="383" description="Section force per span in the disk plane, positive opposing the blade motion, blade 4, segment 8" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[4,9]" valueReference="384" description="Section force per span in the disk plane, positive opposing the blade motion, blade 4, segment 9" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="f_inplane[4,10]" valueReference="385" description="Section force per span in the disk plane, positive opposing the blade motion, blade 4, segment 10" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[1,1]" valueReference="386" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 1, segment 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[1,2]" valueReference="387" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 1, segment 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[1,3]" valueReference="388" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 1, segment 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[1,4]" valueReference="389" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 1, segment 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[1,5]" valueReference="390" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 1, segment 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[1,6]" valueReference="391" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 1, segment 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[1,7]" valueReference="392" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 1, segment 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[1,8]" valueReference="393" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 1, segment 8" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[1,9]" valueReference="394" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 1, segment 9" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[1,10]" valueReference="395" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 1, segment 10" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[2,1]" valueReference="396" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 2, segment 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[2,2]" valueReference="397" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 2, segment 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[2,3]" valueReference="398" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 2, segment 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[2,4]" valueReference="399" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 2, segment 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[2,5]" valueReference="400" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 2, segment 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[2,6]" valueReference="401" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 2, segment 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[2,7]" valueReference="402" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 2, segment 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[2,8]" valueReference="403" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 2, segment 8" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[2,9]" valueReference="404" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 2, segment 9" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[2,10]" valueReference="405" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 2, segment 10" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[3,1]" valueReference="406" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 3, segment 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[3,2]" valueReference="407" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 3, segment 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[3,3]" valueReference="408" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 3, segment 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[3,4]" valueReference="409" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 3, segment 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[3,5]" valueReference="410" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 3, segment 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[3,6]" valueReference="411" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 3, segment 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[3,7]" valueReference="412" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 3, segment 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[3,8]" valueReference="413" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 3, segment 8" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[3,9]" valueReference="414" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 3, segment 9" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[3,10]" valueReference="415" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 3, segment 10" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[4,1]" valueReference="416" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 4, segment 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[4,2]" valueReference="417" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 4, segment 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[4,3]" valueReference="418" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 4, segment 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[4,4]" valueReference="419" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 4, segment 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[4,5]" valueReference="420" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 4, segment 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[4,6]" valueReference="421" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 4, segment 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[4,7]" valueReference="422" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 4, segment 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[4,8]" valueReference="423" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 4, segment 8" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[4,9]" valueReference="424" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 4, segment 9" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="m_pitch[4,10]" valueReference="425" description="Section pitching moment per span about the pitch axis, nose-up positive (the quarter chord's moment minus sweep_offset times f_normal; the quarter chord itself for a straight blade), blade 4, segment 10" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[1,1]" valueReference="426" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 1, segment 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[1,2]" valueReference="427" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 1, segment 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[1,3]" valueReference="428" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 1, segment 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[1,4]" valueReference="429" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 1, segment 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[1,5]" valueReference="430" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 1, segment 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[1,6]" valueReference="431" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 1, segment 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[1,7]" valueReference="432" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 1, segment 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[1,8]" valueReference="433" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 1, segment 8" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[1,9]" valueReference="434" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 1, segment 9" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[1,10]" valueReference="435" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 1, segment 10" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[2,1]" valueReference="436" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 2, segment 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[2,2]" valueReference="437" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 2, segment 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[2,3]" valueReference="438" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 2, segment 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[2,4]" valueReference="439" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 2, segment 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[2,5]" valueReference="440" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 2, segment 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[2,6]" valueReference="441" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 2, segment 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[2,7]" valueReference="442" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 2, segment 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[2,8]" valueReference="443" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 2, segment 8" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[2,9]" valueReference="444" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 2, segment 9" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[2,10]" valueReference="445" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 2, segment 10" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[3,1]" valueReference="446" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 3, segment 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[3,2]" valueReference="447" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 3, segment 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[3,3]" valueReference="448" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 3, segment 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[3,4]" valueReference="449" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 3, segment 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[3,5]" valueReference="450" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 3, segment 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[3,6]" valueReference="451" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 3, segment 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[3,7]" valueReference="452" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 3, segment 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[3,8]" valueReference="453" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 3, segment 8" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[3,9]" valueReference="454" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 3, segment 9" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[3,10]" valueReference="455" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 3, segment 10" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[4,1]" valueReference="456" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 4, segment 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[4,2]" valueReference="457" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 4, segment 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[4,3]" valueReference="458" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 4, segment 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[4,4]" valueReference="459" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 4, segment 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[4,5]" valueReference="460" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 4, segment 5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[4,6]" valueReference="461" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 4, segment 6" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[4,7]" valueReference="462" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 4, segment 7" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[4,8]" valueReference="463" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 4, segment 8" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[4,9]" valueReference="464" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 4, segment 9" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="sweep[4,10]" valueReference="465" description="Section sweep (yaw) angle: the flow's atan2(U_R, |U_T|) plus the blade's geometric sweep sweep_angle[j], blade 4, segment 10" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="mach[1,1]" valueReference="466" description="Section Mach number, blade 1, segment 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[1,2]" valueReference="467" description="Section Mach number, blade 1, segment 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[1,3]" valueReference="468" description="Section Mach number, blade 1, segment 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[1,4]" valueReference="469" description="Section Mach number, blade 1, segment 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[1,5]" valueReference="470" description="Section Mach number, blade 1, segment 5" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[1,6]" valueReference="471" description="Section Mach number, blade 1, segment 6" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[1,7]" valueReference="472" description="Section Mach number, blade 1, segment 7" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[1,8]" valueReference="473" description="Section Mach number, blade 1, segment 8" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[1,9]" valueReference="474" description="Section Mach number, blade 1, segment 9" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[1,10]" valueReference="475" description="Section Mach number, blade 1, segment 10" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[2,1]" valueReference="476" description="Section Mach number, blade 2, segment 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[2,2]" valueReference="477" description="Section Mach number, blade 2, segment 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[2,3]" valueReference="478" description="Section Mach number, blade 2, segment 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[2,4]" valueReference="479" description="Section Mach number, blade 2, segment 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[2,5]" valueReference="480" description="Section Mach number, blade 2, segment 5" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[2,6]" valueReference="481" description="Section Mach number, blade 2, segment 6" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[2,7]" valueReference="482" description="Section Mach number, blade 2, segment 7" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[2,8]" valueReference="483" description="Section Mach number, blade 2, segment 8" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[2,9]" valueReference="484" description="Section Mach number, blade 2, segment 9" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[2,10]" valueReference="485" description="Section Mach number, blade 2, segment 10" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[3,1]" valueReference="486" description="Section Mach number, blade 3, segment 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[3,2]" valueReference="487" description="Section Mach number, blade 3, segment 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[3,3]" valueReference="488" description="Section Mach number, blade 3, segment 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[3,4]" valueReference="489" description="Section Mach number, blade 3, segment 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[3,5]" valueReference="490" description="Section Mach number, blade 3, segment 5" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[3,6]" valueReference="491" description="Section Mach number, blade 3, segment 6" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[3,7]" valueReference="492" description="Section Mach number, blade 3, segment 7" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[3,8]" valueReference="493" description="Section Mach number, blade 3, segment 8" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[3,9]" valueReference="494" description="Section Mach number, blade 3, segment 9" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[3,10]" valueReference="495" description="Section Mach number, blade 3, segment 10" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[4,1]" valueReference="496" description="Section Mach number, blade 4, segment 1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[4,2]" valueReference="497" description="Section Mach number, blade 4, segment 2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[4,3]" valueReference="498" description="Section Mach number, blade 4, segment 3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[4,4]" valueReference="499" description="Section Mach number, blade 4, segment 4" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[4,5]" valueReference="500" description="Section Mach number, blade 4, segment 5" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[4,6]" valueReference="501" description="Section Mach number, blade 4, segment 6" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[4,7]" valueReference="502" description="Section Mach number, blade 4, segment 7" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[4,8]" valueReference="503" description="Section Mach number, blade 4, segment 8" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[4,9]" valueReference="504" description="Section Mach number, blade 4, segment 9" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="mach[4,10]" valueReference="505" description="Section Mach number, blade 4, segment 10" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="267"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
      <Unknown index="289"/>
      <Unknown index="290"/>
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
      <Unknown index="295"/>
      <Unknown index="296"/>
      <Unknown index="297"/>
      <Unknown index="298"/>
      <Unknown index="299"/>
      <Unknown index="300"/>
      <Unknown index="301"/>
      <Unknown index="302"/>
      <Unknown index="303"/>
      <Unknown index="304"/>
      <Unknown index="305"/>
      <Unknown index="306"/>
      <Unknown index="307"/>
      <Unknown index="308"/>
      <Unknown index="309"/>
      <Unknown index="310"/>
      <Unknown index="311"/>
      <Unknown index="312"/>
      <Unknown index="313"/>
      <Unknown index="314"/>
      <Unknown index="315"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="318"/>
      <Unknown index="319"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="366"/>
      <Unknown index="367"/>
      <Unknown index="368"/>
      <Unknown index="369"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="372"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="385"/>
      <Unknown index="386"/>
      <Unknown index="387"/>
      <Unknown index="388"/>
      <Unknown index="389"/>
      <Unknown index="390"/>
      <Unknown index="391"/>
      <Unknown index="392"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="395"/>
      <Unknown index="396"/>
      <Unknown index="397"/>
      <Unknown index="398"/>
      <Unknown index="399"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
      <Unknown index="403"/>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="406"/>
      <Unknown index="407"/>
      <Unknown index="408"/>
      <Unknown index="409"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
      <Unknown index="415"/>
      <Unknown index="416"/>
      <Unknown index="417"/>
      <Unknown index="418"/>
      <Unknown index="419"/>
      <Unknown index="420"/>
      <Unknown index="421"/>
      <Unknown index="422"/>
      <Unknown index="423"/>
      <Unknown index="424"/>
      <Unknown index="425"/>
      <Unknown index="426"/>
      <Unknown index="427"/>
      <Unknown index="428"/>
      <Unknown index="429"/>
      <Unknown index="430"/>
      <Unknown index="431"/>
      <Unknown index="432"/>
      <Unknown index="433"/>
      <Unknown index="434"/>
      <Unknown index="435"/>
      <Unknown index="436"/>
      <Unknown index="437"/>
      <Unknown index="438"/>
      <Unknown index="439"/>
      <Unknown index="440"/>
      <Unknown index="441"/>
      <Unknown index="442"/>
      <Unknown index="443"/>
      <Unknown index="444"/>
      <Unknown index="445"/>
      <Unknown index="446"/>
      <Unknown index="447"/>
      <Unknown index="448"/>
      <Unknown index="449"/>
      <Unknown index="450"/>
      <Unknown index="451"/>
      <Unknown index="452"/>
      <Unknown index="453"/>
      <Unknown index="454"/>
      <Unknown index="455"/>
      <Unknown index="456"/>
      <Unknown index="457"/>
      <Unknown index="458"/>
      <Unknown index="459"/>
      <Unknown index="460"/>
      <Unknown index="461"/>
      <Unknown index="462"/>
      <Unknown index="463"/>
      <Unknown index="464"/>
      <Unknown index="465"/>
      <Unknown index="466"/>
      <Unknown index="467"/>
      <Unknown index="468"/>
      <Unknown index="469"/>
      <Unknown index="470"/>
      <Unknown index="471"/>
      <Unknown index="472"/>
      <Unknown index="473"/>
      <Unknown index="474"/>
      <Unknown index="475"/>
      <Unknown index="476"/>
      <Unknown index="477"/>
      <Unknown index="478"/>
      <Unknown index="479"/>
      <Unknown index="480"/>
      <Unknown index="481"/>
      <Unknown index="482"/>
      <Unknown index="483"/>
      <Unknown index="484"/>
      <Unknown index="485"/>
      <Unknown index="486"/>
      <Unknown index="487"/>
      <Unknown index="488"/>
      <Unknown index="489"/>
      <Unknown index="490"/>
      <Unknown index="491"/>
      <Unknown index="492"/>
      <Unknown index="493"/>
      <Unknown index="494"/>
      <Unknown index="495"/>
      <Unknown index="496"/>
      <Unknown index="497"/>
      <Unknown index="498"/>
      <Unknown index="499"/>
      <Unknown index="500"/>
      <Unknown index="501"/>
      <Unknown index="502"/>
      <Unknown index="503"/>
      <Unknown index="504"/>
      <Unknown index="505"/>
      <Unknown index="506"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="267"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
      <Unknown index="289"/>
      <Unknown index="290"/>
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
      <Unknown index="295"/>
      <Unknown index="296"/>
      <Unknown index="297"/>
      <Unknown index="298"/>
      <Unknown index="299"/>
      <Unknown index="300"/>
      <Unknown index="301"/>
      <Unknown index="302"/>
      <Unknown index="303"/>
      <Unknown index="304"/>
      <Unknown index="305"/>
      <Unknown index="306"/>
      <Unknown index="307"/>
      <Unknown index="308"/>
      <Unknown index="309"/>
      <Unknown index="310"/>
      <Unknown index="311"/>
      <Unknown index="312"/>
      <Unknown index="313"/>
      <Unknown index="314"/>
      <Unknown index="315"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="318"/>
      <Unknown index="319"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="366"/>
      <Unknown index="367"/>
      <Unknown index="368"/>
      <Unknown index="369"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="372"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="385"/>
      <Unknown index="386"/>
      <Unknown index="387"/>
      <Unknown index="388"/>
      <Unknown index="389"/>
      <Unknown index="390"/>
      <Unknown index="391"/>
      <Unknown index="392"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="395"/>
      <Unknown index="396"/>
      <Unknown index="397"/>
      <Unknown index="398"/>
      <Unknown index="399"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
      <Unknown index="403"/>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="406"/>
      <Unknown index="407"/>
      <Unknown index="408"/>
      <Unknown index="409"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
      <Unknown index="415"/>
      <Unknown index="416"/>
      <Unknown index="417"/>
      <Unknown index="418"/>
      <Unknown index="419"/>
      <Unknown index="420"/>
      <Unknown index="421"/>
      <Unknown index="422"/>
      <Unknown index="423"/>
      <Unknown index="424"/>
      <Unknown index="425"/>
      <Unknown index="426"/>
      <Unknown index="427"/>
      <Unknown index="428"/>
      <Unknown index="429"/>
      <Unknown index="430"/>
      <Unknown index="431"/>
      <Unknown index="432"/>
      <Unknown index="433"/>
      <Unknown index="434"/>
      <Unknown index="435"/>
      <Unknown index="436"/>
      <Unknown index="437"/>
      <Unknown index="438"/>
      <Unknown index="439"/>
      <Unknown index="440"/>
      <Unknown index="441"/>
      <Unknown index="442"/>
      <Unknown index="443"/>
      <Unknown index="444"/>
      <Unknown index="445"/>
      <Unknown index="446"/>
      <Unknown index="447"/>
      <Unknown index="448"/>
      <Unknown index="449"/>
      <Unknown index="450"/>
      <Unknown index="451"/>
      <Unknown index="452"/>
      <Unknown index="453"/>
      <Unknown index="454"/>
      <Unknown index="455"/>
      <Unknown index="456"/>
      <Unknown index="457"/>
      <Unknown index="458"/>
      <Unknown index="459"/>
      <Unknown index="460"/>
      <Unknown index="461"/>
      <Unknown index="462"/>
      <Unknown index="463"/>
      <Unknown index="464"/>
      <Unknown index="465"/>
      <Unknown index="466"/>
      <Unknown index="467"/>
      <Unknown index="468"/>
      <Unknown index="469"/>
      <Unknown index="470"/>
      <Unknown index="471"/>
      <Unknown index="472"/>
      <Unknown index="473"/>
      <Unknown index="474"/>
      <Unknown index="475"/>
      <Unknown index="476"/>
      <Unknown index="477"/>
      <Unknown index="478"/>
      <Unknown index="479"/>
      <Unknown index="480"/>
      <Unknown index="481"/>
      <Unknown index="482"/>
      <Unknown index="483"/>
      <Unknown index="484"/>
      <Unknown index="485"/>
      <Unknown index="486"/>
      <Unknown index="487"/>
      <Unknown index="488"/>
      <Unknown index="489"/>
      <Unknown index="490"/>
      <Unknown index="491"/>
      <Unknown index="492"/>
      <Unknown index="493"/>
      <Unknown index="494"/>
      <Unknown index="495"/>
      <Unknown index="496"/>
      <Unknown index="497"/>
      <Unknown index="498"/>
      <Unknown index="499"/>
      <Unknown index="500"/>
      <Unknown index="501"/>
      <Unknown index="502"/>
      <Unknown index="503"/>
      <Unknown index="504"/>
      <Unknown index="505"/>
      <Unknown index="506"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
