format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.47254063218473819
  theta_minus: 0.38553592812107268
bezier:
  degree: 5
  coefficients:
    q31: [-1.319114962297623, -2.251434027261856, -0.8937355325009545, 0.61485694303452354, 0.50806728377194499, 0.043642336355174394]
    q32: [0.043642336355174394, -0.72144262547212135, 1.5, -1.5, -1.5, -1.319114962297623]
    q41: [1.2000012, 1.7451782059744598, 0, 1.1807537313227832, 0, 0.19063972330602649]
    q42: [0.19063972330602649, 0.48043194086487406, 1.8, 1.8, 1.7999999991319919, 1.2000012]
properties:
  dtheta_plus: 0.58287856331704269
  step_length: 0.59999999999999998
  step_height: 0.14999999999999999
  step_duration: 426179.09483074216
  speed: 1.4078588257321517e-06
  max_abs_torque: 143.77276059371982
  min_normal_force_mg: 0.95013485681910104
  max_friction_ratio: 0.42913055231019354
  swing_clearance_mid: 0.21742732727579858
  cost_of_transport: 1.1373278635421786
  torque_cost: 5386810498.2873917
  zero_dynamics_eigenvalue: 0.38599230429478687
  impact_friction_ratio: 0.13150074576001131
  liftoff_velocity: 0.052288151016620737
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.6 m, height 0.15 m, degree 5, started from rabbit_0.60_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:18Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 24021.9
  max_constraint_violation: 0.116182
  feasible: false
  evaluations: 2009
  seconds: 0.504651
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -0.0745585
  constraint.eigenvalue: -0.514008
  constraint.phase_velocity: 0.0751031
  constraint.torque_q31: 0.0560519
  constraint.torque_q32: -0.720086
  constraint.torque_q41: 0.008682
  constraint.torque_q42: -0.974376
  constraint.normal_force: -0.621551
  constraint.friction+: -0.13426
  constraint.friction-: 0.116182
  constraint.torso: 0.0292032
  constraint.contact_pull: -8.50393e-05
  constraint.reach: 2.21354e-07
  constraint.clearance: 0.000699799
  constraint.corner_current_back: -3.81161
  constraint.corner_target_near: -3.42758
  constraint.clearance_mid: -3.34855
  constraint.swing_descent: -16.8006
  constraint.touchdown_forward: -3.62908
  constraint.impact_friction+: -0.365354
  constraint.impact_friction-: -0.62611
  constraint.liftoff: -0.0629459
  constraint.speed_min: -0.163336
