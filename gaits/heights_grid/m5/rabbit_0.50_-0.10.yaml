format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.16928083726889087
  theta_minus: 0.48927271430421071
bezier:
  degree: 5
  coefficients:
    q31: [-0.18768667245180609, 0.041085312189434953, 0.13581369896455714, 0.16523702826624667, 0.25876055197076403, 0.30611843871284544]
    q32: [0.30611843871284544, 0.2017190172176741, -0.21943012270972787, -0.80213992956809632, -0.50252822031515276, -0.18768667245180609]
    q41: [0.14254597619682902, -0.038618986407711386, 0, 0, 0.21761953320936114, 0.47204285701372911]
    q42: [0.47204285701372911, 0.88682177307407795, 1.8, 1.8, 1.0428755235301657, 0.14254597619682902]
properties:
  dtheta_plus: 1.1132347700119716
  step_length: 0.49999999999999994
  step_height: -0.10000000000000001
  step_duration: 0.61400616796314134
  speed: 0.81432406722991557
  max_abs_torque: 18.142737483224238
  min_normal_force_mg: 0.19366332517524523
  max_friction_ratio: 0.50004824594074115
  swing_clearance_mid: 0.22643459489344023
  cost_of_transport: 0.14085817469280967
  torque_cost: 74.726128068679287
  zero_dynamics_eigenvalue: 0.36595051691487096
  impact_friction_ratio: 0.28253051512447269
  liftoff_velocity: 0.780289814851575
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.5 m, height -0.1 m, degree 5, started from rabbit_0.50_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:31Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 74.7261
  max_constraint_violation: 9.65514e-06
  feasible: true
  evaluations: 563
  seconds: 0.137573
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: 4.70717e-07
  constraint.eigenvalue: -0.534049
  constraint.phase_velocity: -14.3783
  constraint.torque_q31: -0.997675
  constraint.torque_q32: -0.992528
  constraint.torque_q41: -0.999247
  constraint.torque_q42: -0.985371
  constraint.normal_force: 3.46669e-06
  constraint.friction+: 9.65514e-06
  constraint.friction-: -0.175202
  constraint.torso: -0.91043
  constraint.clearance: 3.27941e-07
  constraint.corner_previous_front: -0.269687
  constraint.corner_current_front: -3.31808
  constraint.clearance_mid: -3.52869
  constraint.swing_descent: -4.35105
  constraint.impact_friction+: -0.753052
  constraint.impact_friction-: -0.209277
  constraint.liftoff: -0.358577
  constraint.speed_min: -1.71441
