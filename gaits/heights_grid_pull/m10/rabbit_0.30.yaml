format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.19231435803473568
  theta_minus: 0.1869586415167169
bezier:
  degree: 5
  coefficients:
    q31: [-0.33022112665122977, -0.22837924063168186, -0.043697528365594811, 0.12800847338213028, 0.075311472320347753, 0.039113042969812835]
    q32: [0.039113042969812835, -0.078303617440013767, -0.33177379403956825, -0.98002765012925197, -0.57459576728317741, -0.33022112665122977]
    q41: [0.19619074628449507, 0.054563566573193167, 0, 5.5723883555960745e-16, 1.0007491407418691e-14, 0.21606840614531495]
    q42: [0.21606840614531495, 0.49546414281665208, 1.8, 1.6134401072153937, 0.53912984823995247, 0.19619074628449507]
properties:
  dtheta_plus: 0.59404999158504435
  step_length: 0.29999999999999993
  step_duration: 0.9999653183909778
  speed: 0.30001040484356328
  max_abs_torque: 21.406398856673675
  min_normal_force_mg: 0.90841105142996736
  max_friction_ratio: 0.27811074266598601
  swing_clearance_mid: 0.1519400470021342
  cost_of_transport: 0.18262618957191226
  torque_cost: 552.95785860194519
  zero_dynamics_eigenvalue: 0.73778064761378537
  impact_friction_ratio: 0.10195771275169625
  liftoff_velocity: 0.30346439129006275
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.3 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:40:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 552.95
  max_constraint_violation: 4.81487e-06
  feasible: true
  evaluations: 493
  seconds: 0.120833
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: 4.08493e-06
  constraint.eigenvalue: -0.162219
  constraint.phase_velocity: -0.516419
  constraint.torque_q31: -0.980128
  constraint.torque_q32: -0.992522
  constraint.torque_q41: -0.989272
  constraint.torque_q42: -0.99336
  constraint.normal_force: -0.708415
  constraint.friction+: -0.201569
  constraint.friction-: -0.452335
  constraint.torso: -0.915734
  constraint.contact_pull: 4.81487e-06
  constraint.reach: -0.4
  constraint.clearance: 3.10188e-07
  constraint.clearance_mid: -2.0388
  constraint.swing_descent: -4.96704
  constraint.touchdown_forward: 2.70153e-06
  constraint.impact_friction+: -0.598853
  constraint.impact_friction-: -0.395989
  constraint.liftoff: -0.387171
  constraint.speed_min: -8.52494e-07
