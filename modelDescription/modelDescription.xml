<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="JournalBearing" guid="{10b89dfc-cbe4-54e8-51aa-6585018ec8fa}" description="Plain journal bearing during start-up: transient tribo-dynamic mixed-TEHD model (Xiang et al., Tribology International 2020, doi 10.1016/j.triboint.2019.106123)" version="0.1.0" license="MIT OR Apache-2.0" generationTool="journal-bearing 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="JournalBearing" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="um" factor="1000000"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="MPa" factor="1e-6"/>
      <DisplayUnit name="GPa" factor="1e-9"/>
    </Unit>
    <Unit name="K">
      <BaseUnit K="1"/>
      <DisplayUnit name="degC" factor="1" offset="-273.15"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="J/(kg.K)">
      <BaseUnit m="2" s="-2" K="-1"/>
    </Unit>
    <Unit name="W/(m.K)">
      <BaseUnit kg="1" m="1" s="-3" K="-1"/>
    </Unit>
    <Unit name="W/(m2.K)">
      <BaseUnit kg="1" s="-3" K="-1"/>
    </Unit>
    <Unit name="1/K">
      <BaseUnit K="-1"/>
    </Unit>
    <Unit name="Pa.s">
      <BaseUnit kg="1" m="-1" s="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi2Discard (a communication step that failed)"/>
    <Category name="logStatusError" description="Messages with status fmi2Error (refused calls, bad values, illegal call sequences)"/>
    <Category name="logStatusFatal" description="Messages with status fmi2Fatal (internal errors)"/>
    <Category name="logSolver" description="Communication steps: time, step size, inputs; solver statistics of each step (internal and thermal steps accepted/rejected, Reynolds solves, coupling passes)"/>
    <Category name="logCalls" description="Every FMI function call"/>
    <Category name="logAll" description="All of the above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="0.1" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="shaft_speed" valueReference="0" description="Shaft (journal) speed, counter-clockwise, &gt;= 0; a ramp within a communication step via fmi2SetRealInputDerivatives (order 1)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" min="0" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="external_load" valueReference="1" description="Magnitude of the external load on the journal, &gt;= 0 (negative values are refused: the direction is the parameter load_angle)" causality="input" variability="continuous">
      <Real unit="N" min="0" start="1000"/>
    </ScalarVariable>
    <ScalarVariable name="journal.x" valueReference="2" description="Journal centre x (horizontal) in the bearing frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="journal.y" valueReference="3" description="Journal centre y (vertical, up) in the bearing frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="eccentricity_ratio" valueReference="4" description="Eccentricity ratio e/C (cold clearance)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="attitude_angle" valueReference="5" description="Angle between the load line and the line of centres" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="contact_force" valueReference="6" description="Magnitude of the asperity contact force on the journal" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="hydrodynamic_force" valueReference="7" description="Magnitude of the fluid-film force on the journal" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="friction_torque" valueReference="8" description="Friction torque resisting the journal's rotation" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="friction_coefficient" valueReference="9" description="Friction force over the magnitude of the bearing force" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="max_temperature" valueReference="10" description="Maximum temperature over shell, film and journal" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="min_film_thickness" valueReference="11" description="Minimum film thickness (with deformation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="max_fluid_pressure" valueReference="12" description="Maximum fluid-film pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="max_contact_pressure" valueReference="13" description="Maximum asperity contact pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="effective_clearance" valueReference="14" description="Effective radial clearance after thermal growth (paper eq. 7)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="max_thermal_expansion" valueReference="15" description="Largest thermal reduction of the gap (bore growth plus journal growth)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="status" valueReference="16" description="How the last step ended: 0 running, 1 thermal seizure (effective clearance down to the surface roughness), 2 load beyond what the bearing can carry, 3 journal left the bearing (eccentricity ratio &gt; 1.5), 4 no convergence at the smallest internal step, 5 inputs refused by the model; non-zero after fmi2Discard" causality="output" variability="discrete" initial="calculated">
      <Integer min="0" max="5"/>
    </ScalarVariable>
    <ScalarVariable name="bearing.radius" valueReference="17" description="Bore radius R_B" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0001" max="10" start="0.012"/>
    </ScalarVariable>
    <ScalarVariable name="bearing.width" valueReference="18" description="Bearing width L" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0001" max="10" start="0.008"/>
    </ScalarVariable>
    <ScalarVariable name="bearing.clearance" valueReference="19" description="Radial clearance C (cold)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="1e-6" max="0.1" start="4e-5"/>
    </ScalarVariable>
    <ScalarVariable name="bearing.shell_thickness" valueReference="20" description="Shell thickness (outer surface held by the housing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0001" max="1" start="0.002"/>
    </ScalarVariable>
    <ScalarVariable name="bearing.E" valueReference="21" description="Young's modulus of the shell" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="GPa" min="1e8" max="1e13" start="7.3e10"/>
    </ScalarVariable>
    <ScalarVariable name="bearing.nu" valueReference="22" description="Poisson's ratio of the shell" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.499" start="0.37"/>
    </ScalarVariable>
    <ScalarVariable name="bearing.density" valueReference="23" description="Density of the shell" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="100" max="100000" start="2710"/>
    </ScalarVariable>
    <ScalarVariable name="bearing.cp" valueReference="24" description="Specific heat of the shell" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J/(kg.K)" min="10" max="100000" start="963"/>
    </ScalarVariable>
    <ScalarVariable name="bearing.k" valueReference="25" description="Thermal conductivity of the shell" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/(m.K)" min="0.01" max="10000" start="117"/>
    </ScalarVariable>
    <ScalarVariable name="bearing.alpha" valueReference="26" description="Thermal expansion coefficient of the shell" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/K" min="0" max="0.001" start="1.9e-5"/>
    </ScalarVariable>
    <ScalarVariable name="bearing.hardness" valueReference="27" description="Hardness of the shell: cap of the asperity contact pressure" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="MPa" min="1000000" max="1e12" start="1.05e9"/>
    </ScalarVariable>
    <ScalarVariable name="bearing.roughness" valueReference="28" description="RMS roughness of the bore sigma_B (assumed split of the combined 0.55 um)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.0001" start="5.12e-7"/>
    </ScalarVariable>
    <ScalarVariable name="journal.E" valueReference="29" description="Young's modulus of the journal" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="GPa" min="1e8" max="1e13" start="2.1e11"/>
    </ScalarVariable>
    <ScalarVariable name="journal.nu" valueReference="30" description="Poisson's ratio of the journal" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="0.499" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="journal.density" valueReference="31" description="Density of the journal" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="100" max="100000" start="8700"/>
    </ScalarVariable>
    <ScalarVariable name="journal.cp" valueReference="32" description="Specific heat of the journal" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J/(kg.K)" min="10" max="100000" start="515"/>
    </ScalarVariable>
    <ScalarVariable name="journal.k" valueReference="33" description="Thermal conductivity of the journal" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/(m.K)" min="0.01" max="10000" start="51.9"/>
    </ScalarVariable>
    <ScalarVariable name="journal.alpha" valueReference="34" description="Thermal expansion coefficient of the journal" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/K" min="0" max="0.001" start="1.19e-5"/>
    </ScalarVariable>
    <ScalarVariable name="journal.length" valueReference="35" description="Axial length of the journal in the thermal model (assumed equal to the bearing width)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0001" max="10" start="0.008"/>
    </ScalarVariable>
    <ScalarVariable name="journal.mass" valueReference="36" description="Journal (equivalent) mass; default W0/g for the 1 kN case" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.001" max="1e7" start="101.97162129779284"/>
    </ScalarVariable>
    <ScalarVariable name="journal.roughness" valueReference="37" description="RMS roughness of the journal sigma_J (assumed split of the combined 0.55 um)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="0" max="0.0001" start="2e-7"/>
    </ScalarVariable>
    <ScalarVariable name="oil.viscosity" valueReference="38" description="Oil dynamic viscosity eta_0 at oil.reference_temperature" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" min="0.0001" max="1000" start="0.0599"/>
    </ScalarVariable>
    <ScalarVariable name="oil.beta" valueReference="39" description="Viscosity-temperature coefficient beta of eta = eta_0 exp(beta (T - T_0))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/K" min="-1" max="0" start="-0.0298"/>
    </ScalarVariable>
    <ScalarVariable name="oil.reference_temperature" valueReference="40" description="Reference temperature T_0 of eta_0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" displayUnit="degC" min="100" max="1000" start="313.15"/>
    </ScalarVariable>
    <ScalarVariable name="oil.k" valueReference="41" description="Thermal conductivity of the oil" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/(m.K)" min="0.001" max="100" start="0.13"/>
    </ScalarVariable>
    <ScalarVariable name="oil.cp" valueReference="42" description="Specific heat of the oil" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J/(kg.K)" min="10" max="100000" start="2000"/>
    </ScalarVariable>
    <ScalarVariable name="oil.density" valueReference="43" description="Oil density (assumed, paper Table 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="100" max="100000" start="870"/>
    </ScalarVariable>
    <ScalarVariable name="oil.supply_temperature" valueReference="44" description="Oil supply temperature T_s" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" displayUnit="degC" min="100" max="1000" start="313.15"/>
    </ScalarVariable>
    <ScalarVariable name="oil.supply_pressure" valueReference="45" description="Supply pressure (gauge) over the oil-hole patch (assumed 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="MPa" min="0" max="1e9" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="oil.hole_angle" valueReference="46" description="Angular position of the oil hole, counter-clockwise from +x (assumed top)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-10" max="10" start="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="oil.hole_diameter" valueReference="47" description="Oil hole diameter (assumed 2 mm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1" start="0.002"/>
    </ScalarVariable>
    <ScalarVariable name="roughness.gamma" valueReference="48" description="Peklenik number gamma of both surfaces (1: isotropic; 1/9..9, the range of the Patir-Cheng tables)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1111111111101111" max="9" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="contact.mu" valueReference="49" description="Asperity friction coefficient mu_c" causality="parameter" variability="fixed" initial="exact">
      <Real min="0" max="10" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="contact.eta_beta_sigma" valueReference="50" description="Greenwood-Tripp roughness parameter eta_a*beta_a*sigma" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.001" max="10" start="0.04"/>
    </ScalarVariable>
    <ScalarVariable name="contact.sigma_over_beta" valueReference="51" description="Greenwood-Tripp asperity slope parameter sigma/beta_a" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-5" max="1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="ambient.temperature" valueReference="52" description="Ambient temperature T_inf (also the initial temperature)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" displayUnit="degC" min="100" max="1000" start="313.15"/>
    </ScalarVariable>
    <ScalarVariable name="ambient.heat_transfer_coefficient" valueReference="53" description="Convective heat transfer coefficient of the outer faces" causality="parameter" variability="fixed" initial="exact">
      <Real unit="W/(m2.K)" min="0" max="1000000" start="80"/>
    </ScalarVariable>
    <ScalarVariable name="load_angle" valueReference="54" description="Direction of the external load, counter-clockwise from +x (-pi/2: down)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-10" max="10" start="-1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="grid.n_theta" valueReference="55" description="Cells around the circumference" causality="parameter" variability="fixed" initial="exact">
      <Integer min="8" max="2048" start="144"/>
    </ScalarVariable>
    <ScalarVariable name="grid.n_z" valueReference="56" description="Cells across the width" causality="parameter" variability="fixed" initial="exact">
      <Integer min="2" max="512" start="24"/>
    </ScalarVariable>
    <ScalarVariable name="grid.n_r_shell" valueReference="57" description="Layers across the shell (thermal and elastic models)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="64" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="grid.n_film" valueReference="58" description="Layers across the oil film (thermal model)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="64" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="grid.n_r_journal" valueReference="59" description="Radial layers in the journal (thermal model)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="64" start="6"/>
    </ScalarVariable>
    <ScalarVariable name="solver.internal_step" valueReference="60" description="Internal (mechanical) time step: fixed for solver.integrator 0 and 1, the first step for 2 and 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-7" max="1" start="5e-5"/>
    </ScalarVariable>
    <ScalarVariable name="solver.thermal_step" valueReference="61" description="Thermal time step: fixed when solver.thermal_adaptive is false, else the first step (the temperature field is also advanced at the end of every communication step)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-6" max="1" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="solver.min_internal_step" valueReference="62" description="Smallest internal or thermal step tried before a communication step is discarded" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-12" max="1" start="1e-8"/>
    </ScalarVariable>
    <ScalarVariable name="solver.max_internal_step" valueReference="63" description="Largest internal and thermal step of the error-controlled integrators (steps grow at most 4x per accepted step)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-9" max="1e12" start="1e9"/>
    </ScalarVariable>
    <ScalarVariable name="solver.rtol" valueReference="64" description="Relative tolerance of the journal's error-controlled integrator (solver.integrator = 2 or 3)" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-12" max="1" start="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="solver.atol" valueReference="65" description="Absolute tolerance on the journal position (solver.integrator = 2 or 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="um" min="1e-15" max="0.001" start="1e-9"/>
    </ScalarVariable>
    <ScalarVariable name="solver.atol_velocity" valueReference="66" description="Absolute tolerance on the journal velocity (solver.integrator = 2 or 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="1e-15" max="1" start="1e-7"/>
    </ScalarVariable>
    <ScalarVariable name="solver.thermal_adaptive" valueReference="67" description="Thermal step chosen from its local error estimate (true) or fixed at solver.thermal_step (false)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="solver.thermal_atol" valueReference="68" description="Tolerance on the local error estimate of a thermal step (largest over the temperature field)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="1e-9" max="100" start="0.002"/>
    </ScalarVariable>
    <ScalarVariable name="solver.elastic_tolerance" valueReference="69" description="Relative pressure change ending the load-deformation iteration (paper eq. 27)" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-14" max="0.1" start="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="solver.thermal_tolerance" valueReference="70" description="Relative change of T_max ending the thermal coupling iteration (paper eq. 28)" causality="parameter" variability="fixed" initial="exact">
      <Real min="1e-14" max="0.1" start="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="solver.max_coupling_iterations" valueReference="71" description="Cap on coupling iterations per internal step" causality="parameter" variability="fixed" initial="exact">
      <Integer min="2" max="100000" start="200"/>
    </ScalarVariable>
    <ScalarVariable name="solver.integrator" valueReference="72" description="Journal integrator: 0 = classical RK4 (fixed step), 1 = linearly implicit Euler (fixed step, stiff squeeze film), 2 = error-controlled ROS2 Rosenbrock W-method (2nd order), 3 = error-controlled ROS34PW2 Rosenbrock W-method (3rd order)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="3" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="model.roughness" valueReference="73" description="Rough surfaces (flow factors, asperity contact); false: smooth surfaces" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="model.elastic" valueReference="74" description="Elastic deformation of the shell (influence coefficients)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="model.thermal" valueReference="75" description="Transient 3D heat transfer, thermal deformation and viscosity-temperature coupling" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[0]" valueReference="76" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 0 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[1]" valueReference="77" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 5 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[2]" valueReference="78" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 10 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[3]" valueReference="79" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 15 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[4]" valueReference="80" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 20 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[5]" valueReference="81" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 25 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[6]" valueReference="82" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 30 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[7]" valueReference="83" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 35 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[8]" valueReference="84" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 40 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[9]" valueReference="85" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 45 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[10]" valueReference="86" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 50 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[11]" valueReference="87" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 55 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[12]" valueReference="88" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 60 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[13]" valueReference="89" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 65 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[14]" valueReference="90" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 70 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[15]" valueReference="91" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 75 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[16]" valueReference="92" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 80 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[17]" valueReference="93" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 85 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[18]" valueReference="94" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 90 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[19]" valueReference="95" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 95 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[20]" valueReference="96" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 100 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[21]" valueReference="97" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 105 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[22]" valueReference="98" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 110 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[23]" valueReference="99" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 115 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[24]" valueReference="100" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 120 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[25]" valueReference="101" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 125 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[26]" valueReference="102" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 130 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[27]" valueReference="103" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 135 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[28]" valueReference="104" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 140 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[29]" valueReference="105" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 145 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[30]" valueReference="106" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 150 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[31]" valueReference="107" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 155 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[32]" valueReference="108" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 160 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[33]" valueReference="109" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 165 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[34]" valueReference="110" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 170 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[35]" valueReference="111" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 175 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[36]" valueReference="112" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 180 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[37]" valueReference="113" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 185 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[38]" valueReference="114" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 190 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[39]" valueReference="115" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 195 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[40]" valueReference="116" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 200 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[41]" valueReference="117" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 205 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[42]" valueReference="118" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 210 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[43]" valueReference="119" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 215 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[44]" valueReference="120" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 220 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[45]" valueReference="121" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 225 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[46]" valueReference="122" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 230 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[47]" valueReference="123" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 235 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[48]" valueReference="124" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 240 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[49]" valueReference="125" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 245 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[50]" valueReference="126" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 250 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[51]" valueReference="127" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 255 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[52]" valueReference="128" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 260 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[53]" valueReference="129" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 265 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[54]" valueReference="130" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 270 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[55]" valueReference="131" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 275 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[56]" valueReference="132" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 280 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[57]" valueReference="133" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 285 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[58]" valueReference="134" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 290 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[59]" valueReference="135" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 295 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[60]" valueReference="136" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 300 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[61]" valueReference="137" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 305 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[62]" valueReference="138" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 310 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[63]" valueReference="139" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 315 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[64]" valueReference="140" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 320 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[65]" valueReference="141" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 325 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[66]" valueReference="142" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 330 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[67]" valueReference="143" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 335 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[68]" valueReference="144" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 340 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[69]" valueReference="145" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 345 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[70]" valueReference="146" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 350 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.temperature[71]" valueReference="147" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) on the mid-plane z = L/2 at theta = 355 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[0]" valueReference="148" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 0 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[1]" valueReference="149" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 5 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[2]" valueReference="150" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 10 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[3]" valueReference="151" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 15 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[4]" valueReference="152" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 20 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[5]" valueReference="153" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 25 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[6]" valueReference="154" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 30 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[7]" valueReference="155" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 35 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[8]" valueReference="156" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 40 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[9]" valueReference="157" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 45 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[10]" valueReference="158" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 50 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[11]" valueReference="159" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 55 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[12]" valueReference="160" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 60 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[13]" valueReference="161" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 65 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[14]" valueReference="162" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 70 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[15]" valueReference="163" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 75 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[16]" valueReference="164" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 80 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[17]" valueReference="165" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 85 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[18]" valueReference="166" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 90 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[19]" valueReference="167" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 95 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[20]" valueReference="168" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 100 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[21]" valueReference="169" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 105 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[22]" valueReference="170" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 110 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[23]" valueReference="171" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 115 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[24]" valueReference="172" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 120 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[25]" valueReference="173" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 125 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[26]" valueReference="174" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 130 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[27]" valueReference="175" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 135 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[28]" valueReference="176" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 140 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[29]" valueReference="177" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 145 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[30]" valueReference="178" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 150 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[31]" valueReference="179" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 155 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[32]" valueReference="180" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 160 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[33]" valueReference="181" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 165 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[34]" valueReference="182" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 170 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[35]" valueReference="183" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 175 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[36]" valueReference="184" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 180 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[37]" valueReference="185" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 185 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[38]" valueReference="186" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 190 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[39]" valueReference="187" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 195 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[40]" valueReference="188" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 200 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[41]" valueReference="189" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 205 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[42]" valueReference="190" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 210 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[43]" valueReference="191" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 215 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[44]" valueReference="192" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 220 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[45]" valueReference="193" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 225 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[46]" valueReference="194" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 230 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[47]" valueReference="195" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 235 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[48]" valueReference="196" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 240 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[49]" valueReference="197" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 245 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[50]" valueReference="198" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 250 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[51]" valueReference="199" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 255 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[52]" valueReference="200" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 260 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[53]" valueReference="201" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 265 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[54]" valueReference="202" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 270 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[55]" valueReference="203" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 275 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[56]" valueReference="204" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 280 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[57]" valueReference="205" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 285 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[58]" valueReference="206" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 290 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[59]" valueReference="207" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 295 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[60]" valueReference="208" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 300 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[61]" valueReference="209" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 305 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[62]" valueReference="210" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 310 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[63]" valueReference="211" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 315 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[64]" valueReference="212" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 320 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[65]" valueReference="213" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 325 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[66]" valueReference="214" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 330 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[67]" valueReference="215" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 335 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[68]" valueReference="216" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 340 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[69]" valueReference="217" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 345 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[70]" valueReference="218" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 350 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.fluid_pressure[71]" valueReference="219" description="Fluid-film pressure (gauge) on the mid-plane z = L/2 at theta = 355 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[0]" valueReference="220" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 0 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[1]" valueReference="221" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 5 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[2]" valueReference="222" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 10 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[3]" valueReference="223" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 15 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[4]" valueReference="224" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 20 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[5]" valueReference="225" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 25 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[6]" valueReference="226" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 30 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[7]" valueReference="227" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 35 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[8]" valueReference="228" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 40 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[9]" valueReference="229" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 45 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[10]" valueReference="230" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 50 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[11]" valueReference="231" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 55 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[12]" valueReference="232" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 60 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[13]" valueReference="233" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 65 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[14]" valueReference="234" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 70 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[15]" valueReference="235" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 75 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[16]" valueReference="236" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 80 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[17]" valueReference="237" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 85 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[18]" valueReference="238" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 90 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[19]" valueReference="239" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 95 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[20]" valueReference="240" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 100 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[21]" valueReference="241" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 105 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[22]" valueReference="242" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 110 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[23]" valueReference="243" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 115 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[24]" valueReference="244" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 120 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[25]" valueReference="245" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 125 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[26]" valueReference="246" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 130 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[27]" valueReference="247" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 135 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[28]" valueReference="248" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 140 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[29]" valueReference="249" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 145 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[30]" valueReference="250" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 150 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[31]" valueReference="251" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 155 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[32]" valueReference="252" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 160 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[33]" valueReference="253" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 165 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[34]" valueReference="254" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 170 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[35]" valueReference="255" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 175 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[36]" valueReference="256" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 180 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[37]" valueReference="257" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 185 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[38]" valueReference="258" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 190 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[39]" valueReference="259" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 195 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[40]" valueReference="260" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 200 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[41]" valueReference="261" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 205 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[42]" valueReference="262" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 210 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[43]" valueReference="263" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 215 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[44]" valueReference="264" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 220 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[45]" valueReference="265" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 225 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[46]" valueReference="266" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 230 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[47]" valueReference="267" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 235 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[48]" valueReference="268" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 240 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[49]" valueReference="269" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 245 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[50]" valueReference="270" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 250 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[51]" valueReference="271" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 255 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[52]" valueReference="272" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 260 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[53]" valueReference="273" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 265 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[54]" valueReference="274" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 270 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[55]" valueReference="275" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 275 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[56]" valueReference="276" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 280 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[57]" valueReference="277" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 285 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[58]" valueReference="278" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 290 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[59]" valueReference="279" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 295 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[60]" valueReference="280" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 300 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[61]" valueReference="281" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 305 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[62]" valueReference="282" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 310 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[63]" valueReference="283" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 315 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[64]" valueReference="284" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 320 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[65]" valueReference="285" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 325 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[66]" valueReference="286" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 330 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[67]" valueReference="287" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 335 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[68]" valueReference="288" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 340 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[69]" valueReference="289" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 345 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[70]" valueReference="290" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 350 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.contact_pressure[71]" valueReference="291" description="Asperity contact pressure on the mid-plane z = L/2 at theta = 355 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[0]" valueReference="292" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 0 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[1]" valueReference="293" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 5 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[2]" valueReference="294" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 10 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[3]" valueReference="295" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 15 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[4]" valueReference="296" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 20 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[5]" valueReference="297" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 25 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[6]" valueReference="298" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 30 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[7]" valueReference="299" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 35 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[8]" valueReference="300" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 40 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[9]" valueReference="301" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 45 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[10]" valueReference="302" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 50 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[11]" valueReference="303" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 55 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[12]" valueReference="304" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 60 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[13]" valueReference="305" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 65 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[14]" valueReference="306" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 70 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[15]" valueReference="307" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 75 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[16]" valueReference="308" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 80 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[17]" valueReference="309" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 85 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[18]" valueReference="310" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 90 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[19]" valueReference="311" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 95 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[20]" valueReference="312" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 100 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[21]" valueReference="313" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 105 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[22]" valueReference="314" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 110 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[23]" valueReference="315" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 115 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[24]" valueReference="316" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 120 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[25]" valueReference="317" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 125 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[26]" valueReference="318" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 130 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[27]" valueReference="319" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 135 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[28]" valueReference="320" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 140 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[29]" valueReference="321" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 145 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[30]" valueReference="322" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 150 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[31]" valueReference="323" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 155 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[32]" valueReference="324" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 160 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[33]" valueReference="325" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 165 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[34]" valueReference="326" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 170 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[35]" valueReference="327" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 175 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[36]" valueReference="328" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 180 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[37]" valueReference="329" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 185 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[38]" valueReference="330" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 190 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[39]" valueReference="331" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 195 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[40]" valueReference="332" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 200 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[41]" valueReference="333" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 205 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[42]" valueReference="334" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 210 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[43]" valueReference="335" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 215 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[44]" valueReference="336" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 220 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[45]" valueReference="337" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 225 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[46]" valueReference="338" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 230 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[47]" valueReference="339" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 235 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[48]" valueReference="340" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 240 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[49]" valueReference="341" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 245 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[50]" valueReference="342" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 250 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[51]" valueReference="343" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 255 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[52]" valueReference="344" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 260 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[53]" valueReference="345" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 265 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[54]" valueReference="346" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 270 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[55]" valueReference="347" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 275 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[56]" valueReference="348" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 280 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[57]" valueReference="349" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 285 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[58]" valueReference="350" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 290 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[59]" valueReference="351" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 295 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[60]" valueReference="352" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 300 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[61]" valueReference="353" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 305 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[62]" valueReference="354" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 310 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[63]" valueReference="355" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 315 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[64]" valueReference="356" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 320 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[65]" valueReference="357" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 325 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[66]" valueReference="358" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 330 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[67]" valueReference="359" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 335 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[68]" valueReference="360" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 340 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[69]" valueReference="361" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 345 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[70]" valueReference="362" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 350 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.film_thickness[71]" valueReference="363" description="Nominal film thickness h (with elastic and thermal deformation) on the mid-plane z = L/2 at theta = 355 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[0]" valueReference="364" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 0 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[1]" valueReference="365" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 5 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[2]" valueReference="366" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 10 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[3]" valueReference="367" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 15 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[4]" valueReference="368" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 20 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[5]" valueReference="369" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 25 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[6]" valueReference="370" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 30 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[7]" valueReference="371" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 35 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[8]" valueReference="372" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 40 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[9]" valueReference="373" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 45 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[10]" valueReference="374" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 50 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[11]" valueReference="375" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 55 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[12]" valueReference="376" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 60 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[13]" valueReference="377" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 65 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[14]" valueReference="378" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 70 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[15]" valueReference="379" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 75 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[16]" valueReference="380" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 80 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[17]" valueReference="381" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 85 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[18]" valueReference="382" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 90 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[19]" valueReference="383" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 95 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[20]" valueReference="384" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 100 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[21]" valueReference="385" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 105 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[22]" valueReference="386" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 110 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[23]" valueReference="387" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 115 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[24]" valueReference="388" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 120 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[25]" valueReference="389" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 125 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[26]" valueReference="390" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 130 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[27]" valueReference="391" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 135 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[28]" valueReference="392" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 140 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[29]" valueReference="393" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 145 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[30]" valueReference="394" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 150 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[31]" valueReference="395" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 155 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[32]" valueReference="396" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 160 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[33]" valueReference="397" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 165 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[34]" valueReference="398" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 170 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[35]" valueReference="399" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 175 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[36]" valueReference="400" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 180 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[37]" valueReference="401" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 185 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[38]" valueReference="402" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 190 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[39]" valueReference="403" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 195 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[40]" valueReference="404" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 200 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[41]" valueReference="405" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 205 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[42]" valueReference="406" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 210 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[43]" valueReference="407" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 215 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[44]" valueReference="408" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 220 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[45]" valueReference="409" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 225 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[46]" valueReference="410" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 230 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[47]" valueReference="411" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 235 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[48]" valueReference="412" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 240 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[49]" valueReference="413" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 245 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[50]" valueReference="414" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 250 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[51]" valueReference="415" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 255 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[52]" valueReference="416" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 260 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[53]" valueReference="417" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 265 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[54]" valueReference="418" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 270 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[55]" valueReference="419" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 275 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[56]" valueReference="420" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 280 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[57]" valueReference="421" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 285 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[58]" valueReference="422" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 290 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[59]" valueReference="423" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 295 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[60]" valueReference="424" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 300 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[61]" valueReference="425" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 305 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[62]" valueReference="426" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 310 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[63]" valueReference="427" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 315 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[64]" valueReference="428" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 320 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[65]" valueReference="429" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 325 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[66]" valueReference="430" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 330 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[67]" valueReference="431" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 335 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[68]" valueReference="432" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 340 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[69]" valueReference="433" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 345 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[70]" valueReference="434" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 350 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.elastic_deformation[71]" valueReference="435" description="Elastic radial deflection of the bore (opens the gap) on the mid-plane z = L/2 at theta = 355 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[0]" valueReference="436" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 0 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[1]" valueReference="437" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 5 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[2]" valueReference="438" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 10 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[3]" valueReference="439" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 15 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[4]" valueReference="440" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 20 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[5]" valueReference="441" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 25 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[6]" valueReference="442" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 30 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[7]" valueReference="443" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 35 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[8]" valueReference="444" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 40 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[9]" valueReference="445" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 45 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[10]" valueReference="446" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 50 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[11]" valueReference="447" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 55 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[12]" valueReference="448" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 60 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[13]" valueReference="449" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 65 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[14]" valueReference="450" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 70 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[15]" valueReference="451" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 75 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[16]" valueReference="452" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 80 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[17]" valueReference="453" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 85 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[18]" valueReference="454" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 90 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[19]" valueReference="455" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 95 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[20]" valueReference="456" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 100 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[21]" valueReference="457" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 105 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[22]" valueReference="458" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 110 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[23]" valueReference="459" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 115 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[24]" valueReference="460" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 120 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[25]" valueReference="461" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 125 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[26]" valueReference="462" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 130 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[27]" valueReference="463" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 135 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[28]" valueReference="464" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 140 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[29]" valueReference="465" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 145 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[30]" valueReference="466" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 150 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[31]" valueReference="467" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 155 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[32]" valueReference="468" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 160 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[33]" valueReference="469" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 165 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[34]" valueReference="470" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 170 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[35]" valueReference="471" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 175 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[36]" valueReference="472" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 180 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[37]" valueReference="473" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 185 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[38]" valueReference="474" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 190 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[39]" valueReference="475" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 195 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[40]" valueReference="476" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 200 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[41]" valueReference="477" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 205 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[42]" valueReference="478" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 210 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[43]" valueReference="479" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 215 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[44]" valueReference="480" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 220 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[45]" valueReference="481" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 225 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[46]" valueReference="482" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 230 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[47]" valueReference="483" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 235 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[48]" valueReference="484" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 240 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[49]" valueReference="485" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 245 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[50]" valueReference="486" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 250 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[51]" valueReference="487" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 255 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[52]" valueReference="488" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 260 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[53]" valueReference="489" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 265 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[54]" valueReference="490" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 270 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[55]" valueReference="491" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 275 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[56]" valueReference="492" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 280 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[57]" valueReference="493" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 285 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[58]" valueReference="494" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 290 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[59]" valueReference="495" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 295 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[60]" valueReference="496" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 300 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[61]" valueReference="497" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 305 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[62]" valueReference="498" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 310 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[63]" valueReference="499" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 315 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[64]" valueReference="500" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 320 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[65]" valueReference="501" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 325 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[66]" valueReference="502" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 330 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[67]" valueReference="503" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 335 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[68]" valueReference="504" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 340 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[69]" valueReference="505" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 345 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[70]" valueReference="506" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 350 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.theta.thermal_expansion[71]" valueReference="507" description="Thermal reduction of the gap: bore growth plus journal growth on the mid-plane z = L/2 at theta = 355 deg (counter-clockwise from +x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.temperature[0]" valueReference="508" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) at z/L = 0/16 along the cell column at profile.z.theta_max_temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.temperature[1]" valueReference="509" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) at z/L = 1/16 along the cell column at profile.z.theta_max_temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.temperature[2]" valueReference="510" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) at z/L = 2/16 along the cell column at profile.z.theta_max_temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.temperature[3]" valueReference="511" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) at z/L = 3/16 along the cell column at profile.z.theta_max_temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.temperature[4]" valueReference="512" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) at z/L = 4/16 along the cell column at profile.z.theta_max_temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.temperature[5]" valueReference="513" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) at z/L = 5/16 along the cell column at profile.z.theta_max_temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.temperature[6]" valueReference="514" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) at z/L = 6/16 along the cell column at profile.z.theta_max_temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.temperature[7]" valueReference="515" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) at z/L = 7/16 along the cell column at profile.z.theta_max_temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.temperature[8]" valueReference="516" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) at z/L = 8/16 along the cell column at profile.z.theta_max_temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.temperature[9]" valueReference="517" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) at z/L = 9/16 along the cell column at profile.z.theta_max_temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.temperature[10]" valueReference="518" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) at z/L = 10/16 along the cell column at profile.z.theta_max_temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.temperature[11]" valueReference="519" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) at z/L = 11/16 along the cell column at profile.z.theta_max_temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.temperature[12]" valueReference="520" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) at z/L = 12/16 along the cell column at profile.z.theta_max_temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.temperature[13]" valueReference="521" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) at z/L = 13/16 along the cell column at profile.z.theta_max_temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.temperature[14]" valueReference="522" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) at z/L = 14/16 along the cell column at profile.z.theta_max_temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.temperature[15]" valueReference="523" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) at z/L = 15/16 along the cell column at profile.z.theta_max_temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.temperature[16]" valueReference="524" description="Bore-surface temperature (shell-oil interface; the supply temperature when model.thermal is off) at z/L = 16/16 along the cell column at profile.z.theta_max_temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="K" displayUnit="degC"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.fluid_pressure[0]" valueReference="525" description="Fluid-film pressure (gauge) at z/L = 0/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.fluid_pressure[1]" valueReference="526" description="Fluid-film pressure (gauge) at z/L = 1/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.fluid_pressure[2]" valueReference="527" description="Fluid-film pressure (gauge) at z/L = 2/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.fluid_pressure[3]" valueReference="528" description="Fluid-film pressure (gauge) at z/L = 3/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.fluid_pressure[4]" valueReference="529" description="Fluid-film pressure (gauge) at z/L = 4/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.fluid_pressure[5]" valueReference="530" description="Fluid-film pressure (gauge) at z/L = 5/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.fluid_pressure[6]" valueReference="531" description="Fluid-film pressure (gauge) at z/L = 6/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.fluid_pressure[7]" valueReference="532" description="Fluid-film pressure (gauge) at z/L = 7/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.fluid_pressure[8]" valueReference="533" description="Fluid-film pressure (gauge) at z/L = 8/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.fluid_pressure[9]" valueReference="534" description="Fluid-film pressure (gauge) at z/L = 9/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.fluid_pressure[10]" valueReference="535" description="Fluid-film pressure (gauge) at z/L = 10/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.fluid_pressure[11]" valueReference="536" description="Fluid-film pressure (gauge) at z/L = 11/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.fluid_pressure[12]" valueReference="537" description="Fluid-film pressure (gauge) at z/L = 12/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.fluid_pressure[13]" valueReference="538" description="Fluid-film pressure (gauge) at z/L = 13/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.fluid_pressure[14]" valueReference="539" description="Fluid-film pressure (gauge) at z/L = 14/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.fluid_pressure[15]" valueReference="540" description="Fluid-film pressure (gauge) at z/L = 15/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.fluid_pressure[16]" valueReference="541" description="Fluid-film pressure (gauge) at z/L = 16/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.contact_pressure[0]" valueReference="542" description="Asperity contact pressure at z/L = 0/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.contact_pressure[1]" valueReference="543" description="Asperity contact pressure at z/L = 1/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.contact_pressure[2]" valueReference="544" description="Asperity contact pressure at z/L = 2/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.contact_pressure[3]" valueReference="545" description="Asperity contact pressure at z/L = 3/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.contact_pressure[4]" valueReference="546" description="Asperity contact pressure at z/L = 4/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.contact_pressure[5]" valueReference="547" description="Asperity contact pressure at z/L = 5/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.contact_pressure[6]" valueReference="548" description="Asperity contact pressure at z/L = 6/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.contact_pressure[7]" valueReference="549" description="Asperity contact pressure at z/L = 7/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.contact_pressure[8]" valueReference="550" description="Asperity contact pressure at z/L = 8/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.contact_pressure[9]" valueReference="551" description="Asperity contact pressure at z/L = 9/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.contact_pressure[10]" valueReference="552" description="Asperity contact pressure at z/L = 10/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.contact_pressure[11]" valueReference="553" description="Asperity contact pressure at z/L = 11/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.contact_pressure[12]" valueReference="554" description="Asperity contact pressure at z/L = 12/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.contact_pressure[13]" valueReference="555" description="Asperity contact pressure at z/L = 13/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.contact_pressure[14]" valueReference="556" description="Asperity contact pressure at z/L = 14/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.contact_pressure[15]" valueReference="557" description="Asperity contact pressure at z/L = 15/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.contact_pressure[16]" valueReference="558" description="Asperity contact pressure at z/L = 16/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="MPa"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.film_thickness[0]" valueReference="559" description="Nominal film thickness h (with elastic and thermal deformation) at z/L = 0/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.film_thickness[1]" valueReference="560" description="Nominal film thickness h (with elastic and thermal deformation) at z/L = 1/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.film_thickness[2]" valueReference="561" description="Nominal film thickness h (with elastic and thermal deformation) at z/L = 2/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.film_thickness[3]" valueReference="562" description="Nominal film thickness h (with elastic and thermal deformation) at z/L = 3/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.film_thickness[4]" valueReference="563" description="Nominal film thickness h (with elastic and thermal deformation) at z/L = 4/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.film_thickness[5]" valueReference="564" description="Nominal film thickness h (with elastic and thermal deformation) at z/L = 5/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.film_thickness[6]" valueReference="565" description="Nominal film thickness h (with elastic and thermal deformation) at z/L = 6/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.film_thickness[7]" valueReference="566" description="Nominal film thickness h (with elastic and thermal deformation) at z/L = 7/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.film_thickness[8]" valueReference="567" description="Nominal film thickness h (with elastic and thermal deformation) at z/L = 8/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.film_thickness[9]" valueReference="568" description="Nominal film thickness h (with elastic and thermal deformation) at z/L = 9/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.film_thickness[10]" valueReference="569" description="Nominal film thickness h (with elastic and thermal deformation) at z/L = 10/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.film_thickness[11]" valueReference="570" description="Nominal film thickness h (with elastic and thermal deformation) at z/L = 11/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.film_thickness[12]" valueReference="571" description="Nominal film thickness h (with elastic and thermal deformation) at z/L = 12/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.film_thickness[13]" valueReference="572" description="Nominal film thickness h (with elastic and thermal deformation) at z/L = 13/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.film_thickness[14]" valueReference="573" description="Nominal film thickness h (with elastic and thermal deformation) at z/L = 14/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.film_thickness[15]" valueReference="574" description="Nominal film thickness h (with elastic and thermal deformation) at z/L = 15/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.film_thickness[16]" valueReference="575" description="Nominal film thickness h (with elastic and thermal deformation) at z/L = 16/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.elastic_deformation[0]" valueReference="576" description="Elastic radial deflection of the bore (opens the gap) at z/L = 0/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.elastic_deformation[1]" valueReference="577" description="Elastic radial deflection of the bore (opens the gap) at z/L = 1/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.elastic_deformation[2]" valueReference="578" description="Elastic radial deflection of the bore (opens the gap) at z/L = 2/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.elastic_deformation[3]" valueReference="579" description="Elastic radial deflection of the bore (opens the gap) at z/L = 3/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.elastic_deformation[4]" valueReference="580" description="Elastic radial deflection of the bore (opens the gap) at z/L = 4/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.elastic_deformation[5]" valueReference="581" description="Elastic radial deflection of the bore (opens the gap) at z/L = 5/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.elastic_deformation[6]" valueReference="582" description="Elastic radial deflection of the bore (opens the gap) at z/L = 6/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.elastic_deformation[7]" valueReference="583" description="Elastic radial deflection of the bore (opens the gap) at z/L = 7/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.elastic_deformation[8]" valueReference="584" description="Elastic radial deflection of the bore (opens the gap) at z/L = 8/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.elastic_deformation[9]" valueReference="585" description="Elastic radial deflection of the bore (opens the gap) at z/L = 9/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.elastic_deformation[10]" valueReference="586" description="Elastic radial deflection of the bore (opens the gap) at z/L = 10/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.elastic_deformation[11]" valueReference="587" description="Elastic radial deflection of the bore (opens the gap) at z/L = 11/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.elastic_deformation[12]" valueReference="588" description="Elastic radial deflection of the bore (opens the gap) at z/L = 12/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.elastic_deformation[13]" valueReference="589" description="Elastic radial deflection of the bore (opens the gap) at z/L = 13/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.elastic_deformation[14]" valueReference="590" description="Elastic radial deflection of the bore (opens the gap) at z/L = 14/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.elastic_deformation[15]" valueReference="591" description="Elastic radial deflection of the bore (opens the gap) at z/L = 15/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.elastic_deformation[16]" valueReference="592" description="Elastic radial deflection of the bore (opens the gap) at z/L = 16/16 along the cell column at profile.z.theta_max_pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.thermal_expansion[0]" valueReference="593" description="Thermal reduction of the gap: bore growth plus journal growth at z/L = 0/16 along the cell column at profile.z.theta_max_temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.thermal_expansion[1]" valueReference="594" description="Thermal reduction of the gap: bore growth plus journal growth at z/L = 1/16 along the cell column at profile.z.theta_max_temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.thermal_expansion[2]" valueReference="595" description="Thermal reduction of the gap: bore growth plus journal growth at z/L = 2/16 along the cell column at profile.z.theta_max_temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.thermal_expansion[3]" valueReference="596" description="Thermal reduction of the gap: bore growth plus journal growth at z/L = 3/16 along the cell column at profile.z.theta_max_temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.thermal_expansion[4]" valueReference="597" description="Thermal reduction of the gap: bore growth plus journal growth at z/L = 4/16 along the cell column at profile.z.theta_max_temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.thermal_expansion[5]" valueReference="598" description="Thermal reduction of the gap: bore growth plus journal growth at z/L = 5/16 along the cell column at profile.z.theta_max_temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.thermal_expansion[6]" valueReference="599" description="Thermal reduction of the gap: bore growth plus journal growth at z/L = 6/16 along the cell column at profile.z.theta_max_temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.thermal_expansion[7]" valueReference="600" description="Thermal reduction of the gap: bore growth plus journal growth at z/L = 7/16 along the cell column at profile.z.theta_max_temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.thermal_expansion[8]" valueReference="601" description="Thermal reduction of the gap: bore growth plus journal growth at z/L = 8/16 along the cell column at profile.z.theta_max_temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.thermal_expansion[9]" valueReference="602" description="Thermal reduction of the gap: bore growth plus journal growth at z/L = 9/16 along the cell column at profile.z.theta_max_temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.thermal_expansion[10]" valueReference="603" description="Thermal reduction of the gap: bore growth plus journal growth at z/L = 10/16 along the cell column at profile.z.theta_max_temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.thermal_expansion[11]" valueReference="604" description="Thermal reduction of the gap: bore growth plus journal growth at z/L = 11/16 along the cell column at profile.z.theta_max_temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.thermal_expansion[12]" valueReference="605" description="Thermal reduction of the gap: bore growth plus journal growth at z/L = 12/16 along the cell column at profile.z.theta_max_temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.thermal_expansion[13]" valueReference="606" description="Thermal reduction of the gap: bore growth plus journal growth at z/L = 13/16 along the cell column at profile.z.theta_max_temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.thermal_expansion[14]" valueReference="607" description="Thermal reduction of the gap: bore growth plus journal growth at z/L = 14/16 along the cell column at profile.z.theta_max_temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.thermal_expansion[15]" valueReference="608" description="Thermal reduction of the gap: bore growth plus journal growth at z/L = 15/16 along the cell column at profile.z.theta_max_temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.thermal_expansion[16]" valueReference="609" description="Thermal reduction of the gap: bore growth plus journal growth at z/L = 16/16 along the cell column at profile.z.theta_max_temperature" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="um"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.theta_max_temperature" valueReference="610" description="Angle of the cell column of the largest bore-surface temperature (axial temperature and thermal-expansion profiles)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="profile.z.theta_max_pressure" valueReference="611" description="Angle of the cell column of the largest total pressure p + p_c (axial pressure, contact-pressure, film and elastic profiles)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="163" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="166" dependencies=""/>
      <Unknown index="167" dependencies=""/>
      <Unknown index="168" dependencies=""/>
      <Unknown index="169" dependencies=""/>
      <Unknown index="170" dependencies=""/>
      <Unknown index="171" dependencies=""/>
      <Unknown index="172" dependencies=""/>
      <Unknown index="173" dependencies=""/>
      <Unknown index="174" dependencies=""/>
      <Unknown index="175" dependencies=""/>
      <Unknown index="176" dependencies=""/>
      <Unknown index="177" dependencies=""/>
      <Unknown index="178" dependencies=""/>
      <Unknown index="179" dependencies=""/>
      <Unknown index="180" dependencies=""/>
      <Unknown index="181" dependencies=""/>
      <Unknown index="182" dependencies=""/>
      <Unknown index="183" dependencies=""/>
      <Unknown index="184" dependencies=""/>
      <Unknown index="185" dependencies=""/>
      <Unknown index="186" dependencies=""/>
      <Unknown index="187" dependencies=""/>
      <Unknown index="188" dependencies=""/>
      <Unknown index="189" dependencies=""/>
      <Unknown index="190" dependencies=""/>
      <Unknown index="191" dependencies=""/>
      <Unknown index="192" dependencies=""/>
      <Unknown index="193" dependencies=""/>
      <Unknown index="194" dependencies=""/>
      <Unknown index="195" dependencies=""/>
      <Unknown index="196" dependencies=""/>
      <Unknown index="197" dependencies=""/>
      <Unknown index="198" dependencies=""/>
      <Unknown index="199" dependencies=""/>
      <Unknown index="200" dependencies=""/>
      <Unknown index="201" dependencies=""/>
      <Unknown index="202" dependencies=""/>
      <Unknown index="203" dependencies=""/>
      <Unknown index="204" dependencies=""/>
      <Unknown index="205" dependencies=""/>
      <Unknown index="206" dependencies=""/>
      <Unknown index="207" dependencies=""/>
      <Unknown index="208" dependencies=""/>
      <Unknown index="209" dependencies=""/>
      <Unknown index="210" dependencies=""/>
      <Unknown index="211" dependencies=""/>
      <Unknown index="212" dependencies=""/>
      <Unknown index="213" dependencies=""/>
      <Unknown index="214" dependencies=""/>
      <Unknown index="215" dependencies=""/>
      <Unknown index="216" dependencies=""/>
      <Unknown index="217" dependencies=""/>
      <Unknown index="218" dependencies=""/>
      <Unknown index="219" dependencies=""/>
      <Unknown index="220" dependencies=""/>
      <Unknown index="221" dependencies=""/>
      <Unknown index="222" dependencies=""/>
      <Unknown index="223" dependencies=""/>
      <Unknown index="224" dependencies=""/>
      <Unknown index="225" dependencies=""/>
      <Unknown index="226" dependencies=""/>
      <Unknown index="227" dependencies=""/>
      <Unknown index="228" dependencies=""/>
      <Unknown index="229" dependencies=""/>
      <Unknown index="230" dependencies=""/>
      <Unknown index="231" dependencies=""/>
      <Unknown index="232" dependencies=""/>
      <Unknown index="233" dependencies=""/>
      <Unknown index="234" dependencies=""/>
      <Unknown index="235" dependencies=""/>
      <Unknown index="236" dependencies=""/>
      <Unknown index="237" dependencies=""/>
      <Unknown index="238" dependencies=""/>
      <Unknown index="239" dependencies=""/>
      <Unknown index="240" dependencies=""/>
      <Unknown index="241" dependencies=""/>
      <Unknown index="242" dependencies=""/>
      <Unknown index="243" dependencies=""/>
      <Unknown index="244" dependencies=""/>
      <Unknown index="245" dependencies=""/>
      <Unknown index="246" dependencies=""/>
      <Unknown index="247" dependencies=""/>
      <Unknown index="248" dependencies=""/>
      <Unknown index="249" dependencies=""/>
      <Unknown index="250" dependencies=""/>
      <Unknown index="251" dependencies=""/>
      <Unknown index="252" dependencies=""/>
      <Unknown index="253" dependencies=""/>
      <Unknown index="254" dependencies=""/>
      <Unknown index="255" dependencies=""/>
      <Unknown index="256" dependencies=""/>
      <Unknown index="257" dependencies=""/>
      <Unknown index="258" dependencies=""/>
      <Unknown index="259" dependencies=""/>
      <Unknown index="260" dependencies=""/>
      <Unknown index="261" dependencies=""/>
      <Unknown index="262" dependencies=""/>
      <Unknown index="263" dependencies=""/>
      <Unknown index="264" dependencies=""/>
      <Unknown index="265" dependencies=""/>
      <Unknown index="266" dependencies=""/>
      <Unknown index="267" dependencies=""/>
      <Unknown index="268" dependencies=""/>
      <Unknown index="269" dependencies=""/>
      <Unknown index="270" dependencies=""/>
      <Unknown index="271" dependencies=""/>
      <Unknown index="272" dependencies=""/>
      <Unknown index="273" dependencies=""/>
      <Unknown index="274" dependencies=""/>
      <Unknown index="275" dependencies=""/>
      <Unknown index="276" dependencies=""/>
      <Unknown index="277" dependencies=""/>
      <Unknown index="278" dependencies=""/>
      <Unknown index="279" dependencies=""/>
      <Unknown index="280" dependencies=""/>
      <Unknown index="281" dependencies=""/>
      <Unknown index="282" dependencies=""/>
      <Unknown index="283" dependencies=""/>
      <Unknown index="284" dependencies=""/>
      <Unknown index="285" dependencies=""/>
      <Unknown index="286" dependencies=""/>
      <Unknown index="287" dependencies=""/>
      <Unknown index="288" dependencies=""/>
      <Unknown index="289" dependencies=""/>
      <Unknown index="290" dependencies=""/>
      <Unknown index="291" dependencies=""/>
      <Unknown index="292" dependencies=""/>
      <Unknown index="293" dependencies=""/>
      <Unknown index="294" dependencies=""/>
      <Unknown index="295" dependencies=""/>
      <Unknown index="296" dependencies=""/>
      <Unknown index="297" dependencies=""/>
      <Unknown index="298" dependencies=""/>
      <Unknown index="299" dependencies=""/>
      <Unknown index="300" dependencies=""/>
      <Unknown index="301" dependencies=""/>
      <Unknown index="302" dependencies=""/>
      <Unknown index="303" dependencies=""/>
      <Unknown index="304" dependencies=""/>
      <Unknown index="305" dependencies=""/>
      <Unknown index="306" dependencies=""/>
      <Unknown index="307" dependencies=""/>
      <Unknown index="308" dependencies=""/>
      <Unknown index="309" dependencies=""/>
      <Unknown index="310" dependencies=""/>
      <Unknown index="311" dependencies=""/>
      <Unknown index="312" dependencies=""/>
      <Unknown index="313" dependencies=""/>
      <Unknown index="314" dependencies=""/>
      <Unknown index="315" dependencies=""/>
      <Unknown index="316" dependencies=""/>
      <Unknown index="317" dependencies=""/>
      <Unknown index="318" dependencies=""/>
      <Unknown index="319" dependencies=""/>
      <Unknown index="320" dependencies=""/>
      <Unknown index="321" dependencies=""/>
      <Unknown index="322" dependencies=""/>
      <Unknown index="323" dependencies=""/>
      <Unknown index="324" dependencies=""/>
      <Unknown index="325" dependencies=""/>
      <Unknown index="326" dependencies=""/>
      <Unknown index="327" dependencies=""/>
      <Unknown index="328" dependencies=""/>
      <Unknown index="329" dependencies=""/>
      <Unknown index="330" dependencies=""/>
      <Unknown index="331" dependencies=""/>
      <Unknown index="332" dependencies=""/>
      <Unknown index="333" dependencies=""/>
      <Unknown index="334" dependencies=""/>
      <Unknown index="335" dependencies=""/>
      <Unknown index="336" dependencies=""/>
      <Unknown index="337" dependencies=""/>
      <Unknown index="338" dependencies=""/>
      <Unknown index="339" dependencies=""/>
      <Unknown index="340" dependencies=""/>
      <Unknown index="341" dependencies=""/>
      <Unknown index="342" dependencies=""/>
      <Unknown index="343" dependencies=""/>
      <Unknown index="344" dependencies=""/>
      <Unknown index="345" dependencies=""/>
      <Unknown index="346" dependencies=""/>
      <Unknown index="347" dependencies=""/>
      <Unknown index="348" dependencies=""/>
      <Unknown index="349" dependencies=""/>
      <Unknown index="350" dependencies=""/>
      <Unknown index="351" dependencies=""/>
      <Unknown index="352" dependencies=""/>
      <Unknown index="353" dependencies=""/>
      <Unknown index="354" dependencies=""/>
      <Unknown index="355" dependencies=""/>
      <Unknown index="356" dependencies=""/>
      <Unknown index="357" dependencies=""/>
      <Unknown index="358" dependencies=""/>
      <Unknown index="359" dependencies=""/>
      <Unknown index="360" dependencies=""/>
      <Unknown index="361" dependencies=""/>
      <Unknown index="362" dependencies=""/>
      <Unknown index="363" dependencies=""/>
      <Unknown index="364" dependencies=""/>
      <Unknown index="365" dependencies=""/>
      <Unknown index="366" dependencies=""/>
      <Unknown index="367" dependencies=""/>
      <Unknown index="368" dependencies=""/>
      <Unknown index="369" dependencies=""/>
      <Unknown index="370" dependencies=""/>
      <Unknown index="371" dependencies=""/>
      <Unknown index="372" dependencies=""/>
      <Unknown index="373" dependencies=""/>
      <Unknown index="374" dependencies=""/>
      <Unknown index="375" dependencies=""/>
      <Unknown index="376" dependencies=""/>
      <Unknown index="377" dependencies=""/>
      <Unknown index="378" dependencies=""/>
      <Unknown index="379" dependencies=""/>
      <Unknown index="380" dependencies=""/>
      <Unknown index="381" dependencies=""/>
      <Unknown index="382" dependencies=""/>
      <Unknown index="383" dependencies=""/>
      <Unknown index="384" dependencies=""/>
      <Unknown index="385" dependencies=""/>
      <Unknown index="386" dependencies=""/>
      <Unknown index="387" dependencies=""/>
      <Unknown index="388" dependencies=""/>
      <Unknown index="389" dependencies=""/>
      <Unknown index="390" dependencies=""/>
      <Unknown index="391" dependencies=""/>
      <Unknown index="392" dependencies=""/>
      <Unknown index="393" dependencies=""/>
      <Unknown index="394" dependencies=""/>
      <Unknown index="395" dependencies=""/>
      <Unknown index="396" dependencies=""/>
      <Unknown index="397" dependencies=""/>
      <Unknown index="398" dependencies=""/>
      <Unknown index="399" dependencies=""/>
      <Unknown index="400" dependencies=""/>
      <Unknown index="401" dependencies=""/>
      <Unknown index="402" dependencies=""/>
      <Unknown index="403" dependencies=""/>
      <Unknown index="404" dependencies=""/>
      <Unknown index="405" dependencies=""/>
      <Unknown index="406" dependencies=""/>
      <Unknown index="407" dependencies=""/>
      <Unknown index="408" dependencies=""/>
      <Unknown index="409" dependencies=""/>
      <Unknown index="410" dependencies=""/>
      <Unknown index="411" dependencies=""/>
      <Unknown index="412" dependencies=""/>
      <Unknown index="413" dependencies=""/>
      <Unknown index="414" dependencies=""/>
      <Unknown index="415" dependencies=""/>
      <Unknown index="416" dependencies=""/>
      <Unknown index="417" dependencies=""/>
      <Unknown index="418" dependencies=""/>
      <Unknown index="419" dependencies=""/>
      <Unknown index="420" dependencies=""/>
      <Unknown index="421" dependencies=""/>
      <Unknown index="422" dependencies=""/>
      <Unknown index="423" dependencies=""/>
      <Unknown index="424" dependencies=""/>
      <Unknown index="425" dependencies=""/>
      <Unknown index="426" dependencies=""/>
      <Unknown index="427" dependencies=""/>
      <Unknown index="428" dependencies=""/>
      <Unknown index="429" dependencies=""/>
      <Unknown index="430" dependencies=""/>
      <Unknown index="431" dependencies=""/>
      <Unknown index="432" dependencies=""/>
      <Unknown index="433" dependencies=""/>
      <Unknown index="434" dependencies=""/>
      <Unknown index="435" dependencies=""/>
      <Unknown index="436" dependencies=""/>
      <Unknown index="437" dependencies=""/>
      <Unknown index="438" dependencies=""/>
      <Unknown index="439" dependencies=""/>
      <Unknown index="440" dependencies=""/>
      <Unknown index="441" dependencies=""/>
      <Unknown index="442" dependencies=""/>
      <Unknown index="443" dependencies=""/>
      <Unknown index="444" dependencies=""/>
      <Unknown index="445" dependencies=""/>
      <Unknown index="446" dependencies=""/>
      <Unknown index="447" dependencies=""/>
      <Unknown index="448" dependencies=""/>
      <Unknown index="449" dependencies=""/>
      <Unknown index="450" dependencies=""/>
      <Unknown index="451" dependencies=""/>
      <Unknown index="452" dependencies=""/>
      <Unknown index="453" dependencies=""/>
      <Unknown index="454" dependencies=""/>
      <Unknown index="455" dependencies=""/>
      <Unknown index="456" dependencies=""/>
      <Unknown index="457" dependencies=""/>
      <Unknown index="458" dependencies=""/>
      <Unknown index="459" dependencies=""/>
      <Unknown index="460" dependencies=""/>
      <Unknown index="461" dependencies=""/>
      <Unknown index="462" dependencies=""/>
      <Unknown index="463" dependencies=""/>
      <Unknown index="464" dependencies=""/>
      <Unknown index="465" dependencies=""/>
      <Unknown index="466" dependencies=""/>
      <Unknown index="467" dependencies=""/>
      <Unknown index="468" dependencies=""/>
      <Unknown index="469" dependencies=""/>
      <Unknown index="470" dependencies=""/>
      <Unknown index="471" dependencies=""/>
      <Unknown index="472" dependencies=""/>
      <Unknown index="473" dependencies=""/>
      <Unknown index="474" dependencies=""/>
      <Unknown index="475" dependencies=""/>
      <Unknown index="476" dependencies=""/>
      <Unknown index="477" dependencies=""/>
      <Unknown index="478" dependencies=""/>
      <Unknown index="479" dependencies=""/>
      <Unknown index="480" dependencies=""/>
      <Unknown index="481" dependencies=""/>
      <Unknown index="482" dependencies=""/>
      <Unknown index="483" dependencies=""/>
      <Unknown index="484" dependencies=""/>
      <Unknown index="485" dependencies=""/>
      <Unknown index="486" dependencies=""/>
      <Unknown index="487" dependencies=""/>
      <Unknown index="488" dependencies=""/>
      <Unknown index="489" dependencies=""/>
      <Unknown index="490" dependencies=""/>
      <Unknown index="491" dependencies=""/>
      <Unknown index="492" dependencies=""/>
      <Unknown index="493" dependencies=""/>
      <Unknown index="494" dependencies=""/>
      <Unknown index="495" dependencies=""/>
      <Unknown index="496" dependencies=""/>
      <Unknown index="497" dependencies=""/>
      <Unknown index="498" dependencies=""/>
      <Unknown index="499" dependencies=""/>
      <Unknown index="500" dependencies=""/>
      <Unknown index="501" dependencies=""/>
      <Unknown index="502" dependencies=""/>
      <Unknown index="503" dependencies=""/>
      <Unknown index="504" dependencies=""/>
      <Unknown index="505" dependencies=""/>
      <Unknown index="506" dependencies=""/>
      <Unknown index="507" dependencies=""/>
      <Unknown index="508" dependencies=""/>
      <Unknown index="509" dependencies=""/>
      <Unknown index="510" dependencies=""/>
      <Unknown index="511" dependencies=""/>
      <Unknown index="512" dependencies=""/>
      <Unknown index="513" dependencies=""/>
      <Unknown index="514" dependencies=""/>
      <Unknown index="515" dependencies=""/>
      <Unknown index="516" dependencies=""/>
      <Unknown index="517" dependencies=""/>
      <Unknown index="518" dependencies=""/>
      <Unknown index="519" dependencies=""/>
      <Unknown index="520" dependencies=""/>
      <Unknown index="521" dependencies=""/>
      <Unknown index="522" dependencies=""/>
      <Unknown index="523" dependencies=""/>
      <Unknown index="524" dependencies=""/>
      <Unknown index="525" dependencies=""/>
      <Unknown index="526" dependencies=""/>
      <Unknown index="527" dependencies=""/>
      <Unknown index="528" dependencies=""/>
      <Unknown index="529" dependencies=""/>
      <Unknown index="530" dependencies=""/>
      <Unknown index="531" dependencies=""/>
      <Unknown index="532" dependencies=""/>
      <Unknown index="533" dependencies=""/>
      <Unknown index="534" dependencies=""/>
      <Unknown index="535" dependencies=""/>
      <Unknown index="536" dependencies=""/>
      <Unknown index="537" dependencies=""/>
      <Unknown index="538" dependencies=""/>
      <Unknown index="539" dependencies=""/>
      <Unknown index="540" dependencies=""/>
      <Unknown index="541" dependencies=""/>
      <Unknown index="542" dependencies=""/>
      <Unknown index="543" dependencies=""/>
      <Unknown index="544" dependencies=""/>
      <Unknown index="545" dependencies=""/>
      <Unknown index="546" dependencies=""/>
      <Unknown index="547" dependencies=""/>
      <Unknown index="548" dependencies=""/>
      <Unknown index="549" dependencies=""/>
      <Unknown index="550" dependencies=""/>
      <Unknown index="551" dependencies=""/>
      <Unknown index="552" dependencies=""/>
      <Unknown index="553" dependencies=""/>
      <Unknown index="554" dependencies=""/>
      <Unknown index="555" dependencies=""/>
      <Unknown index="556" dependencies=""/>
      <Unknown index="557" dependencies=""/>
      <Unknown index="558" dependencies=""/>
      <Unknown index="559" dependencies=""/>
      <Unknown index="560" dependencies=""/>
      <Unknown index="561" dependencies=""/>
      <Unknown index="562" dependencies=""/>
      <Unknown index="563" dependencies=""/>
      <Unknown index="564" dependencies=""/>
      <Unknown index="565" dependencies=""/>
      <Unknown index="566" dependencies=""/>
      <Unknown index="567" dependencies=""/>
      <Unknown index="568" dependencies=""/>
      <Unknown index="569" dependencies=""/>
      <Unknown index="570" dependencies=""/>
      <Unknown index="571" dependencies=""/>
      <Unknown index="572" dependencies=""/>
      <Unknown index="573" dependencies=""/>
      <Unknown index="574" dependencies=""/>
      <Unknown index="575" dependencies=""/>
      <Unknown index="576" dependencies=""/>
      <Unknown index="577" dependencies=""/>
      <Unknown index="578" dependencies=""/>
      <Unknown index="579" dependencies=""/>
      <Unknown index="580" dependencies=""/>
      <Unknown index="581" dependencies=""/>
      <Unknown index="582" dependencies=""/>
      <Unknown index="583" dependencies=""/>
      <Unknown index="584" dependencies=""/>
      <Unknown index="585" dependencies=""/>
      <Unknown index="586" dependencies=""/>
      <Unknown index="587" dependencies=""/>
      <Unknown index="588" dependencies=""/>
      <Unknown index="589" dependencies=""/>
      <Unknown index="590" dependencies=""/>
      <Unknown index="591" dependencies=""/>
      <Unknown index="592" dependencies=""/>
      <Unknown index="593" dependencies=""/>
      <Unknown index="594" dependencies=""/>
      <Unknown index="595" dependencies=""/>
      <Unknown index="596" dependencies=""/>
      <Unknown index="597" dependencies=""/>
      <Unknown index="598" dependencies=""/>
      <Unknown index="599" dependencies=""/>
      <Unknown index="600" dependencies=""/>
      <Unknown index="601" dependencies=""/>
      <Unknown index="602" dependencies=""/>
      <Unknown index="603" dependencies=""/>
      <Unknown index="604" dependencies=""/>
      <Unknown index="605" dependencies=""/>
      <Unknown index="606" dependencies=""/>
      <Unknown index="607" dependencies=""/>
      <Unknown index="608" dependencies=""/>
      <Unknown index="609" dependencies=""/>
      <Unknown index="610" dependencies=""/>
      <Unknown index="611" dependencies=""/>
      <Unknown index="612" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="3" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="4" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="5" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="6" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="7" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="8" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="9" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="10" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="11" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="12" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="13" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="14" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="15" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="16" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="17" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="77" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="78" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="79" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="80" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="81" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="82" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="83" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="84" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="85" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="86" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="87" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="88" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="89" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="90" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="91" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="92" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="93" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="94" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="95" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="96" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="97" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="98" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="99" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="100" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="101" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="102" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="103" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="104" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="105" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="106" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="107" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="108" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="109" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="110" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="111" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="112" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="113" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="114" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="115" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="116" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="117" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="118" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="119" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="120" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="121" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="122" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="123" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="124" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="125" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="126" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="127" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="128" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="129" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="130" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="131" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="132" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="133" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="134" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="135" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="136" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="137" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="138" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="139" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="140" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="141" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="142" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="143" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="144" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="145" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="146" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="147" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="148" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="149" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="150" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="151" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="152" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="153" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="154" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="155" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="156" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="157" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="158" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="159" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="160" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="161" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="162" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="163" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="164" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="165" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="166" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="167" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="168" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="169" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="170" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="171" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="172" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="173" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="174" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="175" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="176" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="177" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="178" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="179" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="180" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="181" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="182" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="183" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="184" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="185" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="186" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="187" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="188" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="189" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="190" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="191" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="192" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="193" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="194" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="195" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="196" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="197" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="198" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="199" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="200" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="201" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="202" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="203" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="204" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="205" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="206" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="207" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="208" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="209" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="210" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="211" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="212" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="213" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="214" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="215" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="216" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="217" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="218" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="219" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="220" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="221" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="222" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="223" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="224" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="225" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="226" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="227" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="228" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="229" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="230" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="231" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="232" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="233" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="234" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="235" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="236" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="237" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="238" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="239" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="240" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="241" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="242" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="243" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="244" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="245" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="246" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="247" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="248" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="249" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="250" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="251" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="252" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="253" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="254" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="255" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="256" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="257" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="258" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="259" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="260" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="261" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="262" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="263" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="264" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="265" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="266" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="267" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="268" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="269" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="270" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="271" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="272" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="273" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="274" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="275" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="276" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="277" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="278" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="279" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="280" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="281" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="282" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="283" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="284" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="285" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="286" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="287" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="288" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="289" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="290" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="291" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="292" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="293" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="294" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="295" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="296" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="297" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="298" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="299" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="300" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="301" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="302" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="303" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="304" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="305" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="306" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="307" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="308" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="309" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="310" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="311" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="312" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="313" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="314" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="315" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="316" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="317" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="318" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="319" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="320" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="321" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="322" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="323" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="324" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="325" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="326" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="327" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="328" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="329" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="330" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="331" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="332" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="333" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="334" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="335" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="336" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="337" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="338" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="339" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="340" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="341" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="342" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="343" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="344" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="345" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="346" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="347" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="348" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="349" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="350" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="351" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="352" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="353" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="354" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="355" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="356" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="357" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="358" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="359" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="360" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="361" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="362" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="363" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="364" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="365" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="366" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="367" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="368" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="369" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="370" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="371" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="372" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="373" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="374" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="375" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="376" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="377" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="378" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="379" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="380" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="381" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="382" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="383" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="384" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="385" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="386" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="387" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="388" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="389" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="390" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="391" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="392" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="393" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="394" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="395" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="396" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="397" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="398" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="399" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="400" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="401" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="402" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="403" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="404" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="405" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="406" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="407" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="408" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="409" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="410" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="411" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="412" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="413" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="414" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="415" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="416" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="417" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="418" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="419" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="420" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="421" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="422" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="423" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="424" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="425" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="426" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="427" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="428" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="429" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="430" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="431" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="432" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="433" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="434" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="435" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="436" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="437" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="438" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="439" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="440" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="441" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="442" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="443" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="444" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="445" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="446" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="447" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="448" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="449" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="450" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="451" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="452" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="453" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="454" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="455" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="456" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="457" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="458" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="459" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="460" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="461" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="462" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="463" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="464" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="465" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="466" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="467" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="468" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="469" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="470" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="471" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="472" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="473" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="474" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="475" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="476" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="477" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="478" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="479" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="480" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="481" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="482" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="483" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="484" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="485" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="486" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="487" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="488" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="489" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="490" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="491" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="492" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="493" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="494" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="495" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="496" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="497" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="498" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="499" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="500" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="501" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="502" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="503" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="504" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="505" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="506" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="507" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="508" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="509" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="510" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="511" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="512" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="513" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="514" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="515" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="516" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="517" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="518" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="519" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="520" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="521" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="522" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="523" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="524" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="525" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="526" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="527" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="528" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="529" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="530" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="531" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="532" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="533" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="534" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="535" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="536" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="537" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="538" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="539" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="540" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="541" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="542" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="543" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="544" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="545" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="546" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="547" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="548" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="549" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="550" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="551" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="552" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="553" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="554" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="555" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="556" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="557" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="558" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="559" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="560" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="561" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="562" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="563" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="564" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="565" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="566" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="567" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="568" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="569" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="570" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="571" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="572" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="573" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="574" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="575" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="576" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="577" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="578" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="579" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="580" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="581" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="582" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="583" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="584" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="585" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="586" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="587" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="588" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="589" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="590" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="591" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="592" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="593" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="594" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="595" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="596" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="597" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="598" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="599" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="600" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="601" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="602" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="603" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="604" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="605" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="606" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="607" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="608" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="609" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="610" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="611" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
      <Unknown index="612" dependencies="2 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
