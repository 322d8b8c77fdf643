format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.3108658102586026
  theta_minus: 0.58611248750338163
bezier:
  degree: 5
  coefficients:
    q31: [-0.16489337955405792, -2.3141024435349209, 1.4536640255373985, 0.5424214813722481, 0.87871001990743403, 0.36699149718509128]
    q32: [0.36699149718509128, -2.0928954996586335, 1.0444543217947779, -0.54435025485767796, 0.17760968014968109, -0.16489337955405792]
    q41: [0.092866851383653998, 0.13936725224548485, 8.8673761665684567e-22, 0.44940596678943495, 0.57549265812925654, 0.823053693429324]
    q42: [0.823053693429324, 1.3683458726572133, 1.7502207844276887, 1.618834776885232, 0.30884278087427613, 0.092866851383653998]
properties:
  dtheta_plus: 0.35411511737278756
  step_length: 0.65000000000000002
  step_height: -0.14999999999999999
  step_duration: 1.6603591327209937
  speed: 0.39148156997503375
  max_abs_torque: 72.24849432676254
  min_normal_force_mg: 0.77126781299674907
  max_friction_ratio: 0.15770389169528579
  swing_clearance_mid: 0.16346225667710029
  cost_of_transport: 0.46606750515574069
  torque_cost: 3632.8936010436687
  zero_dynamics_eigenvalue: 0.51459145530018591
  impact_friction_ratio: 0.25389500606733606
  liftoff_velocity: 0.32297207868717648
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.65 m, height -0.15 m, degree 5, started from rabbit_0.60_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:50Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3632.89
  max_constraint_violation: 4.20877e-06
  feasible: true
  evaluations: 5904
  seconds: 1.71018
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -1.9138e-06
  constraint.eigenvalue: -0.385409
  constraint.phase_velocity: -1.67141
  constraint.torque_q31: -0.769045
  constraint.torque_q32: -0.989177
  constraint.torque_q41: -0.788373
  constraint.torque_q42: -0.99471
  constraint.normal_force: -0.571268
  constraint.friction+: -0.298854
  constraint.friction-: -0.270603
  constraint.torso: -5.09481e-12
  constraint.contact_pull: 4.20877e-06
  constraint.reach: -0.4
  constraint.clearance: -0.107929
  constraint.corner_previous_front: -0.177541
  constraint.corner_current_front: -2.89735
  constraint.clearance_mid: -2.26925
  constraint.swing_descent: -6.69996
  constraint.touchdown_forward: 2.73059e-12
  constraint.impact_friction+: -0.730711
  constraint.impact_friction-: -0.238537
  constraint.liftoff: -0.240394
  constraint.speed_min: -0.305384
