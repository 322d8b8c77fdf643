format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33932654135928658
  theta_minus: 0.50180747724864849
bezier:
  degree: 5
  coefficients:
    q31: [-0.64517244546462493, -0.72877001760253379, -0.014687658807085136, 0.011940042920320118, 0.06366132303282887, 0.27648093625880055]
    q32: [0.27648093625880055, 0.055130091608849657, 0.74038988896910618, -0.89673390299844524, -1.027282824867461, -0.64517244546462493]
    q41: [0.17966968220732082, 0.24114931831862285, 1.0856077177823545e-16, 0, 0, 0.018630955976340048]
    q42: [0.018630955976340048, 0.2768427402727639, 0.13619526206071264, 1.7999999999999996, 1.2046936551754448, 0.17966968220732082]
properties:
  dtheta_plus: 0.93641135907728734
  step_length: 0.65000000000000002
  step_height: -0.050000000000000003
  step_duration: 1.0945670266347147
  speed: 0.59384211673034604
  max_abs_torque: 33.960149344000342
  min_normal_force_mg: 0.50716514045709993
  max_friction_ratio: 0.50000000110928422
  swing_clearance_mid: 0.12050434091004708
  cost_of_transport: 0.14282146777589108
  torque_cost: 457.35348230059401
  zero_dynamics_eigenvalue: 0.4186203496240179
  impact_friction_ratio: 0.45329415545566587
  liftoff_velocity: 0.51741911966367637
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.65 m, height -0.05 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:28:01Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 457.352
  max_constraint_violation: 2.48785e-06
  feasible: true
  evaluations: 682
  seconds: 0.112783
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -2.48785e-06
  constraint.eigenvalue: -0.48138
  constraint.phase_velocity: -4.14589
  constraint.torque_q31: -0.948793
  constraint.torque_q32: -0.981489
  constraint.torque_q41: -0.998123
  constraint.torque_q42: -0.994862
  constraint.normal_force: -0.307164
  constraint.friction+: -7.40521e-08
  constraint.friction-: -0.362664
  constraint.torso: -0.542109
  constraint.clearance: -2.90952e-10
  constraint.corner_previous_front: -0.587407
  constraint.corner_current_front: -1.60697
  constraint.clearance_mid: -1.41009
  constraint.swing_descent: -2.00778
  constraint.impact_friction+: -0.868256
  constraint.impact_friction-: -0.0425395
  constraint.liftoff: -0.253257
