format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.23269757262611812
  theta_minus: 0.30998512575298315
bezier:
  degree: 5
  coefficients:
    q31: [-0.26205357968473769, -0.18158805768686839, -0.29296118865279758, 0.71469312450649358, -0.11195453814887818, -0.10997669892509]
    q32: [-0.10997669892509, -0.14974175839247622, -0.57733049523131375, -0.29440813317278097, -0.49993102735251027, -0.26205357968473769]
    q41: [0.18194354931948475, 0.013565669433750621, 0, 0.15094509915332854, 0.82290534629018464, 0.96315518455839189]
    q42: [0.96315518455839189, 1.0034482788592149, 1.1638218795918169, 1.4292922579207161, 0.5539023186059302, 0.18194354931948475]
properties:
  dtheta_plus: 0.71269916332397698
  step_length: 0.40000000000000008
  step_height: -0.10000000000000001
  step_duration: 1.2829968356633705
  speed: 0.31177005966127813
  max_abs_torque: 51.751721013628355
  min_normal_force_mg: 0.79338088232124893
  max_friction_ratio: 0.50000002896228812
  swing_clearance_mid: 0.11072906052104992
  cost_of_transport: 0.33124499075480768
  torque_cost: 1994.4699912711587
  zero_dynamics_eigenvalue: 0.53015443162974574
  impact_friction_ratio: 0.14283748025158677
  liftoff_velocity: 0.34828331493188636
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.4 m, height -0.1 m, degree 5, started from rabbit_0.40_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:27Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1994.47
  max_constraint_violation: 1.59303e-06
  feasible: true
  evaluations: 1547
  seconds: 0.380517
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: -1.25429e-06
  constraint.eigenvalue: -0.369846
  constraint.phase_velocity: -0.181114
  constraint.torque_q31: -0.900718
  constraint.torque_q32: -0.96942
  constraint.torque_q41: -0.881267
  constraint.torque_q42: -0.995352
  constraint.normal_force: -0.593389
  constraint.friction+: 3.08156e-07
  constraint.friction-: -0.334735
  constraint.torso: -0.627698
  constraint.contact_pull: 1.59303e-06
  constraint.reach: -0.4
  constraint.clearance: 7.76232e-09
  constraint.corner_previous_front: 6.18417e-08
  constraint.corner_current_front: -1.79435
  constraint.clearance_mid: -1.21458
  constraint.swing_descent: -6.14972
  constraint.touchdown_forward: -2.14902e-08
  constraint.impact_friction+: -0.636378
  constraint.impact_friction-: -0.353574
  constraint.liftoff: -0.263416
  constraint.speed_min: -0.0392497
