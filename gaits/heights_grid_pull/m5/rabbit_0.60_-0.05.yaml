format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30255609059613531
  theta_minus: 0.46912959680917671
bezier:
  degree: 5
  coefficients:
    q31: [-0.22057090770868343, -0.36121954843058413, 0.042365790246043963, 0.26429945169410135, 0.5006941230547044, 0.55954753172992122]
    q32: [0.55954753172992122, 0.37982386940726764, -0.0023581702918188626, -1.2289286487309623, -0.26073555081946992, -0.22057090770868343]
    q41: [0.036469635242635336, 0.17723986405354766, 1.3721203020558903e-15, 0, 0, 0.019604131176050078]
    q42: [0.019604131176050078, 0.16906619222314012, 0.84558017280096054, 1.8, 2.5299922964726578e-14, 0.036469635242635336]
properties:
  dtheta_plus: 0.89942236807129938
  step_length: 0.59999999999999998
  step_height: -0.050000000000000003
  step_duration: 1.272823286527951
  speed: 0.47139300981576132
  max_abs_torque: 43.706055690497742
  min_normal_force_mg: 0.93277538792973069
  max_friction_ratio: 0.40395630006965333
  swing_clearance_mid: 0.069176378866883659
  cost_of_transport: 0.16101398958075186
  torque_cost: 934.03475620905044
  zero_dynamics_eigenvalue: 0.56235338084117492
  impact_friction_ratio: 0.27270320272265397
  liftoff_velocity: 0.46378980608044484
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.6 m, height -0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:17Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 934.031
  max_constraint_violation: 7.73013e-06
  feasible: true
  evaluations: 751
  seconds: 0.188367
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.05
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
  constraint.periodicity: -4.32012e-06
  constraint.eigenvalue: -0.337647
  constraint.phase_velocity: -0.992535
  constraint.torque_q31: -0.915101
  constraint.torque_q32: -0.970105
  constraint.torque_q41: -0.974591
  constraint.torque_q42: -0.99297
  constraint.normal_force: -0.732792
  constraint.friction+: -0.0939937
  constraint.friction-: -0.359545
  constraint.torso: -0.779284
  constraint.contact_pull: 7.73013e-06
  constraint.reach: -0.4
  constraint.clearance: -3.96766e-06
  constraint.corner_previous_front: -0.0216641
  constraint.corner_current_front: -0.979574
  constraint.clearance_mid: -0.383528
  constraint.swing_descent: -4.82962
  constraint.touchdown_forward: -2.1413e-06
  constraint.impact_friction+: -0.745481
  constraint.impact_friction-: -0.219289
  constraint.liftoff: -0.316633
  constraint.speed_min: -0.57138
