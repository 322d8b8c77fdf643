format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.47758143868298092
  theta_minus: 0.21863416630471366
bezier:
  degree: 5
  coefficients:
    q31: [-1.2278425026065094, -1.9769101297792286, -0.85667314347909651, 0.353971349610122, 0.3036011704714302, -0.068379895655352713]
    q32: [-0.068379895655352713, -0.73158319686962558, 1.1254857139126355, -1.4163242798210094, -1.4999999977635883, -1.2278425026065094]
    q41: [0.9558913918427876, 1.2160336891420966, 0, 0.13794606605065229, 0, 0.02939738791586359]
    q42: [0.02939738791586359, 0.11176119210587407, 1.7999999999338201, 1.8, 1.8, 0.9558913918427876]
properties:
  dtheta_plus: 0
  step_length: 0.50000000000000022
  step_height: 0.14999999999999999
  step_duration: 696215.60498769407
  speed: 7.181683323642795e-07
  max_abs_torque: 60.176758236840342
  min_normal_force_mg: 1.0957508689155901
  max_friction_ratio: 0.30835740123705002
  swing_clearance_mid: 0.24695372040976135
  cost_of_transport: 0.73478041363459967
  torque_cost: 3163574862.744422
  zero_dynamics_eigenvalue: 0.49211464679215278
  impact_friction_ratio: 0.0090186571454020335
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.5 m, height 0.15 m, degree 5, started from rabbit_0.50_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3.6529e+07
  max_constraint_violation: 1.4799
  feasible: false
  evaluations: 1374
  seconds: 0.374429
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.5
  settings.step_height: 0.15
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
  constraint.periodicity: -0.582587
  constraint.eigenvalue: -0.407885
  constraint.phase_velocity: 1.4799
  constraint.torque_q31: -0.320101
  constraint.torque_q32: -0.699223
  constraint.torque_q41: -0.394916
  constraint.torque_q42: -0.956336
  constraint.normal_force: -0.802293
  constraint.friction+: -0.345136
  constraint.friction-: 0.000197988
  constraint.torso: 0.0332543
  constraint.contact_pull: 0.0354793
  constraint.reach: -0.327229
  constraint.clearance: 0.116831
  constraint.corner_current_back: -4.41307
  constraint.corner_target_near: -1.98187
  constraint.clearance_mid: -3.93907
  constraint.swing_descent: -18.7802
  constraint.touchdown_forward: -2.77236
  constraint.impact_friction+: -0.490961
  constraint.impact_friction-: -0.508998
  constraint.liftoff: -0.145925
  constraint.speed_min: 0.999975
