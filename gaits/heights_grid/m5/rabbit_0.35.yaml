format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20203274142737507
  theta_minus: 0.24145021875693742
bezier:
  degree: 5
  coefficients:
    q31: [-0.37567194877948884, -0.15598928465184816, -0.059376621941796937, 0.079649728263809241, 0.076485662043951672, 0.16152863983273019]
    q32: [0.16152863983273019, 0.17542556643451351, -0.17705078820181203, -0.75538125150009272, -0.74023060080168313, -0.37567194877948884]
    q41: [0.28268569754645018, 0.047757598510139831, 6.7796127058602551e-17, 4.9723769550241373e-20, 1.4184052939396003e-17, 0.095250440690637095]
    q42: [0.095250440690637095, 0.24164861784129346, 1.3557292809090322, 1.8, 1.1815828153738572, 0.28268569754645018]
properties:
  dtheta_plus: 0.89017120047034348
  step_length: 0.34999999999999992
  step_duration: 0.80122763515297502
  speed: 0.43682966568318116
  max_abs_torque: 14.617578137712282
  min_normal_force_mg: 0.77660424686760399
  max_friction_ratio: 0.33419348674375754
  swing_clearance_mid: 0.1640212251843533
  cost_of_transport: 0.14371707399349795
  torque_cost: 123.87470087806948
  zero_dynamics_eigenvalue: 0.68936730416345882
  impact_friction_ratio: 0.35368919985817621
  liftoff_velocity: 0.43988399901777975
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.35 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:10Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 123.874
  max_constraint_violation: 3.85615e-06
  feasible: true
  evaluations: 582
  seconds: 0.090552
  nlopt_status: 3
  settings.step_length: 0.35
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.5
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -3.85615e-06
  constraint.eigenvalue: -0.210633
  constraint.phase_velocity: -2.68052
  constraint.torque_q31: -0.990933
  constraint.torque_q32: -0.995088
  constraint.torque_q41: -0.997389
  constraint.torque_q42: -0.990503
  constraint.normal_force: -0.576601
  constraint.friction+: -0.141015
  constraint.friction-: -0.292714
  constraint.torso: -0.927602
  constraint.reach: -0.4
  constraint.clearance: -3.82957e-07
  constraint.clearance_mid: -2.28042
  constraint.swing_descent: -4.39488
  constraint.impact_friction+: -0.804832
  constraint.impact_friction-: -0.137937
  constraint.liftoff: -0.37805
  constraint.speed_min: -0.456122
