format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.47414776649560619
  theta_minus: 0.30650907876139805
bezier:
  degree: 5
  coefficients:
    q31: [-1.2058201065104766, -2.3127234593137524, -0.24453950305811156, -0.40646816289434096, 0.64791919215544669, -0.0080575318439058685]
    q32: [-0.0080575318439058685, -1.1013884364802315, 0.46104770593921124, -0.15101729338600076, -1.4999999999741727, -1.2058201065104766]
    q41: [1.1058485901868551, 1.5105940155953299, 0, 0, 0, 0.27163713136772255]
    q42: [0.27163713136772255, 0.67921465152738769, 1.8, 1.8, 1.8, 1.1058485901868551]
properties:
  dtheta_plus: 0.1308553592830129
  step_length: 0.54999999999999993
  step_height: 0.14999999999999999
  step_duration: 767646.0192095337
  speed: 7.1647606609925515e-07
  max_abs_torque: 56.811259890058736
  min_normal_force_mg: 0.87044385420992798
  max_friction_ratio: 0.29316409804492277
  swing_clearance_mid: 0.35654678035259924
  cost_of_transport: 0.52289807240684394
  torque_cost: 1875906319.8598826
  zero_dynamics_eigenvalue: 0.40285174626237957
  impact_friction_ratio: 0.19255526456983457
  liftoff_velocity: 0.029214175432403851
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.55 m, height 0.15 m, degree 5, started from rabbit_0.55_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:12Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.84518e+08
  max_constraint_violation: 6.20136
  feasible: false
  evaluations: 10377
  seconds: 2.69428
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -0.569774
  constraint.eigenvalue: -0.497148
  constraint.phase_velocity: 6.20136
  constraint.torque_q31: -0.733866
  constraint.torque_q32: -0.906628
  constraint.torque_q41: -0.628642
  constraint.torque_q42: -0.981858
  constraint.normal_force: -0.627654
  constraint.friction+: -0.382821
  constraint.friction-: -0.176989
  constraint.torso: 0.000919451
  constraint.contact_pull: 0.0215206
  constraint.reach: -0.155879
  constraint.clearance: 0.0964098
  constraint.corner_current_back: -4.82206
  constraint.corner_target_near: -1.4771
  constraint.clearance_mid: -6.13094
  constraint.swing_descent: -23.0103
  constraint.touchdown_forward: -12.6468
  constraint.impact_friction+: -0.301899
  constraint.impact_friction-: -0.680062
  constraint.liftoff: -0.152689
  constraint.speed_min: 0.999991
