format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.20539082027088193
  theta_minus: 0.65725215986520102
bezier:
  degree: 5
  coefficients:
    q31: [-0.23231357574041986, -0.0095761216019990547, 0.13681759886831921, 0.21334877287714185, 0.45580992072224824, 0.61952454523664946]
    q32: [0.61952454523664946, 0.47722496053626096, -0.072111274455812377, -0.78280134219323039, -0.64318954257799898, -0.23231357574041986]
    q41: [0.13684143886797279, -0.023275403810474299, 1.076208563743588e-16, 1.6878915537187089e-16, 0.012182885056757431, 0.15845115718600006]
    q42: [0.15845115718600006, 0.61888527449988029, 1.8, 1.8, 1.318003994704992, 0.13684143886797279]
properties:
  dtheta_plus: 1.2738777812607658
  step_length: 0.64999999999999991
  step_height: -0.14999999999999999
  step_duration: 0.655630094081878
  speed: 0.9914126972927283
  max_abs_torque: 31.470795115573736
  min_normal_force_mg: 0.1999996239874611
  max_friction_ratio: 0.50004928538715077
  swing_clearance_mid: 0.24225541162659145
  cost_of_transport: 0.17043994548872918
  torque_cost: 108.47338699897216
  zero_dynamics_eigenvalue: 0.32549586497238558
  impact_friction_ratio: 0.31365174320504446
  liftoff_velocity: 0.74787246026364407
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.65 m, height -0.15 m, degree 5, started from rabbit_0.65_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:09Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 108.473
  max_constraint_violation: 9.91464e-06
  feasible: true
  evaluations: 476
  seconds: 0.0772588
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.15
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
  constraint.periodicity: 7.31733e-07
  constraint.eigenvalue: -0.574504
  constraint.phase_velocity: -21.2796
  constraint.torque_q31: -0.993375
  constraint.torque_q32: -0.994995
  constraint.torque_q41: -0.99946
  constraint.torque_q42: -0.955982
  constraint.normal_force: 1.69022e-07
  constraint.friction+: 9.91464e-06
  constraint.friction-: -0.20001
  constraint.torso: -0.930837
  constraint.reach: -0.4
  constraint.clearance: 8.37053e-07
  constraint.corner_previous_front: -0.177099
  constraint.corner_current_front: -3.65257
  constraint.clearance_mid: -3.84511
  constraint.swing_descent: -3.61522
  constraint.impact_friction+: -0.776359
  constraint.impact_friction-: -0.177807
  constraint.liftoff: -0.277149
  constraint.speed_min: -2.30471
