format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.13583077036133356
  theta_minus: 0.45760952844134972
bezier:
  degree: 5
  coefficients:
    q31: [0.19886858948297265, 0.028326697307224841, 0.18480161882395879, 0.13560884538643805, 0.58061582766479525, 0.21968927109739211]
    q32: [0.21968927109739211, -0.43470698557665655, -1.0592000849384104, -0.85547584221677986, 0.23249638525209756, 0.19886858948297265]
    q41: [0.05476076562347211, -0.45775330097073907, 0.49193522956529873, 0.6501567549537105, 0.78201774379917377, 1.2]
    q42: [1.2, 1.6178397405049143, 1.7999999999999974, 1.8, 0.4550752191927514, 0.05476076562347211]
properties:
  dtheta_plus: 0.34129122203802914
  step_length: 0.40000000000000008
  step_height: -0.20000000000000001
  step_duration: 1.2880104648359674
  speed: 0.31055648297930677
  max_abs_torque: 136.35589788765935
  min_normal_force_mg: 1.1109300784670229
  max_friction_ratio: 0.12561920150514061
  swing_clearance_mid: 0.18752514647207402
  cost_of_transport: 0.9212757854747472
  torque_cost: 8952.3074090629743
  zero_dynamics_eigenvalue: 0.42428832990094789
  impact_friction_ratio: 0.10837280126881466
  liftoff_velocity: 0.38028831675315133
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.4 m, height -0.2 m, degree 5, started from rabbit_0.40_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:04Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8952.29
  max_constraint_violation: 7.73152e-06
  feasible: true
  evaluations: 4744
  seconds: 0.797873
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.2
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
  constraint.periodicity: -5.98647e-06
  constraint.eigenvalue: -0.475712
  constraint.phase_velocity: -0.000153834
  constraint.torque_q31: -0.638713
  constraint.torque_q32: -0.987404
  constraint.torque_q41: -0.173646
  constraint.torque_q42: -0.997599
  constraint.normal_force: -0.912008
  constraint.friction+: -0.472954
  constraint.friction-: -0.579216
  constraint.torso: -0.251729
  constraint.contact_pull: 7.73152e-06
  constraint.reach: -0.4
  constraint.clearance: -1.37171e-07
  constraint.corner_previous_front: -3.20516e-07
  constraint.corner_current_front: -4.36381
  constraint.clearance_mid: -2.7505
  constraint.swing_descent: -9.75476
  constraint.touchdown_forward: 3.81786e-07
  constraint.impact_friction+: -0.604831
  constraint.impact_friction-: -0.389347
  constraint.liftoff: -0.336205
  constraint.speed_min: -0.035223
