format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37590923808798299
  theta_minus: 0.27344514373086748
bezier:
  degree: 5
  coefficients:
    q31: [-0.99308512182923614, -1.1697797431924362, -0.52181048221611537, 0.46876187469800784, -0.2085450793488387, -0.12221772050468385]
    q32: [-0.12221772050468385, -0.28918266079740274, -0.010443109835802296, -1.1996810949563927, -1.5, -0.99308512182923614]
    q41: [0.51285638769940645, 0.72914017011659726, 1.2171500684773646e-15, 1.3824932951905789e-19, 2.8555051389839852e-16, 0.069830348688002808]
    q42: [0.069830348688002808, 0.24947762120637693, 1.8, 1.8, 1.1961771190656059, 0.51285638769940645]
properties:
  dtheta_plus: 0.77770523485544552
  step_length: 0.49999999999999989
  step_height: 0.050000000000000003
  step_duration: 1.3442880566353648
  speed: 0.37194409154497443
  max_abs_torque: 74.235086212604244
  min_normal_force_mg: 1.0916972334341666
  max_friction_ratio: 0.45619209835087793
  swing_clearance_mid: 0.18363337676153096
  cost_of_transport: 0.38050901371442475
  torque_cost: 3188.7290809835799
  zero_dynamics_eigenvalue: 0.55502737469146946
  impact_friction_ratio: 0.13269802992978505
  liftoff_velocity: 0.26999012573810122
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.5 m, height 0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:09Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3188.72
  max_constraint_violation: 2.08207e-06
  feasible: true
  evaluations: 2610
  seconds: 0.417765
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -2.08207e-06
  constraint.eigenvalue: -0.344973
  constraint.phase_velocity: -0.712495
  constraint.torque_q31: -0.758595
  constraint.torque_q32: -0.90637
  constraint.torque_q41: -0.888724
  constraint.torque_q42: -0.981764
  constraint.normal_force: -0.891696
  constraint.friction+: -0.0478243
  constraint.friction-: -0.36015
  constraint.torso: -0.290625
  constraint.contact_pull: -0.283063
  constraint.reach: -0.4
  constraint.clearance: 4.96697e-09
  constraint.corner_current_back: -3.36702
  constraint.corner_target_near: -1.20375
  constraint.clearance_mid: -2.67267
  constraint.swing_descent: -10.0002
  constraint.touchdown_forward: 1.37312e-07
  constraint.impact_friction+: -0.6272
  constraint.impact_friction-: -0.36411
  constraint.liftoff: -0.217197
  constraint.speed_min: -0.239841
