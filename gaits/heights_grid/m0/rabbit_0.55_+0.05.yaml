format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.3782034586956064
  theta_minus: 0.34555879485997526
bezier:
  degree: 5
  coefficients:
    q31: [-1.1562691440090487, -1.4972825690641591, -0.78598691417480493, 0.71131128417666634, -0.075921886489235063, -0.12440924313667406]
    q32: [-0.12440924313667406, -0.44507503756899092, -0.76070100149037767, -0.44820691610761054, -1.5, -1.1562691440090487]
    q41: [0.66730618001665543, 0.88833515585683642, 7.2227452324439851e-16, 8.9278320843875483e-16, 0, 0.051110885383069522]
    q42: [0.051110885383069522, 0.2051192189093029, 1.8, 1.7999999999999994, 1.7999999999999992, 0.66730618001665543]
properties:
  dtheta_plus: 0.80238173169963967
  step_length: 0.55000000000000016
  step_height: 0.050000000000000003
  step_duration: 1.2264405460895125
  speed: 0.44845223174793675
  max_abs_torque: 45.951600676279639
  min_normal_force_mg: 0.51998476009435723
  max_friction_ratio: 0.49999995378931233
  swing_clearance_mid: 0.21583318204875046
  cost_of_transport: 0.25673254493728032
  torque_cost: 1279.4857457580383
  zero_dynamics_eigenvalue: 0.43244145683664992
  impact_friction_ratio: 0.30567133826669368
  liftoff_velocity: 0.28059882983294698
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.55 m, height 0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1279.48
  max_constraint_violation: 2.95105e-06
  feasible: true
  evaluations: 546
  seconds: 0.126405
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.05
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
  constraint.periodicity: -2.95105e-06
  constraint.eigenvalue: -0.467559
  constraint.phase_velocity: -2.81636
  constraint.torque_q31: -0.907112
  constraint.torque_q32: -0.973722
  constraint.torque_q41: -0.949057
  constraint.torque_q42: -0.989776
  constraint.normal_force: -0.319984
  constraint.friction+: 2.63984e-07
  constraint.friction-: -0.295952
  constraint.torso: 5.14393e-09
  constraint.clearance: -4.34976e-09
  constraint.corner_current_back: -4.20562
  constraint.corner_target_near: -1.57625e-09
  constraint.clearance_mid: -3.31666
  constraint.swing_descent: -10.2099
  constraint.impact_friction+: -0.77048
  constraint.impact_friction-: -0.185841
  constraint.liftoff: -0.226896
  constraint.speed_min: -0.494876
