format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.11784718017285639
  theta_minus: 0.60052211558866408
bezier:
  degree: 5
  coefficients:
    q31: [-0.070528922268953853, 0.16115577405176751, -0.043213113875627991, 0.31304015265812474, 0.23123192862463748, 0.25446697049837819]
    q32: [0.25446697049837819, 0.14277507536696704, -0.77057504339060257, -0.44112259482817345, -0.39320166179369997, -0.070528922268953853]
    q41: [0.12274231788989087, -0.13969920655525919, 6.0808062511687379e-18, 0.23849117352098617, 0.6505993134971203, 0.90948912387826764]
    q42: [0.90948912387826764, 1.2525779247204363, 1.8, 1.8, 1.2134246290146271, 0.12274231788989087]
properties:
  dtheta_plus: 0.87791145088390765
  step_length: 0.49999999999999989
  step_height: -0.20000000000000001
  step_duration: 0.65742988536425984
  speed: 0.76053737612333616
  max_abs_torque: 37.688333260694279
  min_normal_force_mg: 0.19891515324162398
  max_friction_ratio: 0.30726471611106154
  swing_clearance_mid: 0.23577014547422165
  cost_of_transport: 0.29893587265489374
  torque_cost: 252.22509283641719
  zero_dynamics_eigenvalue: 0.24100328322683806
  impact_friction_ratio: 0.18559512715094953
  liftoff_velocity: 0.68113055793679389
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.5 m, height -0.2 m, degree 5, started from rabbit_0.50_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:31Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 252.224
  max_constraint_violation: 9.16405e-06
  feasible: true
  evaluations: 648
  seconds: 0.106527
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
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
  constraint.periodicity: -7.57339e-06
  constraint.eigenvalue: -0.658997
  constraint.phase_velocity: -10.0088
  constraint.torque_q31: -0.993814
  constraint.torque_q32: -0.988353
  constraint.torque_q41: -0.989713
  constraint.torque_q42: -0.93687
  constraint.normal_force: 9.16405e-06
  constraint.friction+: -0.0845624
  constraint.friction-: -0.0773125
  constraint.torso: -0.818851
  constraint.reach: -0.4
  constraint.clearance: -8.04404e-08
  constraint.corner_previous_front: -0.018331
  constraint.corner_current_front: -3.95634
  constraint.clearance_mid: -3.7154
  constraint.swing_descent: -6.00876
  constraint.impact_friction+: -0.674084
  constraint.impact_friction-: -0.309126
  constraint.liftoff: -0.259174
  constraint.speed_min: -1.53514
