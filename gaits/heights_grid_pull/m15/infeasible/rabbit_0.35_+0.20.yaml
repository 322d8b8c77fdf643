format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.46142627571680961
  theta_minus: 0.070699061498611576
bezier:
  degree: 5
  coefficients:
    q31: [-1.259327180274632, -1.8117237179883414, -0.0085257523110450709, -0.10673776066501592, 0.25357600879002623, -0.25769869492032033]
    q32: [-0.25769869492032033, -0.87112158936296846, 1.4999999999999696, -0.55239389988521104, -1.4999999999999993, -1.259327180274632]
    q41: [1.2000012, 1.3739541153870478, 2.1238816674611864e-14, 0, 0, 0.26099490372221895]
    q42: [0.26099490372221895, 0.54623443591605569, 1.8, 1.8, 1.8, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.34999999999999981
  step_height: 0.20000000000000001
  step_duration: 532125.33721542009
  speed: 6.5773977580456657e-07
  max_abs_torque: 76.060860377915105
  min_normal_force_mg: 0.4088726534148599
  max_friction_ratio: 0.36181082501570894
  swing_clearance_mid: 0.31970048968814618
  cost_of_transport: 1.1041975902101184
  torque_cost: 3440653931.1990342
  zero_dynamics_eigenvalue: 0.50873602249181626
  impact_friction_ratio: 0.20501985830277392
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.35 m, height 0.2 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:41Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2.42892e+09
  max_constraint_violation: 59.1918
  feasible: false
  evaluations: 282
  seconds: 0.0609912
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.35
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
  constraint.periodicity: -1.66538
  constraint.eigenvalue: -0.391264
  constraint.phase_velocity: 59.1918
  constraint.torque_q31: -0.868642
  constraint.torque_q32: -0.932168
  constraint.torque_q41: -0.416214
  constraint.torque_q42: -0.987686
  constraint.normal_force: -0.216668
  constraint.friction+: -0.185644
  constraint.friction-: -0.111768
  constraint.torso: -0.404806
  constraint.contact_pull: -0.416668
  constraint.reach: -0.270332
  constraint.clearance: 0.277046
  constraint.corner_current_back: -4.73863
  constraint.corner_target_near: -1.05917
  constraint.clearance_mid: -5.39401
  constraint.swing_descent: -24.0541
  constraint.touchdown_forward: -10.2783
  constraint.impact_friction+: -0.28897
  constraint.impact_friction-: -0.690654
  constraint.liftoff: -0.140928
  constraint.speed_min: 0.999998
