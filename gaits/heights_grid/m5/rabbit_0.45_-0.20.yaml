format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.10523445397316616
  theta_minus: 0.55284687182511971
bezier:
  degree: 5
  coefficients:
    q31: [-0.038565775537797664, 0.18433282417428798, 0.07098975880686266, 0.33853009990190785, 0.19687611645058925, 0.18007566611926337]
    q32: [0.18007566611926337, 0.071659792488261251, -0.59205100912171849, -0.33533941789796751, -0.30450170955832906, -0.038565775537797664]
    q41: [0.14541506198583276, -0.14773481099527425, 0, 0.3136692759362586, 0.75194376012504083, 1.0242948302682824]
    q42: [1.0242948302682824, 1.3342666857347185, 1.8, 1.7999999999999998, 1.1377693294789442, 0.14541506198583276]
properties:
  dtheta_plus: 0.78028116491209143
  step_length: 0.44999999999999996
  step_height: -0.20000000000000001
  step_duration: 0.66433329618150516
  speed: 0.67737083567320344
  max_abs_torque: 32.423806313047834
  min_normal_force_mg: 0.19910491214860759
  max_friction_ratio: 0.27175187281524837
  swing_clearance_mid: 0.24140447746178875
  cost_of_transport: 0.29861829090099501
  torque_cost: 248.53063133142527
  zero_dynamics_eigenvalue: 0.23075827152777728
  impact_friction_ratio: 0.18838486821484202
  liftoff_velocity: 0.6433102095185721
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.45 m, height -0.2 m, degree 5, started from rabbit_0.45_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:28Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 248.531
  max_constraint_violation: 2.47702e-06
  feasible: true
  evaluations: 682
  seconds: 0.165936
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.2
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
  constraint.periodicity: 6.58144e-07
  constraint.eigenvalue: -0.669242
  constraint.phase_velocity: -8.34771
  constraint.torque_q31: -0.994481
  constraint.torque_q32: -0.994355
  constraint.torque_q41: -0.990362
  constraint.torque_q42: -0.953275
  constraint.normal_force: 2.47702e-06
  constraint.friction+: -0.090208
  constraint.friction-: -0.0918617
  constraint.torso: -0.753953
  constraint.clearance: 3.28986e-07
  constraint.corner_previous_front: -0.0675169
  constraint.corner_current_front: -3.69298
  constraint.clearance_mid: -3.82809
  constraint.swing_descent: -6.90443
  constraint.impact_friction+: -0.676486
  constraint.impact_friction-: -0.306229
  constraint.liftoff: -0.262737
  constraint.speed_min: -1.2579
