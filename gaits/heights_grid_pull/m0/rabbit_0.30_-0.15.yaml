format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.15588765382630734
  theta_minus: 0.27049467695774915
bezier:
  degree: 5
  coefficients:
    q31: [0.033831046922821351, -0.04807128407307884, 0.21653249764759336, 0.43206723680081144, 0.14868946629495941, -0.038643288244892826]
    q32: [-0.038643288244892826, -0.35854704252545727, -0.72168849848593153, -0.51749722439936929, -0.13409350794875796, 0.033831046922821351]
    q41: [0.2022866680964584, -0.10754263300542, 0.11648262896405012, 0.54606736514965382, 0.94729923804876182, 1.2]
    q42: [1.2, 1.3504861221950433, 1.7341781710362492, 1.8, 0.72312359746422383, 0.2022866680964584]
properties:
  dtheta_plus: 0.36787093709543373
  step_length: 0.30000000000000004
  step_height: -0.14999999999999999
  step_duration: 0.99998060647402909
  speed: 0.30000581817062616
  max_abs_torque: 69.523005691301194
  min_normal_force_mg: 0.82043016050491013
  max_friction_ratio: 0.15269681400774007
  swing_clearance_mid: 0.19320436515828737
  cost_of_transport: 0.68407300607272148
  torque_cost: 4244.0001470518928
  zero_dynamics_eigenvalue: 0.51883666627932601
  impact_friction_ratio: 0.06441202249396874
  liftoff_velocity: 0.2990081921477834
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.3 m, height -0.15 m, degree 5, started from rabbit_0.30_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:20Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4243.99
  max_constraint_violation: 6.07754e-06
  feasible: true
  evaluations: 2652
  seconds: 0.663204
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.15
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
  constraint.periodicity: 2.33006e-06
  constraint.eigenvalue: -0.381163
  constraint.phase_velocity: -1.27014
  constraint.torque_q31: -0.942592
  constraint.torque_q32: -0.98923
  constraint.torque_q41: -0.785383
  constraint.torque_q42: -0.998662
  constraint.normal_force: -0.620872
  constraint.friction+: -0.30352
  constraint.friction-: -0.420337
  constraint.torso: -0.287943
  constraint.contact_pull: 4.39102e-06
  constraint.reach: -0.4
  constraint.clearance: -4.15917e-07
  constraint.corner_previous_front: -8.34863e-07
  constraint.corner_current_front: -3.81788
  constraint.clearance_mid: -2.86409
  constraint.swing_descent: -10.4297
  constraint.touchdown_forward: 6.07754e-06
  constraint.impact_friction+: -0.563245
  constraint.impact_friction-: -0.434687
  constraint.liftoff: -0.330448
  constraint.speed_min: -8.09988e-06
