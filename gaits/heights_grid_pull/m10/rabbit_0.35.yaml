format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22014206610023454
  theta_minus: 0.22245379632601725
bezier:
  degree: 5
  coefficients:
    q31: [-0.35679642735453404, -0.23006252857781007, -0.081123547970299609, 0.17512228273153022, 0.05791486958434966, 0.092095277245164198]
    q32: [0.092095277245164198, 0.04788024670240329, -0.31249660692725478, -0.60780715328896773, -0.61783922271567548, -0.35679642735453404]
    q41: [0.17114095978115848, 0.066181348895829037, 1.8044454048432687e-16, 0, 0, 0.15854927543426556]
    q42: [0.15854927543426556, 0.37495974409272914, 1.8, 0.636342813385679, 0.46355274580170858, 0.17114095978115848]
properties:
  dtheta_plus: 0.73661363128749424
  step_length: 0.34999999999999998
  step_duration: 1.1666242359969621
  speed: 0.30001091114046718
  max_abs_torque: 22.15433687823646
  min_normal_force_mg: 0.81890151238339615
  max_friction_ratio: 0.37178912047337298
  swing_clearance_mid: 0.081495869309357594
  cost_of_transport: 0.11454372225036509
  torque_cost: 440.92626527088726
  zero_dynamics_eigenvalue: 0.71950323769029279
  impact_friction_ratio: 0.13828617087752607
  liftoff_velocity: 0.32756541612021439
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.35 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:40:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 440.928
  max_constraint_violation: 3.60339e-06
  feasible: true
  evaluations: 459
  seconds: 0.0956743
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: 2.85896e-06
  constraint.eigenvalue: -0.180497
  constraint.phase_velocity: -0.0489951
  constraint.torque_q31: -0.978186
  constraint.torque_q32: -0.989831
  constraint.torque_q41: -0.99247
  constraint.torque_q42: -0.991762
  constraint.normal_force: -0.618904
  constraint.friction+: -0.104994
  constraint.friction-: -0.390013
  constraint.torso: -0.91043
  constraint.contact_pull: 3.60339e-06
  constraint.reach: -0.4
  constraint.clearance: 3.17189e-07
  constraint.clearance_mid: -0.629917
  constraint.swing_descent: -4.18261
  constraint.touchdown_forward: 2.56743e-06
  constraint.impact_friction+: -0.632269
  constraint.impact_friction-: -0.358304
  constraint.liftoff: -0.338998
  constraint.speed_min: -1.36404e-06
