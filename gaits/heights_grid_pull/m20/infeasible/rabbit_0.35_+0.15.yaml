format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.43856816218964195
  theta_minus: 0.065735808293273607
bezier:
  degree: 5
  coefficients:
    q31: [-1.1684229587419881, -2.0664905881999331, -0.17921710095281798, -0.21593440540545325, 0.26676778562663989, -0.34115911145199318]
    q32: [-0.34115911145199318, -1.3834032789614124, 1.4999994807190051, -1.4999996813629113, -1.4999999999999947, -1.1684229587419881]
    q41: [0.99833942389354324, 1.2185283157713713, 2.7684451953113864e-14, 2.6869999281142753e-14, 0, 0.35241967027938442]
    q42: [0.35241967027938442, 0.86649140677161096, 1.8, 1.8, 1.8, 0.99833942389354324]
properties:
  dtheta_plus: 0
  step_length: 0.35000000000000003
  step_height: 0.14999999999999999
  step_duration: 504303.97048291337
  speed: 6.9402586631401233e-07
  max_abs_torque: 70.104433303213142
  min_normal_force_mg: 0.64374599722082759
  max_friction_ratio: 0.50314179953783078
  swing_clearance_mid: 0.27318413147969633
  cost_of_transport: 1.2576499895828692
  torque_cost: 4752623619.3459988
  zero_dynamics_eigenvalue: 0.53307389949449224
  impact_friction_ratio: 0.15379696437326551
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.35 m, height 0.15 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:59Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3.08401e+09
  max_constraint_violation: 63.6108
  feasible: false
  evaluations: 700
  seconds: 0.15442
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.35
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
  constraint.periodicity: -1.05001
  constraint.eigenvalue: -0.366926
  constraint.phase_velocity: 63.6108
  constraint.torque_q31: -0.742318
  constraint.torque_q32: -0.857043
  constraint.torque_q41: -0.646701
  constraint.torque_q42: -0.990616
  constraint.normal_force: -0.446533
  constraint.friction+: -0.500465
  constraint.friction-: 0.000137452
  constraint.torso: -0.108107
  constraint.contact_pull: -0.646533
  constraint.reach: 1.48875e-06
  constraint.clearance: 0.141892
  constraint.corner_current_back: -4.72374
  constraint.corner_target_near: -2.26213
  constraint.clearance_mid: -4.46368
  constraint.swing_descent: -29.4422
  constraint.touchdown_forward: -15.051
  constraint.impact_friction+: -0.34218
  constraint.impact_friction-: -0.646199
  constraint.liftoff: -0.222039
  constraint.speed_min: 0.999997
