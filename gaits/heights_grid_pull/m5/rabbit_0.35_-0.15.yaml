format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.19583622644613904
  theta_minus: 0.29997872288380273
bezier:
  degree: 5
  coefficients:
    q31: [-0.19894049781756062, -0.19519508252680814, -0.0043291562616377954, 0.34967535001061029, -0.13614946197703137, -0.20305883633804361]
    q32: [-0.20305883633804361, -0.38477188346200386, -0.84300987559363982, -0.71286188782669058, -0.47054845204949197, -0.19894049781756062]
    q41: [0.20013342429915021, -0.067298674737092889, 0, 0.4788509894472468, 0.99929786352939542, 1.2]
    q42: [1.2, 1.2955981858368801, 1.673383865075845, 1.7614164097772143, 0.73816285537349202, 0.20013342429915021]
properties:
  dtheta_plus: 0.47308560804279409
  step_length: 0.35000000000000003
  step_height: -0.14999999999999999
  step_duration: 1.1666551968594912
  speed: 0.30000294940798444
  max_abs_torque: 73.281548245285308
  min_normal_force_mg: 0.90361639022318563
  max_friction_ratio: 0.34514784438363955
  swing_clearance_mid: 0.18641812799248897
  cost_of_transport: 0.60719252166273519
  torque_cost: 4020.4604104787863
  zero_dynamics_eigenvalue: 0.47593526363570438
  impact_friction_ratio: 0.10298105464383993
  liftoff_velocity: 0.31032670863727668
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.35 m, height -0.15 m, degree 5, started from rabbit_0.35_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 4020.46
  max_constraint_violation: 3.09105e-06
  feasible: true
  evaluations: 3231
  seconds: 0.790133
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.15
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
  constraint.periodicity: 1.07148e-06
  constraint.eigenvalue: -0.424065
  constraint.phase_velocity: -0.632922
  constraint.torque_q31: -0.945242
  constraint.torque_q32: -0.987389
  constraint.torque_q41: -0.764027
  constraint.torque_q42: -0.998464
  constraint.normal_force: -0.704099
  constraint.friction+: -0.148857
  constraint.friction-: -0.48874
  constraint.torso: -0.6312
  constraint.contact_pull: 2.07818e-06
  constraint.reach: -0.4
  constraint.clearance: -2.11736e-07
  constraint.corner_previous_front: -3.93943e-07
  constraint.corner_current_front: -3.5883
  constraint.clearance_mid: -2.72836
  constraint.swing_descent: -8.51194
  constraint.touchdown_forward: 3.09105e-06
  constraint.impact_friction+: -0.599809
  constraint.impact_friction-: -0.39493
  constraint.liftoff: -0.253471
  constraint.speed_min: -3.34541e-06
