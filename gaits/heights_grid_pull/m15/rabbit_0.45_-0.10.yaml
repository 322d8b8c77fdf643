format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22616689645668345
  theta_minus: 0.37895004958919981
bezier:
  degree: 5
  coefficients:
    q31: [-0.14590860572178732, -0.10999764652961472, -0.14834235305738652, 0.29790272567670789, 0.032203848273208123, 0.051239457784738235]
    q32: [0.051239457784738235, -0.0288915896640385, -0.85129814187511244, -0.55469709768444408, -0.25691252731184644, -0.14590860572178732]
    q41: [0.017778454482537953, -0.021867055583640931, 0, 0.19041751630311188, 0.6510043905364814, 0.83371621956125341]
    q42: [0.83371621956125341, 0.98262093693387742, 1.687741665054119, 0.68274337808015573, 1.0703717126436178e-20, 0.017778454482537953]
properties:
  dtheta_plus: 0.70158321985936389
  step_length: 0.44999999999999996
  step_height: -0.10000000000000001
  step_duration: 1.3536904723253922
  speed: 0.33242458981555983
  max_abs_torque: 63.010019417309692
  min_normal_force_mg: 1.0842580639676511
  max_friction_ratio: 0.44482672802040901
  swing_clearance_mid: 0.079559479796176891
  cost_of_transport: 0.30112115306384413
  torque_cost: 2404.546962868289
  zero_dynamics_eigenvalue: 0.49288593497871991
  impact_friction_ratio: 0.18728101713180181
  liftoff_velocity: 0.41224576745230279
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.45 m, height -0.1 m, degree 5, started from rabbit_0.45_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:49Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2404.55
  max_constraint_violation: 6.8152e-07
  feasible: true
  evaluations: 1343
  seconds: 0.220305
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
  constraint.periodicity: 1.62465e-07
  constraint.eigenvalue: -0.407114
  constraint.phase_velocity: -9.38171e-06
  constraint.torque_q31: -0.933508
  constraint.torque_q32: -0.979376
  constraint.torque_q41: -0.823599
  constraint.torque_q42: -0.996077
  constraint.normal_force: -0.884258
  constraint.friction+: -0.0637792
  constraint.friction-: -0.513161
  constraint.torso: -0.809848
  constraint.contact_pull: 2.25276e-07
  constraint.reach: -0.224758
  constraint.clearance: 6.8152e-07
  constraint.corner_previous_front: 4.76586e-08
  constraint.corner_current_front: -1.56823
  constraint.clearance_mid: -0.59119
  constraint.swing_descent: -5.90736
  constraint.touchdown_forward: -2.51778
  constraint.impact_friction+: -0.675536
  constraint.impact_friction-: -0.307375
  constraint.liftoff: -0.290014
  constraint.speed_min: -0.10808
