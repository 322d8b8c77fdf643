format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26875674576582176
  theta_minus: 0.57961467880045336
bezier:
  degree: 5
  coefficients:
    q31: [-0.34893891574093383, -0.17694367767945687, 0.045906673220116642, 0.11125669645853663, 0.31205501259621166, 0.55843356942933953]
    q32: [0.55843356942933953, 0.47643655827983389, -0.021236816452652678, -0.8666640585278228, -0.81394092560819764, -0.34893891574093383]
    q41: [0.14402829501374836, 0.0025808538715743623, 0, 3.0850591653248764e-16, 0, 0.026026173805751923]
    q42: [0.026026173805751923, 0.29944135850337639, 1.8, 1.8, 1.3394254684691411, 0.14402829501374836]
properties:
  dtheta_plus: 1.1103169010655212
  step_length: 0.65000000000000013
  step_height: -0.10000000000000001
  step_duration: 0.86279963137002125
  speed: 0.75336147161755151
  max_abs_torque: 25.793402097916246
  min_normal_force_mg: 0.43949961566414592
  max_friction_ratio: 0.50001793423897412
  swing_clearance_mid: 0.23500453564107696
  cost_of_transport: 0.17592880607520139
  torque_cost: 169.13532115921501
  zero_dynamics_eigenvalue: 0.36713855360413605
  impact_friction_ratio: 0.36828944991534668
  liftoff_velocity: 0.62169077011603013
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.65 m, height -0.1 m, degree 5, started from rabbit_0.65_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:36Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 169.135
  max_constraint_violation: 7.89798e-06
  feasible: true
  evaluations: 648
  seconds: 0.102995
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.1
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
  constraint.periodicity: 2.92802e-07
  constraint.eigenvalue: -0.532861
  constraint.phase_velocity: -9.32341
  constraint.torque_q31: -0.983947
  constraint.torque_q32: -0.992272
  constraint.torque_q41: -0.998619
  constraint.torque_q42: -0.970431
  constraint.normal_force: -0.2395
  constraint.friction+: 7.89798e-06
  constraint.friction-: -0.389612
  constraint.torso: -0.861418
  constraint.clearance: 1.15466e-06
  constraint.corner_previous_front: -0.45333
  constraint.corner_current_front: -3.44215
  constraint.clearance_mid: -3.70009
  constraint.swing_descent: -2.56548
  constraint.impact_friction+: -0.814788
  constraint.impact_friction-: -0.123595
  constraint.liftoff: -0.260162
  constraint.speed_min: -1.5112
