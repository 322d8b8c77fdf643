format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.10781385603120763
  theta_minus: 0.4537527707230945
bezier:
  degree: 5
  coefficients:
    q31: [-0.07036311982215035, 0.14857213836254854, -0.078411025756421726, 0.20685488713369127, 0.11305060418551935, 0.088972946949468695]
    q32: [0.088972946949468695, -0.027750785850009535, -0.8545057441138747, -0.5560577190872783, -0.35271378834070682, -0.07036311982215035]
    q41: [0.11755533339263195, -0.12162483253388427, 0, 0.19682841407254562, 0.62440640720399188, 0.92201645335799809]
    q42: [0.92201645335799809, 1.3009272392539821, 1.8, 1.8, 1.0164962307815413, 0.11755533339263195]
properties:
  dtheta_plus: 0.76958934153156888
  step_length: 0.39999999999999991
  step_height: -0.14999999999999999
  step_duration: 0.64035821163444706
  speed: 0.62465037963523873
  max_abs_torque: 20.575332578179705
  min_normal_force_mg: 0.19812777531621634
  max_friction_ratio: 0.25355703267925028
  swing_clearance_mid: 0.22542663040032584
  cost_of_transport: 0.28206838688288005
  torque_cost: 205.86868392724119
  zero_dynamics_eigenvalue: 0.27896749208827482
  impact_friction_ratio: 0.16697474289415123
  liftoff_velocity: 0.70409662604834511
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.4 m, height -0.15 m, degree 5, started from rabbit_0.40_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:23Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 205.869
  max_constraint_violation: 2.11464e-06
  feasible: true
  evaluations: 844
  seconds: 0.198199
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.15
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
  constraint.periodicity: 2.59048e-07
  constraint.eigenvalue: -0.621033
  constraint.phase_velocity: -6.23823
  constraint.torque_q31: -0.996719
  constraint.torque_q32: -0.986988
  constraint.torque_q41: -0.988892
  constraint.torque_q42: -0.981185
  constraint.normal_force: 2.11464e-06
  constraint.friction+: -0.0854481
  constraint.friction-: -0.10687
  constraint.torso: -0.839619
  constraint.clearance: -1.65455e-09
  constraint.corner_previous_front: -0.0892255
  constraint.corner_current_front: -3.6331
  constraint.clearance_mid: -3.50853
  constraint.swing_descent: -6.87473
  constraint.impact_friction+: -0.657867
  constraint.impact_friction-: -0.328478
  constraint.liftoff: -0.339474
  constraint.speed_min: -1.08217
