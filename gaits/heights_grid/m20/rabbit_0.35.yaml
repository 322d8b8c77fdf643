format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.2047502892525693
  theta_minus: 0.23826832923525171
bezier:
  degree: 5
  coefficients:
    q31: [-0.36122159016668753, -0.11602033740614009, -0.0034188056444513929, 0.027893673871128091, 0.049933958726829319, 0.17233577035707043]
    q32: [0.17233577035707043, 0.20537851126794937, -0.12995565398954068, -0.8379131880887517, -0.80580107801599654, -0.36122159016668753]
    q41: [0.25680092584807884, -0.0033353285430540169, 3.4759706508810485e-17, 4.6888730681636294e-20, 7.798932936004254e-17, 0.07572344177620495]
    q42: [0.07572344177620495, 0.21124704623156659, 1.5077047633100309, 1.8, 1.2666914833223244, 0.25680092584807884]
properties:
  dtheta_plus: 0.87149688886911825
  step_length: 0.34999999999999998
  step_duration: 0.87857432529020707
  speed: 0.39837267027395706
  max_abs_torque: 23.21502912787507
  min_normal_force_mg: 1.0478672364779651
  max_friction_ratio: 0.30808747216451571
  swing_clearance_mid: 0.17790799589120937
  cost_of_transport: 0.19160639149167796
  torque_cost: 186.6749502097779
  zero_dynamics_eigenvalue: 0.70909701459331931
  impact_friction_ratio: 0.30269132640899332
  liftoff_velocity: 0.42636070255358099
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.35 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:10Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 186.674
  max_constraint_violation: 3.0473e-06
  feasible: true
  evaluations: 564
  seconds: 0.0858221
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: -3.0473e-06
  constraint.eigenvalue: -0.190903
  constraint.phase_velocity: -1.67011
  constraint.torque_q31: -0.989741
  constraint.torque_q32: -0.993106
  constraint.torque_q41: -0.99763
  constraint.torque_q42: -0.976047
  constraint.normal_force: -0.847862
  constraint.friction+: -0.223231
  constraint.friction-: -0.389122
  constraint.torso: -0.906993
  constraint.reach: -0.4
  constraint.clearance: -3.6194e-07
  constraint.clearance_mid: -2.55816
  constraint.swing_descent: -4.32472
  constraint.impact_friction+: -0.768267
  constraint.impact_friction-: -0.188847
  constraint.liftoff: -0.354776
  constraint.speed_min: -0.327928
