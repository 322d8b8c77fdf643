format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.1692808368930192
  theta_minus: 0.48927271469423117
bezier:
  degree: 5
  coefficients:
    q31: [-0.18768665601703038, 0.041085317275874084, 0.13581368386734854, 0.16523708669880213, 0.25876057447926643, 0.30611845758344391]
    q32: [0.30611845758344391, 0.20171903854041218, -0.21943011250361377, -0.80213980368737159, -0.50252819513853275, -0.18768665601703038]
    q41: [0.14254597999182467, -0.03861897681179316, 3.6498279120273378e-17, 0, 0.21761954010564608, 0.47204285596537676]
    q42: [0.47204285596537676, 0.88682175040884781, 1.8, 1.8, 1.0428755754903456, 0.14254597999182467]
properties:
  dtheta_plus: 1.1132347707197525
  step_length: 0.5
  step_height: -0.10000000000000001
  step_duration: 0.61400616279046316
  speed: 0.81432407409016661
  max_abs_torque: 18.142739876186965
  min_normal_force_mg: 0.19366334999851084
  max_friction_ratio: 0.50004824589104735
  swing_clearance_mid: 0.22643460287228417
  cost_of_transport: 0.14085818087763033
  torque_cost: 74.726128041443715
  zero_dynamics_eigenvalue: 0.36595053148274137
  impact_friction_ratio: 0.2825305310098396
  liftoff_velocity: 0.78028979952577826
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.5 m, height -0.1 m, degree 5, started from rabbit_0.50_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:22Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 74.7261
  max_constraint_violation: 9.65513e-06
  feasible: true
  evaluations: 563
  seconds: 0.0904556
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.1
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
  constraint.periodicity: 4.70717e-07
  constraint.eigenvalue: -0.534049
  constraint.phase_velocity: -14.3783
  constraint.torque_q31: -0.997675
  constraint.torque_q32: -0.992528
  constraint.torque_q41: -0.999247
  constraint.torque_q42: -0.985371
  constraint.normal_force: 3.46665e-06
  constraint.friction+: 9.65513e-06
  constraint.friction-: -0.175202
  constraint.torso: -0.91043
  constraint.reach: -0.4
  constraint.clearance: 3.2795e-07
  constraint.corner_previous_front: -0.269687
  constraint.corner_current_front: -3.31808
  constraint.clearance_mid: -3.52869
  constraint.swing_descent: -4.35105
  constraint.impact_friction+: -0.753052
  constraint.impact_friction-: -0.209277
  constraint.liftoff: -0.358577
  constraint.speed_min: -1.71441
