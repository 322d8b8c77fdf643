format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.14868886781864943
  theta_minus: 0.59401819572185566
bezier:
  degree: 5
  coefficients:
    q31: [-0.11205160583985616, 0.10653079098807169, 0.15437854159266731, 0.35742425298110903, 0.37361127591150672, 0.43167442728987959]
    q32: [0.43167442728987959, 0.332339472493342, -0.22302738848639489, -0.55478182620459682, -0.41493650093395107, -0.11205160583985616]
    q41: [0.13809511665671301, -0.028095851946936701, 2.2941940315941928e-17, 2.3350392837997753e-16, 0.30786273520348528, 0.53605717747825166]
    q42: [0.53605717747825166, 0.91245527871508725, 1.8, 1.7999999999999998, 1.1492050397381011, 0.13809511665671301]
properties:
  dtheta_plus: 1.173143337800675
  step_length: 0.55000000000000004
  step_height: -0.14999999999999999
  step_duration: 0.59004135993924622
  speed: 0.93213804546961077
  max_abs_torque: 27.614888809203336
  min_normal_force_mg: 0.1962683495793891
  max_friction_ratio: 0.4164826108718917
  swing_clearance_mid: 0.24081925321582637
  cost_of_transport: 0.17179222653386303
  torque_cost: 106.07674846674951
  zero_dynamics_eigenvalue: 0.32181259478202368
  impact_friction_ratio: 0.26770575235640826
  liftoff_velocity: 0.78302856519464081
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.55 m, height -0.15 m, degree 5, started from rabbit_0.55_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:24Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 106.076
  max_constraint_violation: 9.075e-06
  feasible: true
  evaluations: 545
  seconds: 0.0884608
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -9.075e-06
  constraint.eigenvalue: -0.578187
  constraint.phase_velocity: -19.8853
  constraint.torque_q31: -0.997522
  constraint.torque_q32: -0.996815
  constraint.torque_q41: -0.99685
  constraint.torque_q42: -0.966107
  constraint.normal_force: 5.49273e-06
  constraint.friction+: -0.0211044
  constraint.friction-: -0.145495
  constraint.torso: -0.823859
  constraint.reach: -0.4
  constraint.clearance: -4.62647e-07
  constraint.corner_previous_front: -0.121371
  constraint.corner_current_front: -3.54804
  constraint.clearance_mid: -3.81639
  constraint.swing_descent: -4.72294
  constraint.impact_friction+: -0.741592
  constraint.impact_friction-: -0.224393
  constraint.liftoff: -0.312024
  constraint.speed_min: -2.10715
