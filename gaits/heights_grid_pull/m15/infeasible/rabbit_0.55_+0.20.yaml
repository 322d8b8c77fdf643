format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.55675432056511298
  theta_minus: 0.25848805638952133
bezier:
  degree: 5
  coefficients:
    q31: [-1.3071595517247194, -2.8230744227329776, -0.13679477373197746, -1.5, 0.73492362463979566, -0.074607745878835452]
    q32: [-0.074607745878835452, -1.5333464328166935, 1.5, -1.4999999999997722, -1.5, -1.3071595517247194]
    q41: [1.2000012, 1.8018279191780093, 0, 1.7922133894952474, 1.4761394904783001e-12, 0.36538234221750027]
    q42: [0.36538234221750027, 0.96532909845193049, 1.7999999999990903, 1.7999999999995711, 1.8, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.55000000000000004
  step_height: 0.20000000000000001
  step_duration: 815242.37695463689
  speed: 6.7464598939832109e-07
  max_abs_torque: 79.756350558734695
  min_normal_force_mg: 1.0545808288356311
  max_friction_ratio: 0.35429535371330267
  swing_clearance_mid: 0.24691678495767544
  cost_of_transport: 0.83818367376226521
  torque_cost: 6574105224.6865282
  zero_dynamics_eigenvalue: 0.37995438720189473
  impact_friction_ratio: 0.1627415722839379
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.55 m, height 0.2 m, degree 5, started from rabbit_0.55_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:57Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 20183.5
  max_constraint_violation: 0.692829
  feasible: false
  evaluations: 1113
  seconds: 0.258131
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.2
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
  constraint.periodicity: -0.692829
  constraint.eigenvalue: -0.520046
  constraint.phase_velocity: 0.522661
  constraint.torque_q31: -0.293902
  constraint.torque_q32: -0.913375
  constraint.torque_q41: -0.285507
  constraint.torque_q42: -0.986779
  constraint.normal_force: -0.763739
  constraint.friction+: -0.37514
  constraint.friction-: -0.0477608
  constraint.torso: 0.13255
  constraint.contact_pull: -0.437307
  constraint.reach: 0.000480628
  constraint.clearance: 0.131622
  constraint.corner_current_back: -3.82388
  constraint.corner_target_near: -2.10229
  constraint.clearance_mid: -3.93834
  constraint.swing_descent: -24.2511
  constraint.touchdown_forward: -11.8907
  constraint.impact_friction+: -0.332879
  constraint.impact_friction-: -0.654136
  constraint.liftoff: -0.103397
  constraint.speed_min: -0.023247
