format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29975158241831629
  theta_minus: 0.47306418684742979
bezier:
  degree: 5
  coefficients:
    q31: [-0.44616037693038069, -0.34107192982454748, 0.068843666998439454, -0.003408086552718357, 0.15174828509761551, 0.39105342358167394]
    q32: [0.39105342358167394, 0.30547958877827552, 0.39630069039191829, -0.99978195751358945, -0.90436169244831988, -0.44616037693038069]
    q41: [0.15314123259231902, 0.068836423247117556, 0, 1.2701682560551861e-17, 0, 0.024345170099702006]
    q42: [0.024345170099702006, 0.25310787996235184, 1.0604749539682996, 1.8, 1.2220121616078661, 0.15314123259231902]
properties:
  dtheta_plus: 0.97905198320963616
  step_length: 0.59999999999999998
  step_height: -0.050000000000000003
  step_duration: 1.0675924695067192
  speed: 0.5620122070336725
  max_abs_torque: 26.698672263410707
  min_normal_force_mg: 0.68905433950796513
  max_friction_ratio: 0.49999999546145762
  swing_clearance_mid: 0.16711964885397962
  cost_of_transport: 0.16084529561268299
  torque_cost: 304.73537004210516
  zero_dynamics_eigenvalue: 0.45014524096514424
  impact_friction_ratio: 0.38996000927948771
  liftoff_velocity: 0.53053244208074757
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.6 m, height -0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:28Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 304.734
  max_constraint_violation: 2.24547e-06
  feasible: true
  evaluations: 632
  seconds: 0.104883
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.05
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
  constraint.periodicity: -2.24547e-06
  constraint.eigenvalue: -0.449855
  constraint.phase_velocity: -3.29006
  constraint.torque_q31: -0.968736
  constraint.torque_q32: -0.990159
  constraint.torque_q41: -0.999187
  constraint.torque_q42: -0.984567
  constraint.normal_force: -0.489053
  constraint.friction+: 5.6978e-08
  constraint.friction-: -0.431459
  constraint.torso: -0.793129
  constraint.reach: -0.4
  constraint.clearance: -6.34645e-10
  constraint.corner_previous_front: -0.771507
  constraint.corner_current_front: -2.41908
  constraint.clearance_mid: -2.34239
  constraint.swing_descent: -2.03458
  constraint.impact_friction+: -0.829147
  constraint.impact_friction-: -0.102521
  constraint.liftoff: -0.262705
  constraint.speed_min: -0.873387
