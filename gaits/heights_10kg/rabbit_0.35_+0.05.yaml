format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27648949493210656
  theta_minus: 0.17906269570481881
bezier:
  degree: 5
  coefficients:
    q31: [-0.86809502412045592, -0.83730044687946215, -0.41041871684289, 0.23820541571760859, -0.19764627307831587, -0.20113884242323427]
    q32: [-0.20113884242323427, -0.40266145767640849, -0.52038070458381869, -1.2887525049002, -1.4999970000014999, -0.86809502412045592]
    q41: [0.61422016775895216, 0.49728417337709335, 2.1694800768140218e-16, 3.7446759086037958e-15, 7.540604933813002e-17, 0.19141218563835971]
    q42: [0.19141218563835971, 0.49938836120329716, 1.8, 1.7999999999999987, 1.8, 0.61422016775895216]
properties:
  dtheta_plus: 0.62275646044154875
  step_length: 0.34999999999999998
  step_height: 0.050000000000000003
  step_duration: 1.096659664300635
  speed: 0.31915097399264974
  max_abs_torque: 46.676461037957715
  min_normal_force_mg: 0.64543145447139505
  max_friction_ratio: 0.4570401364504374
  swing_clearance_mid: 0.21524384236376465
  cost_of_transport: 0.42314107528688932
  torque_cost: 1861.1619680736869
  zero_dynamics_eigenvalue: 0.55930863063936953
  impact_friction_ratio: 0.094196979765467148
  liftoff_velocity: 0.37086768644077284
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.35 m, height 0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:39Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1861.16
  max_constraint_violation: 9.52803e-07
  feasible: true
  evaluations: 1345
  seconds: 0.453978
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.05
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
  constraint.periodicity: 9.52803e-07
  constraint.eigenvalue: -0.340691
  constraint.phase_velocity: -0.96351
  constraint.torque_q31: -0.90366
  constraint.torque_q32: -0.935514
  constraint.torque_q41: -0.912808
  constraint.torque_q42: -0.953455
  constraint.normal_force: -0.445432
  constraint.friction+: -0.0277281
  constraint.friction-: -0.440457
  constraint.torso: -0.461156
  constraint.clearance: 7.55627e-07
  constraint.corner_current_back: -4.01545
  constraint.corner_target_near: -0.825794
  constraint.clearance_mid: -3.30488
  constraint.swing_descent: -17.2147
  constraint.impact_friction+: -0.591578
  constraint.impact_friction-: -0.404015
  constraint.liftoff: -0.392797
