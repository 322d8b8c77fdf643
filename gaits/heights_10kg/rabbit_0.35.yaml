format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20314338173146285
  theta_minus: 0.24014872386059277
bezier:
  degree: 5
  coefficients:
    q31: [-0.36938833805326765, -0.13844655622341337, -0.040048031190447135, 0.059803224180717443, 0.066713001024461413, 0.16625210446528896]
    q32: [0.16625210446528896, 0.18832187217976734, -0.16275966747076237, -0.78696457585678503, -0.76477712201090453, -0.36938833805326765]
    q41: [0.27235382330246483, 0.025907265352461017, 5.2618606528461258e-20, 1.827705379674576e-17, 3.1798497759853683e-20, 0.087657149449462859]
    q42: [0.087657149449462859, 0.22914847310729708, 1.4115342100750485, 1.8, 1.2138556318302005, 0.27235382330246483]
properties:
  dtheta_plus: 0.884068771373969
  step_length: 0.34999999999999992
  step_duration: 0.82695246684999058
  speed: 0.42324077142331085
  max_abs_torque: 17.650352061813138
  min_normal_force_mg: 0.85757132358109112
  max_friction_ratio: 0.32258611356996453
  swing_clearance_mid: 0.16892093834884347
  cost_of_transport: 0.15938702622267009
  torque_cost: 141.89548446321146
  zero_dynamics_eigenvalue: 0.6986406973626853
  impact_friction_ratio: 0.33221551146998934
  liftoff_velocity: 0.43589508370149777
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.35 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:30Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 141.894
  max_constraint_violation: 4.09737e-06
  feasible: true
  evaluations: 581
  seconds: 0.136647
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -4.09737e-06
  constraint.eigenvalue: -0.201359
  constraint.phase_velocity: -2.30806
  constraint.torque_q31: -0.990605
  constraint.torque_q32: -0.994558
  constraint.torque_q41: -0.997554
  constraint.torque_q42: -0.986154
  constraint.normal_force: -0.657566
  constraint.friction+: -0.170459
  constraint.friction-: -0.322428
  constraint.torso: -0.921258
  constraint.clearance: -3.48172e-07
  constraint.clearance_mid: -2.37842
  constraint.swing_descent: -4.37132
  constraint.impact_friction+: -0.789773
  constraint.impact_friction-: -0.159228
  constraint.liftoff: -0.371067
