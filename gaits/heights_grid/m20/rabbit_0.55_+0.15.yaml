format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.42806018021374082
  theta_minus: 0.35204296171427713
bezier:
  degree: 5
  coefficients:
    q31: [-1.3282293429688354, -2.0520616421044076, -0.54788556197164129, 0.080481384080893392, -0.1256290202078581, 0.039318407197950211]
    q32: [0.039318407197950211, 0.15363491473890856, 1.4556928434040037, -1.5, -1.5, -1.3282293429688354]
    q41: [1.1990898100610801, 1.5246952014286863, 4.1493814745383224e-17, 1.7607745036652051e-16, 1.2114141717941107, 0.024200593583544507]
    q42: [0.024200593583544507, -1.3234674940235147, 1.7732067815537136, 1.5954974565788336, 1.6575194599247307, 1.1990898100610801]
properties:
  dtheta_plus: 0.62980941132142709
  step_length: 0.54999999999999993
  step_height: 0.14999999999999999
  step_duration: 1.3175845732444451
  speed: 0.41743050971344448
  max_abs_torque: 150.17268294515492
  min_normal_force_mg: 0.39319974939895569
  max_friction_ratio: 0.50000012802699967
  swing_clearance_mid: 0.2087795878749765
  cost_of_transport: 1.0179982101059821
  torque_cost: 15257.143114941598
  zero_dynamics_eigenvalue: 0.47789745765500635
  impact_friction_ratio: 0.27369762528349684
  liftoff_velocity: 0.053467559524500025
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 (step 0.55 m, height 0.15 m, degree 5, started from rabbit_0.55_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 15257.1
  max_constraint_violation: 5.50356e-06
  feasible: true
  evaluations: 3417
  seconds: 0.590572
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.15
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
  constraint.periodicity: -3.2809e-06
  constraint.eigenvalue: -0.422103
  constraint.phase_velocity: -2.28987
  constraint.torque_q31: -0.651329
  constraint.torque_q32: -0.848293
  constraint.torque_q41: 5.50356e-06
  constraint.torque_q42: -0.968278
  constraint.normal_force: -0.193197
  constraint.friction+: -0.3932
  constraint.friction-: 3.37327e-06
  constraint.torso: -2.04997e-09
  constraint.clearance: 2.3441e-09
  constraint.corner_current_back: -3.02006
  constraint.corner_target_near: -1.71456
  constraint.clearance_mid: -3.17559
  constraint.swing_descent: -16.711
  constraint.impact_friction+: -0.218274
  constraint.impact_friction-: -0.746251
  constraint.liftoff: -0.0737178
  constraint.speed_min: -0.391485
