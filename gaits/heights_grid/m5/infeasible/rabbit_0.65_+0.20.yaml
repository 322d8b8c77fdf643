format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.59513638768346555
  theta_minus: 0.35854545627097456
bezier:
  degree: 5
  coefficients:
    q31: [-1.3887137269900331, -2.1809817367776541, -1.136649600655846, 1.2827557983490032, -0.10215434688592614, 0.085286674036254617]
    q32: [0.085286674036254617, 0.19231827276657765, 0.34776431043946299, -1.5, -1.433379576595899, -1.3887137269900331]
    q41: [1.2000012, 1.4792104769715138, 0, 0.24181817456924357, 1.7999999999854699, 0.15936408585630468]
    q42: [0.15936408585630468, -1.4275844901409549, 1.7999999999973766, 1.4279559798824872, 1.8, 1.2000012]
properties:
  dtheta_plus: 0.55283647402949798
  step_length: 0.65000000000000002
  step_height: 0.20000000000000001
  step_duration: 828114.13543945167
  speed: 7.8491595805820585e-07
  max_abs_torque: 137.80873286684226
  min_normal_force_mg: 0.65246059811843948
  max_friction_ratio: 0.92617522858714141
  swing_clearance_mid: 0.080254283005851357
  cost_of_transport: 1.500229250022842
  torque_cost: 12191032054.031672
  zero_dynamics_eigenvalue: 0.51615113056555884
  impact_friction_ratio: 0.058495304830728879
  liftoff_velocity: 0.04345488128033892
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.65 m, height 0.2 m, degree 5, started from rabbit_0.65_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:30Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 18672
  max_constraint_violation: 0.326601
  feasible: false
  evaluations: 2126
  seconds: 0.386217
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.65
  settings.step_height: 0.2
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
  constraint.periodicity: -0.326601
  constraint.eigenvalue: -0.383849
  constraint.phase_velocity: -0.707588
  constraint.torque_q31: 0.0918652
  constraint.torque_q32: -0.629919
  constraint.torque_q41: -0.358246
  constraint.torque_q42: -0.945862
  constraint.normal_force: 8.76813e-07
  constraint.friction+: -0.0139021
  constraint.friction-: 0.0765735
  constraint.torso: 0.000320844
  constraint.reach: 7.66173e-08
  constraint.clearance: 0.0753683
  constraint.corner_current_back: -1.15147
  constraint.corner_target_near: -3.6422
  constraint.clearance_mid: -0.605086
  constraint.swing_descent: -16.1457
  constraint.impact_friction+: -0.440751
  constraint.impact_friction-: -0.557542
  constraint.liftoff: -0.0803954
  constraint.speed_min: -0.415636
