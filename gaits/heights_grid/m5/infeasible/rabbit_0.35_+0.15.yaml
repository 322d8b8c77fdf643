format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.42186350442589726
  theta_minus: 0.10546547648187277
bezier:
  degree: 5
  coefficients:
    q31: [-1.3351796282048518, -2.5770820959737115, -0.5145387501975609, -1.1943371420356839, -0.10099377901989412, -0.53880995774445362]
    q32: [-0.53880995774445362, -1.9572575347988757, -0.99469842425324451, -1.4999999999999791, -1.5, -1.3351796282048518]
    q41: [1.2000012, 2.4473376222528573, 0, 1.8, 1.071073785219312e-12, 0.66191982089474366]
    q42: [0.66191982089474366, 2.5753284883691876, 1.7999999999984169, 0, 1.7999999999951857, 1.2000012]
properties:
  dtheta_plus: 0.078721304076881243
  step_length: 0.34999999999999981
  step_height: 0.14999999999999999
  step_duration: 506235.98729358253
  speed: 6.913771616102503e-07
  max_abs_torque: 81.515093214802036
  min_normal_force_mg: 0.64565826703705553
  max_friction_ratio: 0.26113402697260057
  swing_clearance_mid: 0.10105652241395163
  cost_of_transport: 1.1629609293529524
  torque_cost: 4799035845.9614897
  zero_dynamics_eigenvalue: 0.24414623630254831
  impact_friction_ratio: 0.018844919547349639
  liftoff_velocity: 0.029617611288506734
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.35 m, height 0.15 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:16Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 19859.5
  max_constraint_violation: 0.706157
  feasible: false
  evaluations: 791
  seconds: 0.157429
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.35
  settings.step_height: 0.15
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
  constraint.periodicity: -0.706157
  constraint.eigenvalue: -0.655854
  constraint.phase_velocity: -0.656995
  constraint.torque_q31: -0.30545
  constraint.torque_q32: -0.875721
  constraint.torque_q41: -0.56447
  constraint.torque_q42: -0.987562
  constraint.normal_force: 0.00433106
  constraint.friction+: -0.0242567
  constraint.friction-: 0.00638328
  constraint.torso: 4.05118e-05
  constraint.reach: 1.93156e-06
  constraint.clearance: 0.00620019
  constraint.corner_current_back: -1.17982
  constraint.corner_target_near: -0.275101
  constraint.clearance_mid: -1.02113
  constraint.swing_descent: -21.609
  constraint.impact_friction+: -0.518753
  constraint.impact_friction-: -0.48107
  constraint.liftoff: -0.124986
  constraint.speed_min: 0.0876654
