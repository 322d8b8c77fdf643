format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.58073587311174191
  theta_minus: 0.074099903049142435
bezier:
  degree: 5
  coefficients:
    q31: [-1.3901913961448902, -2.2765894067150034, -0.5807628973468405, 0.24630054044365107, 0.20549334152768212, -0.33557420895982576]
    q32: [-0.33557420895982576, -1.2222724366443063, 1.4807712247803184, -1.4999924557570279, -1.4999999999957849, -1.3901913961448902]
    q41: [0.94392647787182882, 1.1723715676397553, 0, 0, 0, 0.14436365582346866]
    q42: [0.14436365582346866, 0.36374375958579419, 1.8, 1.8, 1.8, 0.94392647787182882]
properties:
  dtheta_plus: 0
  step_length: 0.44999999999999996
  step_height: 0.20000000000000001
  step_duration: 654835.77616088325
  speed: 6.8719519669224943e-07
  max_abs_torque: 153.61301566442444
  min_normal_force_mg: 0.35677579653266117
  max_friction_ratio: 1.6201872906990602
  swing_clearance_mid: 0.22631889961199858
  cost_of_transport: 1.6623162975443766
  torque_cost: 11135502253.450233
  zero_dynamics_eigenvalue: 0.46931448504587187
  impact_friction_ratio: 0.13343715282445548
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.45 m, height 0.2 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:29Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 9.64704e+09
  max_constraint_violation: 235.741
  feasible: false
  evaluations: 552
  seconds: 0.149822
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.45
  settings.step_height: 0.2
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
  constraint.periodicity: -1.20225
  constraint.eigenvalue: -0.430686
  constraint.phase_velocity: 235.741
  constraint.torque_q31: 0.0231307
  constraint.torque_q32: -0.532823
  constraint.torque_q41: -0.689368
  constraint.torque_q42: -0.98036
  constraint.normal_force: -0.161221
  constraint.friction+: -0.505285
  constraint.friction-: 0.477055
  constraint.torso: 0.102998
  constraint.reach: -0.4
  constraint.clearance: 0.245266
  constraint.corner_current_back: -4.56027
  constraint.corner_target_near: -1.24217
  constraint.clearance_mid: -3.52638
  constraint.swing_descent: -18.2524
  constraint.impact_friction+: -0.627872
  constraint.impact_friction-: -0.363342
  constraint.liftoff: -0.173206
  constraint.speed_min: 0.999997
