format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.25765448694340759
  theta_minus: 0.44866987388536722
bezier:
  degree: 5
  coefficients:
    q31: [-0.35247439624524241, -0.13804004072319001, 0.0043967575641680754, 0.096685680992033798, 0.22566396951195192, 0.41890483329159395]
    q32: [0.41890483329159395, 0.43393736534714805, -0.022789761783863945, -0.83059603210728283, -0.76279227501278879, -0.35247439624524241]
    q41: [0.17478198861795385, 0.018790165157176991, 0, 0, 0, 0.044672251201830729]
    q42: [0.044672251201830729, 0.22453617154312772, 1.6569063348649229, 1.7999999999999998, 1.2197527408623419, 0.17478198861795385]
properties:
  dtheta_plus: 1.1620143412499049
  step_length: 0.54999999999999993
  step_height: -0.050000000000000003
  step_duration: 0.80506199706665738
  speed: 0.68317719877971228
  max_abs_torque: 20.197191614644485
  min_normal_force_mg: 0.65578311869091832
  max_friction_ratio: 0.5000111025855688
  swing_clearance_mid: 0.20866755255499062
  cost_of_transport: 0.14144958967031973
  torque_cost: 113.52052155944004
  zero_dynamics_eigenvalue: 0.49645536778184141
  impact_friction_ratio: 0.3885374616248129
  liftoff_velocity: 0.60451716085892482
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.55 m, height -0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:57Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 113.521
  max_constraint_violation: 7.25112e-06
  feasible: true
  evaluations: 682
  seconds: 0.194731
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: 7.08513e-07
  constraint.eigenvalue: -0.403545
  constraint.phase_velocity: -7.94049
  constraint.torque_q31: -0.993919
  constraint.torque_q32: -0.996188
  constraint.torque_q41: -0.999072
  constraint.torque_q42: -0.98187
  constraint.normal_force: -0.455783
  constraint.friction+: 7.25112e-06
  constraint.friction-: -0.314066
  constraint.torso: -0.908117
  constraint.clearance: 1.16385e-06
  constraint.corner_previous_front: -0.774315
  constraint.corner_current_front: -2.99071
  constraint.clearance_mid: -3.17335
  constraint.swing_descent: -2.3113
  constraint.impact_friction+: -0.828219
  constraint.impact_friction-: -0.103896
  constraint.liftoff: -0.310625
