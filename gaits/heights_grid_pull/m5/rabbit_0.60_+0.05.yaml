format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.42058035074064343
  theta_minus: 0.3691611370542569
bezier:
  degree: 5
  coefficients:
    q31: [-1.1475786588415207, -1.6843890524483647, -0.6097520553655108, 0.57998393297796413, -0.0099645643454876892, -0.056911531809480553]
    q32: [-0.056911531809480553, -0.44077715856140215, -0.30026204038122173, -1.3706780705679742, -1.4656354849430777, -1.1475786588415207]
    q41: [0.61442998472070209, 1.0353594763581226, 2.9222636680273362e-20, 0, 1.3552527156068805e-20, 0.012578706246422574]
    q42: [0.012578706246422574, 0.12715729197672943, 1.7043861039194161, 1.7430373081603898, 1.2228639336120997, 0.61442998472070209]
properties:
  dtheta_plus: 0.77347388996530764
  step_length: 0.6000000000000002
  step_height: 0.050000000000000003
  step_duration: 1.2723647056744898
  speed: 0.47156290749352076
  max_abs_torque: 65.353929903889679
  min_normal_force_mg: 0.77014583277552229
  max_friction_ratio: 0.46687818504051598
  swing_clearance_mid: 0.16151153279847141
  cost_of_transport: 0.32467284730239337
  torque_cost: 2257.112217469471
  zero_dynamics_eigenvalue: 0.43375475867715246
  impact_friction_ratio: 0.12380319987641522
  liftoff_velocity: 0.23746553239285256
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.6 m, height 0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:15Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2257.11
  max_constraint_violation: 1.55843e-06
  feasible: true
  evaluations: 3704
  seconds: 0.982629
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: -1.55843e-06
  constraint.eigenvalue: -0.466245
  constraint.phase_velocity: -2.74695
  constraint.torque_q31: -0.81017
  constraint.torque_q32: -0.982395
  constraint.torque_q41: -0.955929
  constraint.torque_q42: -0.995396
  constraint.normal_force: -0.570146
  constraint.friction+: -0.0255085
  constraint.friction-: -0.282266
  constraint.torso: -0.00380872
  constraint.contact_pull: 1.18596e-06
  constraint.reach: -0.4
  constraint.clearance: -5.625e-09
  constraint.corner_current_back: -2.80176
  constraint.corner_target_near: -1.88891
  constraint.clearance_mid: -2.23023
  constraint.swing_descent: -10.3296
  constraint.touchdown_forward: -1.62298e-08
  constraint.impact_friction+: -0.619077
  constraint.impact_friction-: -0.373346
  constraint.liftoff: -0.186688
  constraint.speed_min: -0.571898
