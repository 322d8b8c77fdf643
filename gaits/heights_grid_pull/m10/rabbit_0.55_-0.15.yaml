format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26670957536019591
  theta_minus: 0.49940906893340026
bezier:
  degree: 5
  coefficients:
    q31: [-0.14335641434073926, -0.34825024931444853, -0.076523825113486307, 0.65546361708088119, 0.17574437558047273, 0.14572935750680127]
    q32: [0.14572935750680127, -0.1513375291397101, -0.76762508015202935, -0.2134483528239661, -0.15820115456249542, -0.14335641434073926]
    q41: [0.013509968114900579, -0.03304619784205836, 6.3527471044072525e-21, 0.26443814924085507, 0.80903483315886981, 0.96757571300701195]
    q42: [0.96757571300701195, 1.0407007860833066, 1.8, 0.85407813848474246, 2.9360279534202186e-19, 0.013509968114900579]
properties:
  dtheta_plus: 0.65157601434108359
  step_length: 0.55000000000000004
  step_height: -0.14999999999999999
  step_duration: 1.5452163684345741
  speed: 0.35593720804109352
  max_abs_torque: 73.846635741460688
  min_normal_force_mg: 1.0061195699421659
  max_friction_ratio: 0.50000514383684036
  swing_clearance_mid: 0.091460308081856678
  cost_of_transport: 0.33335823662234115
  torque_cost: 3174.2087891721203
  zero_dynamics_eigenvalue: 0.46831394653728309
  impact_friction_ratio: 0.23950946050602634
  liftoff_velocity: 0.36304074359040073
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.55 m, height -0.15 m, degree 5, started from rabbit_0.55_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:22Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3174.21
  max_constraint_violation: 5.40029e-06
  feasible: true
  evaluations: 2074
  seconds: 0.560819
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.15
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
  constraint.periodicity: 3.5063e-07
  constraint.eigenvalue: -0.431686
  constraint.phase_velocity: -3.67033e-05
  constraint.torque_q31: -0.892214
  constraint.torque_q32: -0.993394
  constraint.torque_q41: -0.758105
  constraint.torque_q42: -0.994007
  constraint.normal_force: -0.806143
  constraint.friction+: 5.40029e-06
  constraint.friction-: -0.432941
  constraint.torso: -0.552156
  constraint.contact_pull: 5.51685e-07
  constraint.reach: -0.370011
  constraint.clearance: 1.55409e-06
  constraint.corner_previous_front: -9.02959e-08
  constraint.corner_current_front: -1.8083
  constraint.clearance_mid: -0.829206
  constraint.swing_descent: -5.80713
  constraint.touchdown_forward: -1.02972
  constraint.impact_friction+: -0.71917
  constraint.impact_friction-: -0.253326
  constraint.liftoff: -0.219041
  constraint.speed_min: -0.18645
