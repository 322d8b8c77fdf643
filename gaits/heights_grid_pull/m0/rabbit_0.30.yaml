format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.19343155534075154
  theta_minus: 0.18637561814677928
bezier:
  degree: 5
  coefficients:
    q31: [-0.32468195114568205, -0.25255053318888127, -0.12153050932413033, 0.27184110014798529, 0.10789556525631321, 0.043455900842507222]
    q32: [0.043455900842507222, -0.085706281243170979, -0.44579947487730376, -0.87430614002063289, -0.51716931652062548, -0.32468195114568205]
    q41: [0.21974488621242433, 0.076563664340124071, 0, 2.0921713797181218e-18, 0.044491701242732343, 0.24308352921110746]
    q42: [0.24308352921110746, 0.48316894612259514, 1.8, 1.7999999999999641, 0.53281600905618265, 0.21974488621242433]
properties:
  dtheta_plus: 0.58970488098889651
  step_length: 0.30000000000000004
  step_duration: 0.99995807179587215
  speed: 0.3000125789886528
  max_abs_torque: 18.545604617248529
  min_normal_force_mg: 0.74406200779279008
  max_friction_ratio: 0.28342706763424769
  swing_clearance_mid: 0.16562832597825433
  cost_of_transport: 0.17944203945641002
  torque_cost: 505.3099492274593
  zero_dynamics_eigenvalue: 0.72945679252527362
  impact_friction_ratio: 0.091204209230729624
  liftoff_velocity: 0.30254541123039824
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.3 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:11Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 505.3
  max_constraint_violation: 6.28826e-06
  feasible: true
  evaluations: 613
  seconds: 0.153408
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: 5.00877e-06
  constraint.eigenvalue: -0.170543
  constraint.phase_velocity: -0.675814
  constraint.torque_q31: -0.985129
  constraint.torque_q32: -0.995404
  constraint.torque_q41: -0.989842
  constraint.torque_q42: -0.994652
  constraint.normal_force: -0.544064
  constraint.friction+: -0.161146
  constraint.friction-: -0.348822
  constraint.torso: -0.892622
  constraint.contact_pull: 3.6591e-06
  constraint.reach: -0.4
  constraint.clearance: 3.13437e-07
  constraint.clearance_mid: -2.31257
  constraint.swing_descent: -5.04196
  constraint.touchdown_forward: 3.36947e-06
  constraint.impact_friction+: -0.588761
  constraint.impact_friction-: -0.407106
  constraint.liftoff: -0.402469
  constraint.speed_min: 6.28826e-06
