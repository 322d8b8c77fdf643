format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29545827904479716
  theta_minus: 0.18545923892542762
bezier:
  degree: 5
  coefficients:
    q31: [-1.1470134428150518, -1.7113437861426761, -0.63138918983368575, -0.12211462663593226, 0.053319567995295719, -0.35270343008416172]
    q32: [-0.35270343008416172, -1.0560244694279581, 1.4950246523478483, -1.4864389217726135, -1.4999985, -1.1470134428150518]
    q41: [0.99108557736794611, 1.222850203504755, 0, 0, 5.4617081485651311e-20, 0.36430058784661551]
    q42: [0.36430058784661551, 0.88377875600689482, 1.8, 0.83814271610518598, 1.8, 0.99108557736794611]
properties:
  dtheta_plus: 0.35052541766237194
  step_length: 0.34999999999999998
  step_height: 0.10000000000000001
  step_duration: 1.1666658969864308
  speed: 0.3000001979179055
  max_abs_torque: 109.32309619057902
  min_normal_force_mg: 1.0337718497332968
  max_friction_ratio: 0.28897802093642122
  swing_clearance_mid: 0.25407925189720815
  cost_of_transport: 0.95143562354349465
  torque_cost: 11323.06304159363
  zero_dynamics_eigenvalue: 0.50999260873201846
  impact_friction_ratio: 0.19214022885698603
  liftoff_velocity: 0.10638801436227513
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.35 m, height 0.1 m, degree 5, started from rabbit_0.35_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:41Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 11323.1
  max_constraint_violation: 5.69503e-07
  feasible: true
  evaluations: 2791
  seconds: 0.646636
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.1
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
  constraint.periodicity: 1.64119e-07
  constraint.eigenvalue: -0.390007
  constraint.phase_velocity: -1.65757
  constraint.torque_q31: -0.806002
  constraint.torque_q32: -0.848919
  constraint.torque_q41: -0.468821
  constraint.torque_q42: -0.977519
  constraint.normal_force: -0.833772
  constraint.friction+: -0.403628
  constraint.friction-: -0.38451
  constraint.torso: -1.19415e-07
  constraint.contact_pull: -0.46039
  constraint.reach: -5.38781e-06
  constraint.clearance: 1.81336e-07
  constraint.corner_current_back: -2.99734
  constraint.corner_target_near: -1.80724
  constraint.clearance_mid: -4.08159
  constraint.swing_descent: -24.1736
  constraint.touchdown_forward: -6.91611
  constraint.impact_friction+: -0.30233
  constraint.impact_friction-: -0.679707
  constraint.liftoff: -0.208157
  constraint.speed_min: 5.69503e-07
