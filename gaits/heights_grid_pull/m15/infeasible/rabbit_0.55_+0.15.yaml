format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.49838718465842097
  theta_minus: 0.26976086892490725
bezier:
  degree: 5
  coefficients:
    q31: [-1.3423892173256247, -2.2481002248500328, -0.034427178411827825, -0.35062516642405767, 0.29205244403754793, -0.14446708829556562]
    q32: [-0.14446708829556562, -0.94398275450371139, 1.4999999999947264, -0.8732698125468441, -1.4999999999870928, -1.3423892173256247]
    q41: [0.98233058864646416, 1.3825488446323708, 0, 0, 0, 0.12278243775300261]
    q42: [0.12278243775300261, 0.33479383431318449, 1.8, 1.8, 1.8, 0.98233058864646416]
properties:
  dtheta_plus: 0.15530081466735077
  step_length: 0.55000000000000004
  step_height: 0.14999999999999999
  step_duration: 748944.55670858349
  speed: 7.3436677665047322e-07
  max_abs_torque: 61.389513216884524
  min_normal_force_mg: 0.99828294082335745
  max_friction_ratio: 0.30759098908489158
  swing_clearance_mid: 0.35764075823721814
  cost_of_transport: 0.53805940895781967
  torque_cost: 2279303500.9983535
  zero_dynamics_eigenvalue: 0.4304183729629793
  impact_friction_ratio: 0.055114691379015791
  liftoff_velocity: 0.02604366082909932
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.55 m, height 0.15 m, degree 5, started from rabbit_0.55_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:57Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3.79948e+08
  max_constraint_violation: 8.27195
  feasible: false
  evaluations: 1907
  seconds: 0.519355
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.55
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
  constraint.periodicity: -0.534635
  constraint.eigenvalue: -0.469582
  constraint.phase_velocity: 8.27195
  constraint.torque_q31: -0.477107
  constraint.torque_q32: -0.870837
  constraint.torque_q41: -0.445728
  constraint.torque_q42: -0.978046
  constraint.normal_force: -0.689607
  constraint.friction+: -0.429049
  constraint.friction-: -0.162107
  constraint.torso: 0.0252497
  constraint.contact_pull: 0.000240112
  constraint.reach: -0.4
  constraint.clearance: 0.10945
  constraint.corner_current_back: -4.61406
  constraint.corner_target_near: -0.577948
  constraint.clearance_mid: -6.15282
  constraint.swing_descent: -16.2284
  constraint.touchdown_forward: 1.25024
  constraint.impact_friction+: -0.554273
  constraint.impact_friction-: -0.444211
  constraint.liftoff: -0.117513
  constraint.speed_min: 0.999993
