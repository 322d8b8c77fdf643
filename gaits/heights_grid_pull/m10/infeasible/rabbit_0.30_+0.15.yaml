format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.52085934373323628
  theta_minus: -0.088884321808951935
bezier:
  degree: 5
  coefficients:
    q31: [-0.71587259806195236, -0.97356548090692074, -0.10734627446798128, 0.45439334757611877, 0.27573073521776575, 0.066665133620356268]
    q32: [0.066665133620356268, -0.37225545183663888, -1.4763064923203544, -0.11111027255842969, -1.4688674257634786, -0.71587259806195236]
    q41: [0.74223605769081002, 0.53010960611337743, 2.1560349983851755e-09, 0.32547407790266009, 0, 0.041110638174761516]
    q42: [0.041110638174761516, 0.13835539832017726, 1.7161718234894363, 1.8, 1.7999996947882484, 0.74223605769081002]
properties:
  dtheta_plus: 0
  step_length: 0.29999999999999999
  step_height: 0.14999999999999999
  step_duration: 431975.02192428516
  speed: 6.9448459927986944e-07
  max_abs_torque: 202.45940714217073
  min_normal_force_mg: 0.18811740419354944
  max_friction_ratio: 4.5068120452706388
  swing_clearance_mid: 0.22208986171882966
  cost_of_transport: 2.1217415885982347
  torque_cost: 17262595197.128838
  zero_dynamics_eigenvalue: 0.68053661189395187
  impact_friction_ratio: 0.011562198054905845
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.3 m, height 0.15 m, degree 5, started from rabbit_0.30_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:40:58Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8.49386e+08
  max_constraint_violation: 8.84915
  feasible: false
  evaluations: 1508
  seconds: 0.458954
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: -1.53493
  constraint.eigenvalue: -0.219463
  constraint.phase_velocity: 8.84915
  constraint.torque_q31: 3.94915
  constraint.torque_q32: 0.982265
  constraint.torque_q41: -0.0377538
  constraint.torque_q42: -0.981327
  constraint.normal_force: 0.966142
  constraint.friction+: -0.4516
  constraint.friction-: 1.40942
  constraint.torso: -0.183088
  constraint.contact_pull: 2.13783
  constraint.reach: 6.8173e-09
  constraint.clearance: 0.263529
  constraint.corner_current_back: -1.61241
  constraint.corner_target_near: -2.33259
  constraint.clearance_mid: -3.4418
  constraint.swing_descent: -35.1633
  constraint.touchdown_forward: -20.5436
  constraint.impact_friction+: -0.511528
  constraint.impact_friction-: -0.488405
  constraint.liftoff: -0.480681
  constraint.speed_min: 0.999995
