format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.16366784811757873
  theta_minus: 0.35098723804643789
bezier:
  degree: 5
  coefficients:
    q31: [-0.18223043433408165, 0.045608798493829289, 0.08638195226385019, 0.047097389044528107, 0.20046487113926226, 0.21051044982535141]
    q32: [0.21051044982535141, 0.095514427359871965, -0.3341875957093442, -0.8983805443840176, -0.51329856213900438, -0.18223043433408165]
    q41: [0.14134306889768999, -0.068295118732426913, 1.7780280354051832e-18, 3.4950167590488534e-18, 0.096392212221371301, 0.3851714729068571]
    q42: [0.3851714729068571, 0.82104292634941167, 1.8, 1.8, 1.0016064071305688, 0.14134306889768999]
properties:
  dtheta_plus: 0.98208906061506152
  step_length: 0.40000000000000002
  step_height: -0.050000000000000003
  step_duration: 0.61149597944198908
  speed: 0.65413349138454457
  max_abs_torque: 12.815828419177915
  min_normal_force_mg: 0.20000034878091361
  max_friction_ratio: 0.50004218708886339
  swing_clearance_mid: 0.21263029893637064
  cost_of_transport: 0.145227975788118
  torque_cost: 68.072883527605754
  zero_dynamics_eigenvalue: 0.48565562262020401
  impact_friction_ratio: 0.25937525683100093
  liftoff_velocity: 0.69583039610750552
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.4 m, height -0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:23Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 68.0729
  max_constraint_violation: 8.37233e-06
  feasible: true
  evaluations: 850
  seconds: 0.200821
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.05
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
  constraint.periodicity: 4.01858e-07
  constraint.eigenvalue: -0.414344
  constraint.phase_velocity: -8.46127
  constraint.torque_q31: -0.998604
  constraint.torque_q32: -0.9927
  constraint.torque_q41: -0.99902
  constraint.torque_q42: -0.994006
  constraint.normal_force: -7.02101e-07
  constraint.friction+: 8.37233e-06
  constraint.friction-: -0.200009
  constraint.torso: -0.905316
  constraint.clearance: 7.18191e-07
  constraint.corner_previous_front: -0.486355
  constraint.corner_current_front: -3.06469
  constraint.clearance_mid: -3.25261
  constraint.swing_descent: -4.14378
  constraint.impact_friction+: -0.735052
  constraint.impact_friction-: -0.232917
  constraint.liftoff: -0.420441
  constraint.speed_min: -1.18044
