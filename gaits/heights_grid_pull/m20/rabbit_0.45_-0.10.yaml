format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.2215053469940903
  theta_minus: 0.38313854285294258
bezier:
  degree: 5
  coefficients:
    q31: [-0.14002070451856041, -0.076045326385106513, -0.15750243189193266, 0.29758861924085916, 0.028016180047281524, 0.063455021708299891]
    q32: [0.063455021708299891, 0.0013877562504189325, -0.8013208985796445, -0.85313589290955005, -0.27584992805598801, -0.14002070451856041]
    q41: [0.018195587247888383, -0.028440169498005298, 6.0220495599314127e-17, 0.16044545094093701, 0.6363361666851779, 0.82053191448823359]
    q42: [0.82053191448823359, 0.98196531442183654, 1.5644609550386879, 1.4534908322589875, 0, 0.018195587247888383]
properties:
  dtheta_plus: 0.71512732824913683
  step_length: 0.44999999999999996
  step_height: -0.10000000000000001
  step_duration: 1.3565402264295876
  speed: 0.33172624831362313
  max_abs_torque: 67.492700798830825
  min_normal_force_mg: 1.1695607769229412
  max_friction_ratio: 0.46823743146804164
  swing_clearance_mid: 0.11777832300051988
  cost_of_transport: 0.34596800480187639
  torque_cost: 2656.4377312274719
  zero_dynamics_eigenvalue: 0.47792657985527959
  impact_friction_ratio: 0.18175616546920451
  liftoff_velocity: 0.42835787578127171
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.45 m, height -0.1 m, degree 5, started from rabbit_0.45_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:07Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2656.44
  max_constraint_violation: 1.32783e-06
  feasible: true
  evaluations: 4183
  seconds: 0.671994
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: 2.35313e-07
  constraint.eigenvalue: -0.422073
  constraint.phase_velocity: -1.50643e-05
  constraint.torque_q31: -0.919749
  constraint.torque_q32: -0.975348
  constraint.torque_q41: -0.797847
  constraint.torque_q42: -0.981644
  constraint.normal_force: -0.969614
  constraint.friction+: -0.0401091
  constraint.friction-: -0.542307
  constraint.torso: -0.827486
  constraint.contact_pull: 4.14806e-07
  constraint.reach: -0.270123
  constraint.clearance: 1.32783e-06
  constraint.corner_previous_front: -8.79169e-08
  constraint.corner_current_front: -2.20563
  constraint.clearance_mid: -1.35557
  constraint.swing_descent: -6.0013
  constraint.touchdown_forward: -3.03195
  constraint.impact_friction+: -0.670767
  constraint.impact_friction-: -0.313114
  constraint.liftoff: -0.29152
  constraint.speed_min: -0.105752
