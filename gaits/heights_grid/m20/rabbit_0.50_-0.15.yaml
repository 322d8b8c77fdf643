format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.13812585342457601
  theta_minus: 0.54650695383665471
bezier:
  degree: 5
  coefficients:
    q31: [-0.10069605958899633, 0.11630401800958187, -0.049320819892722849, 0.29256617056799417, 0.24792561568111224, 0.28580873478928226]
    q32: [0.28580873478928226, 0.16506378912068981, -0.68608683143214588, -0.59552497605382815, -0.43535512188503594, -0.10069605958899633]
    q41: [0.1112459845041967, -0.083154103186657669, 3.0802353126902632e-18, 0.03205832178597072, 0.44516792227282181, 0.70750201027010107]
    q42: [0.70750201027010107, 1.1091622563834722, 1.8, 1.8, 1.1427138259355438, 0.1112459845041967]
properties:
  dtheta_plus: 0.97858304997776291
  step_length: 0.5
  step_height: -0.14999999999999999
  step_duration: 0.63021434161472689
  speed: 0.79338086581607548
  max_abs_torque: 29.811660862750632
  min_normal_force_mg: 0.19328389834869208
  max_friction_ratio: 0.32301546866551023
  swing_clearance_mid: 0.23011003059246102
  cost_of_transport: 0.2379045647146795
  torque_cost: 173.4536378065477
  zero_dynamics_eigenvalue: 0.30247997197783127
  impact_friction_ratio: 0.20733925865916733
  liftoff_velocity: 0.74902376661877623
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.5 m, height -0.15 m, degree 5, started from rabbit_0.50_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:09Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 173.453
  max_constraint_violation: 6.92248e-06
  feasible: true
  evaluations: 665
  seconds: 0.105824
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.15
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
  constraint.periodicity: -6.92248e-06
  constraint.eigenvalue: -0.59752
  constraint.phase_velocity: -11.5468
  constraint.torque_q31: -0.996946
  constraint.torque_q32: -0.98671
  constraint.torque_q41: -0.972635
  constraint.torque_q42: -0.960501
  constraint.normal_force: 5.22372e-06
  constraint.friction+: -0.0687761
  constraint.friction-: -0.124751
  constraint.torso: -0.844912
  constraint.reach: -0.4
  constraint.clearance: -4.71164e-08
  constraint.corner_previous_front: -0.0634942
  constraint.corner_current_front: -3.73938
  constraint.clearance_mid: -3.6022
  constraint.swing_descent: -5.11511
  constraint.impact_friction+: -0.692608
  constraint.impact_friction-: -0.286566
  constraint.liftoff: -0.312913
  constraint.speed_min: -1.64462
