format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.13758769927712394
  theta_minus: 0.54709137298629673
bezier:
  degree: 5
  coefficients:
    q31: [-0.10185711243393393, 0.11492621312960004, -0.0071102005357265713, 0.31101255762737251, 0.2541979236244804, 0.2888464110570616]
    q32: [0.2888464110570616, 0.17638605700466553, -0.59368413156460775, -0.56913896027194955, -0.42097438458762626, -0.10185711243393393]
    q41: [0.11852275415076975, -0.075365512663722836, 0, 0.030253692138221058, 0.44723941290673286, 0.70647385169562005]
    q42: [0.70647385169562005, 1.0911696990411413, 1.8, 1.8, 1.1275416254863997, 0.11852275415076975]
properties:
  dtheta_plus: 0.9966633472723907
  step_length: 0.49999999999999994
  step_height: -0.14999999999999999
  step_duration: 0.62070890231484888
  speed: 0.80553057662830096
  max_abs_torque: 28.546706136071812
  min_normal_force_mg: 0.19347447368123524
  max_friction_ratio: 0.35297844525243566
  swing_clearance_mid: 0.23243916342822374
  cost_of_transport: 0.22261522463601027
  torque_cost: 157.70504227397882
  zero_dynamics_eigenvalue: 0.30522641811256035
  impact_friction_ratio: 0.21650809086530451
  liftoff_velocity: 0.74879710849769898
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.5 m, height -0.15 m, degree 5, started from rabbit_0.50_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:31Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 157.704
  max_constraint_violation: 6.62055e-06
  feasible: true
  evaluations: 648
  seconds: 0.102988
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.15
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
  constraint.periodicity: -6.62055e-06
  constraint.eigenvalue: -0.594774
  constraint.phase_velocity: -12.5919
  constraint.torque_q31: -0.997191
  constraint.torque_q32: -0.989328
  constraint.torque_q41: -0.975194
  constraint.torque_q42: -0.963781
  constraint.normal_force: 4.55583e-06
  constraint.friction+: -0.0631342
  constraint.friction-: -0.126965
  constraint.torso: -0.84168
  constraint.reach: -0.4
  constraint.clearance: -4.62568e-08
  constraint.corner_previous_front: -0.0766291
  constraint.corner_current_front: -3.66569
  constraint.clearance_mid: -3.64878
  constraint.swing_descent: -5.16959
  constraint.impact_friction+: -0.700283
  constraint.impact_friction-: -0.277072
  constraint.liftoff: -0.313368
  constraint.speed_min: -1.68512
