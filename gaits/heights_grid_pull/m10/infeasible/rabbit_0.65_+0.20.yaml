format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.62607754284943185
  theta_minus: 0.31019326824528948
bezier:
  degree: 5
  coefficients:
    q31: [-1.5289099472957561, -2.5553404442366761, -0.4884750966679921, 0.19490692293431133, 0.24477492576400564, -0.10293230486721089]
    q32: [-0.10293230486721089, -0.77109979568141762, 1.1051805717962777, -1.5, -1.5, -1.5289099472957561]
    q41: [1.0474149379417059, 1.7835142968930471, 8.1973260644685464e-09, 0.015813903158446795, 1.8716629379489639e-08, 0.068001275274057887]
    q42: [0.068001275274057887, 0.20665678375064359, 1.7999999982148751, 1.7999999954584571, 0.97846102222357978, 1.0474149379417059]
properties:
  dtheta_plus: 0.19836195765278009
  step_length: 0.65000000000000002
  step_height: 0.20000000000000001
  step_duration: 912864.18038162426
  speed: 7.1204458885468217e-07
  max_abs_torque: 64.540158790085954
  min_normal_force_mg: 0.70258224047340379
  max_friction_ratio: 0.42322161203079917
  swing_clearance_mid: 0.18798093323271936
  cost_of_transport: 0.66287799894998789
  torque_cost: 3084659700.1173725
  zero_dynamics_eigenvalue: 0.33496160516801682
  impact_friction_ratio: 0.10773183680338254
  liftoff_velocity: 0.019832930135997684
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.65 m, height 0.2 m, degree 5, started from rabbit_0.65_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:31Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.12864e+09
  max_constraint_violation: 21.2649
  feasible: false
  evaluations: 1132
  seconds: 0.315837
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.2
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
  constraint.periodicity: -0.629174
  constraint.eigenvalue: -0.565038
  constraint.phase_velocity: 21.2649
  constraint.torque_q31: -0.365777
  constraint.torque_q32: -0.821379
  constraint.torque_q41: -0.314347
  constraint.torque_q42: -0.973226
  constraint.normal_force: -0.511885
  constraint.friction+: -0.303797
  constraint.friction-: 0.134852
  constraint.torso: 0.123839
  constraint.contact_pull: 0.00639532
  constraint.reach: 9.3882e-08
  constraint.clearance: 0.202948
  constraint.corner_current_back: -3.24194
  constraint.corner_target_near: -1.77018
  constraint.clearance_mid: -2.75962
  constraint.swing_descent: -11.8716
  constraint.touchdown_forward: -8.01838
  constraint.impact_friction+: -0.390011
  constraint.impact_friction-: -0.604236
  constraint.liftoff: -0.064903
  constraint.speed_min: 0.999995
