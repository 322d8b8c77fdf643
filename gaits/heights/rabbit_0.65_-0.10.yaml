format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26737224367588047
  theta_minus: 0.58175876058450415
bezier:
  degree: 5
  coefficients:
    q31: [-0.44540618286706363, -0.32238069226101285, 0.0017554511650230916, 0.17943323566535105, 0.29245099232368393, 0.47939298622849813]
    q32: [0.47939298622849813, 0.3889540016969415, -0.010303909346279512, -0.73470579743682063, -0.79102428002492631, -0.44540618286706363]
    q41: [0.18409685054362415, 0.1022248627233338, 2.3998550390170624e-16, 0, 1.3037772528528158e-14, 0.032760520873269916]
    q42: [0.032760520873269916, 0.28135022491326783, 1.7999999999999412, 1.8, 1.2664927817581066, 0.18409685054362415]
properties:
  dtheta_plus: 1.1936280228271097
  step_length: 0.65000000000000013
  step_height: -0.10000000000000001
  step_duration: 0.78538765663338861
  speed: 0.82761677562678304
  max_abs_torque: 20.775472274579361
  min_normal_force_mg: 0.35053004697114559
  max_friction_ratio: 0.60002238930318219
  swing_clearance_mid: 0.24282491983713167
  cost_of_transport: 0.1385207387556863
  torque_cost: 129.78641740959429
  zero_dynamics_eigenvalue: 0.37674248599761434
  impact_friction_ratio: 0.42914598004780108
  liftoff_velocity: 0.65682035325908839
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.65 m, height -0.1 m, degree 5, started from rabbit_0.65_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:16:00Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 129.787
  max_constraint_violation: 7.87295e-06
  feasible: true
  evaluations: 579
  seconds: 0.0922678
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: 9.89251e-07
  constraint.eigenvalue: -0.523258
  constraint.phase_velocity: -13.2318
  constraint.torque_q31: -0.989207
  constraint.torque_q32: -0.995263
  constraint.torque_q41: -0.998833
  constraint.torque_q42: -0.980817
  constraint.normal_force: -0.15053
  constraint.friction+: 7.87295e-06
  constraint.friction-: -0.371171
  constraint.clearance: 1.1669e-06
  constraint.corner_previous_front: -0.535095
  constraint.corner_current_front: -3.30783
  constraint.clearance_mid: -3.8565
  constraint.swing_descent: -2.82714
  constraint.impact_friction+: -0.945738
  constraint.impact_friction-: -0.157007
  constraint.liftoff: -0.281441
