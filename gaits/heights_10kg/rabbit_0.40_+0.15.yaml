format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.38872278290023787
  theta_minus: 0.19177123569548082
bezier:
  degree: 5
  coefficients:
    q31: [-1.5741365244026737, -3.6586424918696423, -0.5222584452036978, -1.1000501603196049, 0.77205847710572095, -0.63347256420946396]
    q32: [-0.63347256420946396, -2.8737631394812282, 1.4999965225066461, -1.4910828813143342, -1.4999990120103912, -1.5741365244026737]
    q41: [1.1840689579818202, 1.498393959210419, 0.0019007347893311634, 0.0005485995070066014, 0.0001395716974260188, 0.46372907478683811]
    q42: [0.46372907478683811, 1.1141920813213515, 1.7987356896355655, 1.7311566921224852, 1.8, 1.1840689579818202]
properties:
  dtheta_plus: 0.2084990588519286
  step_length: 0.40000000000000002
  step_height: 0.14999999999999999
  step_duration: 1.5083508865987418
  speed: 0.26519028400744382
  max_abs_torque: 112.41992502773991
  min_normal_force_mg: 0.82882113967941928
  max_friction_ratio: 0.23912010628511479
  swing_clearance_mid: 0.41813742136696325
  cost_of_transport: 1.7962553854231351
  torque_cost: 17330.087350809928
  zero_dynamics_eigenvalue: 0.41236514506387045
  impact_friction_ratio: 0.42830275082313268
  liftoff_velocity: 0.075473581860879213
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.4 m, height 0.15 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:29Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 17331.2
  max_constraint_violation: 6.8207e-06
  feasible: true
  evaluations: 3659
  seconds: 1.07491
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: 0.15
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
  constraint.periodicity: -6.8207e-06
  constraint.eigenvalue: -0.487635
  constraint.phase_velocity: -0.0868091
  constraint.torque_q31: -0.441541
  constraint.torque_q32: -0.900234
  constraint.torque_q41: -0.70879
  constraint.torque_q42: -0.987397
  constraint.normal_force: -0.62882
  constraint.friction+: -0.36785
  constraint.friction-: -0.356204
  constraint.clearance: -8.68485e-06
  constraint.corner_current_back: -4.78818
  constraint.corner_target_near: -2.4981
  constraint.clearance_mid: -7.36275
  constraint.swing_descent: -34.7176
  constraint.impact_friction+: -0.0659066
  constraint.impact_friction-: -0.853328
  constraint.liftoff: -0.240271
