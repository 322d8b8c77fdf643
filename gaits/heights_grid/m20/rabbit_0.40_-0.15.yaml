format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.10653397269996417
  theta_minus: 0.45482082091411608
bezier:
  degree: 5
  coefficients:
    q31: [-0.066797678430959379, 0.14948948813707896, -0.10869900240244533, 0.20304663617640958, 0.11438580877279976, 0.090175604030290651]
    q32: [0.090175604030290651, -0.034400500701486855, -0.91756655460288072, -0.56488669951273029, -0.35792292128750064, -0.066797678430959379]
    q41: [0.10929597261812501, -0.12501394334542901, 1.6411750170766909e-17, 0.18821594453149865, 0.61661581769860019, 0.91805899492378551]
    q42: [0.91805899492378551, 1.3123091996472636, 1.8, 1.8, 1.0275288934963085, 0.10929597261812501]
properties:
  dtheta_plus: 0.76228283900641269
  step_length: 0.39999999999999991
  step_height: -0.14999999999999999
  step_duration: 0.64187472168916582
  speed: 0.62317456426287476
  max_abs_torque: 21.669945321973046
  min_normal_force_mg: 0.19853451881417603
  max_friction_ratio: 0.25586683169265412
  swing_clearance_mid: 0.22493211135324653
  cost_of_transport: 0.29748818789452325
  torque_cost: 223.49718622453614
  zero_dynamics_eigenvalue: 0.27945499511510946
  impact_friction_ratio: 0.15930239547578884
  liftoff_velocity: 0.70879702447183934
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.4 m, height -0.15 m, degree 5, started from rabbit_0.40_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:05Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 223.497
  max_constraint_violation: 2.40702e-06
  feasible: true
  evaluations: 765
  seconds: 0.143613
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: 2.3867e-07
  constraint.eigenvalue: -0.620545
  constraint.phase_velocity: -5.96232
  constraint.torque_q31: -0.996295
  constraint.torque_q32: -0.985868
  constraint.torque_q41: -0.989265
  constraint.torque_q42: -0.979129
  constraint.normal_force: 2.40702e-06
  constraint.friction+: -0.0874779
  constraint.friction-: -0.103135
  constraint.torso: -0.842693
  constraint.reach: -0.4
  constraint.clearance: 1.11225e-09
  constraint.corner_previous_front: -0.0810971
  constraint.corner_current_front: -3.70038
  constraint.clearance_mid: -3.49864
  constraint.swing_descent: -6.82354
  constraint.impact_friction+: -0.651093
  constraint.impact_friction-: -0.336455
  constraint.liftoff: -0.341496
  constraint.speed_min: -1.07725
