format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.15144665293510864
  theta_minus: 0.59168612777710883
bezier:
  degree: 5
  coefficients:
    q31: [-0.12159022253507493, 0.09861287779040942, 0.097479723130063214, 0.32370846824325089, 0.34686060783781325, 0.41161158683325905]
    q32: [0.41161158683325905, 0.30376660448006104, -0.32014851761252316, -0.59715831702460187, -0.44826317513718605, -0.12159022253507493]
    q41: [0.12830700701776757, -0.045656223449044298, 7.1144163359350605e-17, 0, 0.31728209683848274, 0.54816894970553454]
    q42: [0.54816894970553454, 0.9372021440361632, 1.8, 1.8, 1.1757940603680925, 0.12830700701776757]
properties:
  dtheta_plus: 1.1452885592612168
  step_length: 0.54999999999999982
  step_height: -0.14999999999999999
  step_duration: 0.59968476320967479
  speed: 0.91714853159892096
  max_abs_torque: 30.033812678343118
  min_normal_force_mg: 0.19819841746913641
  max_friction_ratio: 0.38105433935490457
  swing_clearance_mid: 0.23900374329268584
  cost_of_transport: 0.18700221147558349
  torque_cost: 119.22101069646334
  zero_dynamics_eigenvalue: 0.32088138436474117
  impact_friction_ratio: 0.25319097957345127
  liftoff_velocity: 0.77919597199802226
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.55 m, height -0.15 m, degree 5, started from rabbit_0.55_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:39Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 119.221
  max_constraint_violation: 9.6016e-06
  feasible: true
  evaluations: 563
  seconds: 0.182739
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.15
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
  constraint.periodicity: -9.6016e-06
  constraint.eigenvalue: -0.579119
  constraint.phase_velocity: -18.4774
  constraint.torque_q31: -0.997411
  constraint.torque_q32: -0.995318
  constraint.torque_q41: -0.994419
  constraint.torque_q42: -0.95991
  constraint.normal_force: 6.55951e-06
  constraint.friction+: -0.0335054
  constraint.friction-: -0.142332
  constraint.clearance: -4.69646e-07
  constraint.corner_previous_front: -0.106334
  constraint.corner_current_front: -3.61676
  constraint.clearance_mid: -3.78007
  constraint.swing_descent: -4.62526
  constraint.impact_friction+: -0.730151
  constraint.impact_friction-: -0.239259
  constraint.liftoff: -0.309582
