format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.3451162196774572
  theta_minus: 0.26795693285486133
bezier:
  degree: 5
  coefficients:
    q31: [-1.1446955602470767, -1.7005039255606413, -0.87899954958037818, 0.60595450619239111, 0.2122894915639443, -0.16217970412288421]
    q32: [-0.16217970412288421, -0.78473583931600499, 0.66013873469093409, -1.5, -1.49698450441206, -1.1446955602470767]
    q41: [0.96773251409463956, 1.1631587504710073, 3.4873934625235647e-21, 2.1275085354863872e-21, 0, 0.22884710691089155]
    q42: [0.22884710691089155, 0.54465543528896787, 1.8, 1.8, 1.8, 0.96773251409463956]
properties:
  dtheta_plus: 0.53811202498251787
  step_length: 0.44999999999999984
  step_height: 0.10000000000000001
  step_duration: 1.3725936466027508
  speed: 0.32784648327185256
  max_abs_torque: 98.204799102249723
  min_normal_force_mg: 0.81518399182966139
  max_friction_ratio: 0.38195173248338687
  swing_clearance_mid: 0.24559009268112758
  cost_of_transport: 0.59151237618724761
  torque_cost: 5133.3267554803233
  zero_dynamics_eigenvalue: 0.47766695517649366
  impact_friction_ratio: 0.1450691834505495
  liftoff_velocity: 0.14694922306160138
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.45 m, height 0.1 m, degree 5, started from rabbit_0.45_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:20Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5133.33
  max_constraint_violation: 2.19829e-06
  feasible: true
  evaluations: 4860
  seconds: 0.790288
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: 0.1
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
  constraint.periodicity: 5.23182e-07
  constraint.eigenvalue: -0.422333
  constraint.phase_velocity: -1.07929
  constraint.torque_q31: -0.870084
  constraint.torque_q32: -0.813927
  constraint.torque_q41: -0.57137
  constraint.torque_q42: -0.972928
  constraint.normal_force: -0.615184
  constraint.friction+: -0.27419
  constraint.friction-: -0.179101
  constraint.torso: 2.19829e-06
  constraint.reach: 1.45417e-11
  constraint.clearance: -2.90385e-08
  constraint.corner_current_back: -4.48799
  constraint.corner_target_near: -3.01384
  constraint.clearance_mid: -3.9118
  constraint.swing_descent: -20.0414
  constraint.impact_friction+: -0.351254
  constraint.impact_friction-: -0.638387
  constraint.liftoff: -0.204656
  constraint.speed_min: -0.0928097
