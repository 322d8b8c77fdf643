format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.42826717419879995
  theta_minus: 0.44297683325649728
bezier:
  degree: 5
  coefficients:
    q31: [-1.1116492522855634, -2.0811469876897757, -0.16974211262918881, 0.58019499317023238, 0.42680151192424476, 0.13903708335019455]
    q32: [0.13903708335019455, -0.67128442353959161, -0.18743772994458874, -1.3812905623252798, -1.3816978693245952, -1.1116492522855634]
    q41: [0.78266547422414134, 1.2437975877951568, 0, 0.095911406690470741, 6.1596235924332721e-18, 0.023780817863219804]
    q42: [0.023780817863219804, 0.17537100592954646, 1.7942165252720448, 1.7830471221739184, 1.6797673060859275, 0.78266547422414134]
properties:
  dtheta_plus: 0.67205535124588822
  step_length: 0.65000000000000013
  step_height: 0.050000000000000003
  step_duration: 1.2544917504224087
  speed: 0.51813812229624789
  max_abs_torque: 63.644754289446368
  min_normal_force_mg: 0.65479901402421192
  max_friction_ratio: 0.23857215401414864
  swing_clearance_mid: 0.19247603624726639
  cost_of_transport: 0.38290499058272603
  torque_cost: 2612.0523135838293
  zero_dynamics_eigenvalue: 0.38034885916697447
  impact_friction_ratio: 0.059630448205602253
  liftoff_velocity: 0.19833330113841263
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.65 m, height 0.05 m, degree 5, started from rabbit_0.60_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:45Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2612.04
  max_constraint_violation: 8.20876e-06
  feasible: true
  evaluations: 2482
  seconds: 0.625374
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: 0.05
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
  constraint.periodicity: -8.20876e-06
  constraint.eigenvalue: -0.519651
  constraint.phase_velocity: -4.06784
  constraint.torque_q31: -0.820634
  constraint.torque_q32: -0.989291
  constraint.torque_q41: -0.954313
  constraint.torque_q42: -0.998186
  constraint.normal_force: -0.454798
  constraint.friction+: -0.218778
  constraint.friction-: -0.281364
  constraint.torso: 2.44803e-06
  constraint.contact_pull: -0.0311289
  constraint.reach: -0.4
  constraint.clearance: -5.90937e-07
  constraint.corner_current_back: -3.02731
  constraint.corner_target_near: -2.29235
  constraint.clearance_mid: -2.84952
  constraint.swing_descent: -14.3675
  constraint.touchdown_forward: -1.65934e-06
  constraint.impact_friction+: -0.558638
  constraint.impact_friction-: -0.439589
  constraint.liftoff: -0.170748
  constraint.speed_min: -0.727262
