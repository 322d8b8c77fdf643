format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37139315975001108
  theta_minus: 0.31383987673964148
bezier:
  degree: 5
  coefficients:
    q31: [-1.2049840315848437, -1.8391466404031556, -0.7196224046675489, 0.7086972255232652, 0.24564858956570101, -0.1484477073339962]
    q32: [-0.1484477073339962, -0.82568345245745989, 0.40113246246616141, -1.439866023361785, -1.5, -1.2049840315848437]
    q41: [0.99668810923811435, 1.2770859461823412, 8.6276129029362863e-18, 0, 6.7677932485618597e-19, 0.25408153371572445]
    q42: [0.25408153371572445, 0.62056236068143855, 1.8, 1.4169345069981754, 1.8, 0.99668810923811435]
properties:
  dtheta_plus: 0.61687180891948767
  step_length: 0.5
  step_height: 0.10000000000000001
  step_duration: 1.296299919280711
  speed: 0.38571320769458911
  max_abs_torque: 85.96769035211797
  min_normal_force_mg: 0.6113484670337116
  max_friction_ratio: 0.37924712121782583
  swing_clearance_mid: 0.19289760780126358
  cost_of_transport: 0.53391391541309385
  torque_cost: 3935.8492818193617
  zero_dynamics_eigenvalue: 0.40702657361247202
  impact_friction_ratio: 0.10570863178809044
  liftoff_velocity: 0.1630666953258742
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.5 m, height 0.1 m, degree 5, started from rabbit_0.50_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:02Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3935.84
  max_constraint_violation: 3.94647e-06
  feasible: true
  evaluations: 5908
  seconds: 0.968198
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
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
  constraint.periodicity: -3.94647e-06
  constraint.eigenvalue: -0.492973
  constraint.phase_velocity: -1.56774
  constraint.torque_q31: -0.865556
  constraint.torque_q32: -0.870052
  constraint.torque_q41: -0.671534
  constraint.torque_q42: -0.9802
  constraint.normal_force: -0.411348
  constraint.friction+: -0.16204
  constraint.friction-: -0.164405
  constraint.torso: 4.14507e-08
  constraint.reach: -7.57859e-09
  constraint.clearance: -1.07349e-08
  constraint.corner_current_back: -3.5693
  constraint.corner_target_near: -3.25279
  constraint.clearance_mid: -2.85795
  constraint.swing_descent: -18.3214
  constraint.impact_friction+: -0.392107
  constraint.impact_friction-: -0.602353
  constraint.liftoff: -0.18839
  constraint.speed_min: -0.285785
