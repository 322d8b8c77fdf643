format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27093383597406684
  theta_minus: 0.57623249276459698
bezier:
  degree: 5
  coefficients:
    q31: [0.12906616402592191, -0.05135387736045921, 0.061462539902307371, 0.69780243388470065, 1.0569656479953113, 0.97623249276458557]
    q32: [0.97623249276458557, 0.63452713127558191, 0.45633133534201054, -0.77173297111156158, 0.23178031353179782, 0.12906616402592191]
    q41: [0, -0.083253572301123208, 0, 0, 6.2019806194542333e-14, 3.5444619806084812e-16]
    q42: [3.5444619806084812e-16, 0.14509718157879023, 0.63668208170584384, 1.8, 0, 0]
properties:
  dtheta_plus: 0.90995469863705203
  step_length: 0.65000000000000002
  step_height: -0.10000000000000001
  step_duration: 1.2437602470237976
  speed: 0.52260875965073617
  max_abs_torque: 82.262875497625444
  min_normal_force_mg: 0.81320366849078074
  max_friction_ratio: 0.30776206053384597
  swing_clearance_mid: 0.06519830720152292
  cost_of_transport: 0.21891850699514226
  torque_cost: 2227.3495810669201
  zero_dynamics_eigenvalue: 0.59285851170805071
  impact_friction_ratio: 0.25375300256311667
  liftoff_velocity: 0.48118579507101722
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.65 m, height -0.1 m, degree 5, started from rabbit_0.65_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2227.35
  max_constraint_violation: 6.25319e-07
  feasible: true
  evaluations: 443
  seconds: 0.112401
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: 2.2501e-07
  constraint.eigenvalue: -0.307141
  constraint.phase_velocity: -1.62431
  constraint.torque_q31: -0.700317
  constraint.torque_q32: -0.956131
  constraint.torque_q41: -0.915284
  constraint.torque_q42: -0.989837
  constraint.normal_force: -0.613204
  constraint.friction+: -0.180064
  constraint.friction-: -0.253941
  constraint.torso: -0.173357
  constraint.contact_pull: 6.25319e-07
  constraint.reach: -0.4
  constraint.clearance: -3.963e-07
  constraint.corner_previous_front: -0.217253
  constraint.corner_current_front: -0.779393
  constraint.clearance_mid: -0.303966
  constraint.swing_descent: -5.22224
  constraint.touchdown_forward: -8.77548e-12
  constraint.impact_friction+: -0.730598
  constraint.impact_friction-: -0.238682
  constraint.liftoff: -0.325032
  constraint.speed_min: -0.742024
