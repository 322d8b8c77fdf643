format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.56956076966829683
  theta_minus: 0.3121133170910132
bezier:
  degree: 5
  coefficients:
    q31: [-1.3389652914048857, -2.7372873815261629, -0.32269648338678297, -0.7619889019905618, 0.76614774911598293, 0.024507233185542099]
    q32: [0.024507233185542099, -1.2285741319088153, 1.4999999998423847, -1.5, -1.4999999999694626, -1.3389652914048857]
    q41: [1.2000012, 1.7771522292924384, 2.1357792270859655e-10, 1.8, 0, 0.23640432433776426]
    q42: [0.23640432433776426, 0.61213129269399014, 1.7999999999489906, 1.7999999999738332, 1.8, 1.2000012]
properties:
  dtheta_plus: 0.17273263025456476
  step_length: 0.59999999999999998
  step_height: 0.20000000000000001
  step_duration: 852285.21119648789
  speed: 7.0398968809711585e-07
  max_abs_torque: 89.56028484187263
  min_normal_force_mg: 0.95765363887387656
  max_friction_ratio: 0.42483062528521964
  swing_clearance_mid: 0.19491268779446735
  cost_of_transport: 0.94977022879783468
  torque_cost: 7970317657.2588053
  zero_dynamics_eigenvalue: 0.37712468117309567
  impact_friction_ratio: 0.1342146193426367
  liftoff_velocity: 0.023269345360869075
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.6 m, height 0.2 m, degree 5, started from rabbit_0.60_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 21994.7
  max_constraint_violation: 0.572356
  feasible: false
  evaluations: 1078
  seconds: 0.225955
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.6
  settings.step_height: 0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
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
  constraint.periodicity: -0.572356
  constraint.eigenvalue: -0.522875
  constraint.phase_velocity: 7.46122e-05
  constraint.torque_q31: 0.0103511
  constraint.torque_q32: -0.722656
  constraint.torque_q41: -0.345692
  constraint.torque_q42: -0.985714
  constraint.normal_force: -0.533532
  constraint.friction+: -0.123387
  constraint.friction-: 0.000267721
  constraint.torso: 0.100372
  constraint.reach: 6.9342e-07
  constraint.clearance: 0.129937
  constraint.corner_current_back: -3.47765
  constraint.corner_target_near: -2.75123
  constraint.clearance_mid: -2.89825
  constraint.swing_descent: -21.8563
  constraint.impact_friction+: -0.362535
  constraint.impact_friction-: -0.628578
  constraint.liftoff: -0.0889997
  constraint.speed_min: -0.204582
