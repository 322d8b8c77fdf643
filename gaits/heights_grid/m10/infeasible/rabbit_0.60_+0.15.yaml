format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.52969404297694422
  theta_minus: 0.30632904320965687
bezier:
  degree: 5
  coefficients:
    q31: [-1.3743351936374026, -2.3653347156169326, 0.49695449187065815, -0.6969747925196681, -0.28828995363937382, -0.067465506008582976]
    q32: [-0.067465506008582976, 0.047060691681173078, 0.43111817438402622, -1.4999999999566573, -1.4999999999070603, -1.3743351936374026]
    q41: [0.95761765148643385, 1.396848532153574, 2.397526699740582e-10, 2.685565346494112e-10, 1.2651164230955856, 0.015924448601996689]
    q42: [0.015924448601996689, -1.7331158078556219, 1.8, 1.7999999999971752, 1.7999999999854068, 0.95761765148643385]
properties:
  dtheta_plus: 0.31257318719133154
  step_length: 0.6000000000000002
  step_height: 0.14999999999999999
  step_duration: 757994.58662852459
  speed: 7.915623812944803e-07
  max_abs_torque: 69.29180072605071
  min_normal_force_mg: 0.8060144009955732
  max_friction_ratio: 0.39755923043881092
  swing_clearance_mid: 0.116398725243131
  cost_of_transport: 0.62029245921550935
  torque_cost: 2815729190.5524974
  zero_dynamics_eigenvalue: 0.43574968393010899
  impact_friction_ratio: 0.10623326415864497
  liftoff_velocity: 0.052168847055119427
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.6 m, height 0.15 m, degree 5, started from rabbit_0.60_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:06Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6.70847e+08
  max_constraint_violation: 8.41596
  feasible: false
  evaluations: 2199
  seconds: 0.386566
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.6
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
  constraint.periodicity: -0.431216
  constraint.eigenvalue: -0.46425
  constraint.phase_velocity: 8.41596
  constraint.torque_q31: 0.00290559
  constraint.torque_q32: -0.942845
  constraint.torque_q41: -0.859409
  constraint.torque_q42: -0.994359
  constraint.normal_force: -0.198746
  constraint.friction+: -0.398762
  constraint.friction-: 1.57031e-05
  constraint.torso: 0.00542761
  constraint.reach: -0.4
  constraint.clearance: 0.0936636
  constraint.corner_current_back: -3.04458
  constraint.corner_target_near: -0.503694
  constraint.clearance_mid: -1.32797
  constraint.swing_descent: -15.1079
  constraint.impact_friction+: -0.602841
  constraint.impact_friction-: -0.391563
  constraint.liftoff: -0.115379
  constraint.speed_min: 0.999993
