format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.38337423979150947
  theta_minus: 0.29406996042449329
bezier:
  degree: 5
  coefficients:
    q31: [-1.1661714344643963, -1.7564272125196458, -0.80490377863230711, 0.43357269123601072, 0.1934021226135007, -0.066262261929725175]
    q32: [-0.066262261929725175, -0.5863852293894769, 1.3149855261956362, -1.5, -1.5, -1.1661714344643963]
    q41: [0.91791442466005946, 1.1948450567039786, 1.7594991896839954e-18, 2.0097974255976411e-18, 4.8695924137649726e-18, 0.072984480022722981]
    q42: [0.072984480022722981, 0.21014690159910462, 1.8, 0.60719499160706147, 1.8, 0.91791442466005946]
properties:
  dtheta_plus: 0.5590923593747309
  step_length: 0.50000000000000011
  step_height: 0.10000000000000001
  step_duration: 1.4596813430871913
  speed: 0.34254051568715127
  max_abs_torque: 116.6588409316969
  min_normal_force_mg: 1.2598640413499045
  max_friction_ratio: 0.37595755579482937
  swing_clearance_mid: 0.15848286824963942
  cost_of_transport: 0.64527459507582896
  torque_cost: 8459.1897579019151
  zero_dynamics_eigenvalue: 0.51059690558869131
  impact_friction_ratio: 0.029840831110400645
  liftoff_velocity: 0.0998880558724419
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.5 m, height 0.1 m, degree 5, started from rabbit_0.50_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:24Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8459.18
  max_constraint_violation: 3.47758e-06
  feasible: true
  evaluations: 4469
  seconds: 0.73542
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.1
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
  constraint.periodicity: -3.47758e-06
  constraint.eigenvalue: -0.389403
  constraint.phase_velocity: -0.861798
  constraint.torque_q31: -0.738036
  constraint.torque_q32: -0.767464
  constraint.torque_q41: -0.395139
  constraint.torque_q42: -0.967734
  constraint.normal_force: -1.05986
  constraint.friction+: -0.269042
  constraint.friction-: -0.255425
  constraint.torso: 1.51088e-10
  constraint.reach: -0.0214663
  constraint.clearance: 3.49451e-10
  constraint.corner_current_back: -2.25778
  constraint.corner_target_near: -2.44197
  constraint.clearance_mid: -2.16966
  constraint.swing_descent: -17.0705
  constraint.impact_friction+: -0.46995
  constraint.impact_friction-: -0.529605
  constraint.liftoff: -0.131529
  constraint.speed_min: -0.141884
