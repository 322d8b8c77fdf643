format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.4091238586195341
  theta_minus: 0.33989933529267619
bezier:
  degree: 5
  coefficients:
    q31: [-1.2244829149398764, -1.8483173373199515, -0.77033845035820903, 0.57606751123393996, 0.19339934940131986, -0.039379737803609038]
    q32: [-0.039379737803609038, -0.53350782439652855, 1.0755421569806802, -1.5, -1.5, -1.2244829149398764]
    q41: [0.9438651788214818, 1.3251036560864682, 0, 4.912791094074942e-20, 0, 0.071705212373367647]
    q42: [0.071705212373367647, 0.213065716147188, 1.8, 1.7254174371652489, 1.8, 0.9438651788214818]
properties:
  dtheta_plus: 0.6487599357858107
  step_length: 0.55000000000000004
  step_height: 0.10000000000000001
  step_duration: 1.4495669309531698
  speed: 0.37942366665218064
  max_abs_torque: 114.1234503181187
  min_normal_force_mg: 1.0727979377350605
  max_friction_ratio: 0.40143917589095718
  swing_clearance_mid: 0.25129549908150345
  cost_of_transport: 0.5982697380026305
  torque_cost: 6937.3286068448479
  zero_dynamics_eigenvalue: 0.45656082232741652
  impact_friction_ratio: 0.039606244627000832
  liftoff_velocity: 0.10091672805321694
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.55 m, height 0.1 m, degree 5, started from rabbit_0.55_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:45Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6937.32
  max_constraint_violation: 3.74565e-06
  feasible: true
  evaluations: 4651
  seconds: 0.755919
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -3.74565e-06
  constraint.eigenvalue: -0.443439
  constraint.phase_velocity: -1.12928
  constraint.torque_q31: -0.75057
  constraint.torque_q32: -0.779219
  constraint.torque_q41: -0.421145
  constraint.torque_q42: -0.968949
  constraint.normal_force: -0.872797
  constraint.friction+: -0.188917
  constraint.friction-: -0.192458
  constraint.torso: 9.05603e-08
  constraint.reach: -0.4
  constraint.clearance: -1.02007e-08
  constraint.corner_current_back: -4.25414
  constraint.corner_target_near: -1.54203
  constraint.clearance_mid: -4.02591
  constraint.swing_descent: -14.9391
  constraint.impact_friction+: -0.539184
  constraint.impact_friction-: -0.460033
  constraint.liftoff: -0.110798
  constraint.speed_min: -0.264819
