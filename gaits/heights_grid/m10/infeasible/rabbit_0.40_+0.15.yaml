format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.36168450913774453
  theta_minus: 0.21344500596215832
bezier:
  degree: 5
  coefficients:
    q31: [-1.2291599673595068, -1.9224178514325729, -0.94700131389330677, 0.46981326433783815, 0.30890622998211353, -0.24555046828023097]
    q32: [-0.24555046828023097, -1.0221765689602131, 1.4999999999876268, -0.9007152133318348, -1.4999999999972928, -1.2291599673595068]
    q41: [1.2000012, 1.4947894757165845, 1.0597149460028765e-11, 0.051915570058149264, 1.5126518093655505e-11, 0.38304123204125373]
    q42: [0.38304123204125373, 0.86629840102873723, 1.7999999999903533, 1.7999999999966383, 1.7999999999896628, 1.2000012]
properties:
  dtheta_plus: 0.308565818912231
  step_length: 0.39999999999999991
  step_height: 0.14999999999999999
  step_duration: 462979.86336038588
  speed: 8.6396846095364173e-07
  max_abs_torque: 105.74738288616538
  min_normal_force_mg: 0.97395239885579132
  max_friction_ratio: 0.31015812588012093
  swing_clearance_mid: 0.38544337006072538
  cost_of_transport: 1.085323165203709
  torque_cost: 2836379579.6975498
  zero_dynamics_eigenvalue: 0.4488797393115424
  impact_friction_ratio: 0.31021364344327396
  liftoff_velocity: 0.057692085691315981
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.4 m, height 0.15 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:13:58Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 19333.2
  max_constraint_violation: 0.31939
  feasible: false
  evaluations: 1010
  seconds: 0.179153
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: 0.15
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
  constraint.periodicity: -0.31939
  constraint.eigenvalue: -0.45112
  constraint.phase_velocity: -0.192917
  constraint.torque_q31: 0.00149597
  constraint.torque_q32: -0.609907
  constraint.torque_q41: 0.00534091
  constraint.torque_q42: -0.956155
  constraint.normal_force: -0.41003
  constraint.friction+: 0.0413706
  constraint.friction-: -0.0458038
  constraint.torso: 0.0123275
  constraint.reach: 1.00552e-06
  constraint.clearance: 0.0470949
  constraint.corner_current_back: -4.92213
  constraint.corner_target_near: -2.02014
  constraint.clearance_mid: -6.70887
  constraint.swing_descent: -23.2765
  constraint.impact_friction+: -0.181265
  constraint.impact_friction-: -0.773835
  constraint.liftoff: -0.143579
  constraint.speed_min: 0.0302314
