format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.23522636780401937
  theta_minus: 0.37081267299203424
bezier:
  degree: 5
  coefficients:
    q31: [-0.17287142113538542, -0.14175732571393512, -0.22808481860273833, 0.56045255508155856, -0.011096414865050301, 0.017047539995120709]
    q32: [0.017047539995120709, -0.031081929896901318, -0.78978332133298501, -0.29821634000078595, -0.28683434208558173, -0.17287142113538542]
    q41: [0.026790881908409812, 0.0090124222609099872, 0, 0.081565222926645392, 0.69818987001084842, 0.8590310412395048]
    q42: [0.8590310412395048, 0.95906667559579883, 1.5338540337611779, 0.77453349564037521, 0, 0.026790881908409812]
properties:
  dtheta_plus: 0.73446257715936769
  step_length: 0.45000000000000012
  step_height: -0.10000000000000001
  step_duration: 1.3850449484487255
  speed: 0.32489920309373926
  max_abs_torque: 57.919010267799933
  min_normal_force_mg: 0.98451002677861155
  max_friction_ratio: 0.50000652890977959
  swing_clearance_mid: 0.075365899018087656
  cost_of_transport: 0.28938888255010842
  torque_cost: 2191.0726299783623
  zero_dynamics_eigenvalue: 0.50920907986117037
  impact_friction_ratio: 0.18210875782262823
  liftoff_velocity: 0.39269849145124258
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 10 kg) (step 0.45 m, height -0.1 m, degree 5, started from rabbit_0.45_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:13Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2191.07
  max_constraint_violation: 6.87409e-06
  feasible: true
  evaluations: 1853
  seconds: 0.450976
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: 3.21409e-07
  constraint.eigenvalue: -0.390791
  constraint.phase_velocity: -2.36809e-05
  constraint.torque_q31: -0.932745
  constraint.torque_q32: -0.98468
  constraint.torque_q41: -0.850971
  constraint.torque_q42: -0.987164
  constraint.normal_force: -0.786246
  constraint.friction+: 6.87409e-06
  constraint.friction-: -0.439131
  constraint.torso: -0.734798
  constraint.contact_pull: 3.14352e-07
  constraint.reach: -0.260309
  constraint.clearance: 1.40312e-06
  constraint.corner_previous_front: -3.3324e-08
  constraint.corner_current_front: -1.33527
  constraint.clearance_mid: -0.507318
  constraint.swing_descent: -5.83771
  constraint.touchdown_forward: -3.00991
  constraint.impact_friction+: -0.671072
  constraint.impact_friction-: -0.312748
  constraint.liftoff: -0.2746
  constraint.speed_min: -0.0829934
