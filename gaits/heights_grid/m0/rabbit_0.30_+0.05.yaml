format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.24357489571311797
  theta_minus: 0.14776434606000177
bezier:
  degree: 5
  coefficients:
    q31: [-0.90159290821114124, -0.82153801906653867, -0.44908658868225154, 0.050445614154707275, -0.2576973240701283, -0.30010085389714225]
    q32: [-0.30010085389714225, -0.48830567568470984, -0.80824931888433305, -1.2286239143233402, -1.4560324363444226, -0.90159290821114124]
    q41: [0.6458412096309496, 0.46939264425212845, 0, 1.7259827634231052e-12, 0, 0.22553558454919106]
    q42: [0.22553558454919106, 0.5437267776986735, 1.8, 1.7999999994280278, 1.8, 0.6458412096309496]
properties:
  dtheta_plus: 0.60322835483603854
  step_length: 0.29999999999999993
  step_height: 0.050000000000000003
  step_duration: 0.93843159236730078
  speed: 0.31968233213804714
  max_abs_torque: 36.084753302866247
  min_normal_force_mg: 0.38670798733719536
  max_friction_ratio: 0.50002035158388958
  swing_clearance_mid: 0.21782908864352746
  cost_of_transport: 0.40163212522834074
  torque_cost: 1101.0707696400511
  zero_dynamics_eigenvalue: 0.51677241290989695
  impact_friction_ratio: 0.1018816063437301
  liftoff_velocity: 0.43879017401682185
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.3 m, height 0.05 m, degree 5, started from rabbit_0.30.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1101.07
  max_constraint_violation: 7.72587e-06
  feasible: true
  evaluations: 1429
  seconds: 0.23164
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: 0.05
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
  constraint.periodicity: 4.75189e-07
  constraint.eigenvalue: -0.383228
  constraint.phase_velocity: -1.41179
  constraint.torque_q31: -0.952475
  constraint.torque_q32: -0.942129
  constraint.torque_q41: -0.958277
  constraint.torque_q42: -0.95422
  constraint.normal_force: -0.186708
  constraint.friction+: 7.72587e-06
  constraint.friction-: -0.386716
  constraint.torso: -0.394067
  constraint.reach: -0.4
  constraint.clearance: 7.79136e-07
  constraint.corner_current_back: -4.11735
  constraint.corner_target_near: -0.440428
  constraint.clearance_mid: -3.35658
  constraint.swing_descent: -19.2744
  constraint.impact_friction+: -0.598782
  constraint.impact_friction-: -0.396068
  constraint.liftoff: -0.508287
  constraint.speed_min: -0.0656059
