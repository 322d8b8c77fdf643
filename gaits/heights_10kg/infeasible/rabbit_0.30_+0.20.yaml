format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.81530173955157459
  theta_minus: -0.36070346753491378
bezier:
  degree: 5
  coefficients:
    q31: [-0.41530373955157451, -0.076896949948228155, 1.5, -1.5, 1.5, 0.039296532465086242]
    q32: [0.039296532465086242, -1.5517448117794639, -1.5, -1.5, -1.1601104936879667, -0.41530373955157451]
    q41: [3.9999999999999998e-06, -5.7382698428401895, 0, 0, 1.8, 0]
    q42: [0, -1.8960210829647686, 1.8, 1.8, 1.7818784078998526, 3.9999999999999998e-06]
properties:
  dtheta_plus: 0.22747490169412016
  step_length: 0.29999999999999993
  step_height: 0.20000000000000001
  step_duration: 259879.15669120685
  speed: 1.1543826900918622e-06
  max_abs_torque: 33898682.995975547
  min_normal_force_mg: -85.050148024917988
  max_friction_ratio: 261.2094521544073
  swing_clearance_mid: 0.45912704165463175
  cost_of_transport: 51233.012633723418
  torque_cost: 7724100664779.7949
  zero_dynamics_eigenvalue: 274396.90185351216
  impact_friction_ratio: 0.49473938623534031
  liftoff_velocity: 0.074128922885255411
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.3 m, height 0.2 m, degree 5, started from rabbit_0.30_+0.10.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5.79965e+17
  max_constraint_violation: 6.59704e+10
  feasible: false
  evaluations: 998
  seconds: 0.262634
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: 0.2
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
  constraint.periodicity: -80568.3
  constraint.eigenvalue: 274396
  constraint.phase_velocity: 2.0272e+08
  constraint.torque_q31: 6.59704e+10
  constraint.torque_q32: 7.65177e+08
  constraint.torque_q41: 6.1616e+10
  constraint.torque_q42: 2.31734e+09
  constraint.normal_force: 281571
  constraint.friction+: 497153
  constraint.friction-: 17653.7
  constraint.torso: 1.02231
  constraint.clearance: 5.21864
  constraint.corner_current_back: 6.77452
  constraint.corner_target_near: 11.5779
  constraint.clearance_mid: -8.18254
  constraint.swing_descent: -143.845
  constraint.impact_friction+: -0.00471512
  constraint.impact_friction-: -0.89159
  constraint.liftoff: -0.307253
