format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.38295805160591945
  theta_minus: 0.38640468780400056
bezier:
  degree: 5
  coefficients:
    q31: [-0.72868187631677628, -1.2624141164610583, -0.28432075134295975, 0.34540953739067642, 0.03265282376328394, 0.089815358495961173]
    q32: [0.089815358495961173, -0.2678164611527053, -0.08734389595067249, -0.75852206089308571, -0.73557334933306795, -0.72868187631677628]
    q41: [0.10590603402843193, 0.65810682869831627, 0, 0, 8.0976349757511112e-17, 0.0076370432227970044]
    q42: [0.0076370432227970044, 0.16031024401102761, 1.7993880774499511, 1.183062893301406, 1.3338227820413467e-17, 0.10590603402843193]
properties:
  dtheta_plus: 0.75268814754235369
  step_length: 0.60000000000000009
  step_duration: 1.3594784525247778
  speed: 0.44134572260832838
  max_abs_torque: 52.633947967326087
  min_normal_force_mg: 0.88311078377250185
  max_friction_ratio: 0.4816546682976664
  swing_clearance_mid: 0.10094766175290415
  cost_of_transport: 0.16852640647515268
  torque_cost: 1349.4054411198665
  zero_dynamics_eigenvalue: 0.55603156266080778
  impact_friction_ratio: 0.32212129364913955
  liftoff_velocity: 0.36472693536164552
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.6 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:40:55Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1349.4
  max_constraint_violation: 8.5813e-06
  feasible: true
  evaluations: 4374
  seconds: 1.11316
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -3.67433e-06
  constraint.eigenvalue: -0.343968
  constraint.phase_velocity: -1.27887
  constraint.torque_q31: -0.87782
  constraint.torque_q32: -0.992736
  constraint.torque_q41: -0.99378
  constraint.torque_q42: -0.990065
  constraint.normal_force: -0.68311
  constraint.friction+: -0.0162004
  constraint.friction-: -0.302957
  constraint.torso: -0.287415
  constraint.contact_pull: 8.5813e-06
  constraint.reach: -0.4
  constraint.clearance: -0.0125372
  constraint.clearance_mid: -1.01895
  constraint.swing_descent: -4.84349
  constraint.touchdown_forward: -6.87221e-07
  constraint.impact_friction+: -0.782525
  constraint.impact_friction-: -0.169311
  constraint.liftoff: -0.266744
  constraint.speed_min: -0.471224
