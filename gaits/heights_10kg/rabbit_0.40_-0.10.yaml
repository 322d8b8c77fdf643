format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12948529204532222
  theta_minus: 0.40537504518350503
bezier:
  degree: 5
  coefficients:
    q31: [-0.11074014317772521, 0.086173394677166004, 0.038839498834013136, 0.21173248709044534, 0.16378843138357232, 0.14005474923885178]
    q32: [0.14005474923885178, 0.0016760267448107102, -0.53794037554637686, -0.67094122247718191, -0.37402227557611212, -0.11074014317772521]
    q41: [0.12200880002497048, -0.068085276561054134, 7.2117443920415199e-18, 0, 0.38440321405655442, 0.69013968964947103]
    q42: [0.69013968964947103, 1.1184557384877822, 1.8, 1.8, 0.92585416228412099, 0.12200880002497048]
properties:
  dtheta_plus: 0.8597275870890797
  step_length: 0.40000000000000002
  step_height: -0.10000000000000001
  step_duration: 0.60586588196426683
  speed: 0.66021212269482354
  max_abs_torque: 11.862852094432654
  min_normal_force_mg: 0.19201399063467781
  max_friction_ratio: 0.29000190671774873
  swing_clearance_mid: 0.22179376440636528
  cost_of_transport: 0.17085125289072184
  torque_cost: 92.815126156413797
  zero_dynamics_eigenvalue: 0.35884196541911662
  impact_friction_ratio: 0.21204431637226079
  liftoff_velocity: 0.74660797594985284
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.4 m, height -0.1 m, degree 5, started from rabbit_0.40_-0.05.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 92.8144
  max_constraint_violation: 7.15216e-06
  feasible: true
  evaluations: 766
  seconds: 0.243482
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.1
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
  constraint.periodicity: -7.15216e-06
  constraint.eigenvalue: -0.541158
  constraint.phase_velocity: -8.69759
  constraint.torque_q31: -0.998925
  constraint.torque_q32: -0.995764
  constraint.torque_q41: -0.993746
  constraint.torque_q42: -0.995093
  constraint.normal_force: 3.31035e-06
  constraint.friction+: -0.0548033
  constraint.friction-: -0.14473
  constraint.torso: -0.867084
  constraint.clearance: -1.1097e-07
  constraint.corner_previous_front: -0.232528
  constraint.corner_current_front: -3.1899
  constraint.clearance_mid: -3.43588
  constraint.swing_descent: -5.78994
  constraint.impact_friction+: -0.696557
  constraint.impact_friction-: -0.281692
  constraint.liftoff: -0.406966
