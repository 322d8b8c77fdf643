format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.44677052838046238
  theta_minus: 0.33338958197273089
bezier:
  degree: 5
  coefficients:
    q31: [-1.1582089843946159, -1.589124078572437, -0.71334715764165935, 0.60719089997853859, -0.30660094003025196, -0.17373218844793248]
    q32: [-0.17373218844793248, -0.35673364072266034, -0.23135227678366627, -0.58630981708615248, -1.4826709545651513, -1.1582089843946159]
    q41: [0.41574239113900902, 1.0215814432579498, 1.3896634290890865e-22, 5.9358480756805266e-21, 5.4263048183478615e-21, 0.0071090199520286437]
    q42: [0.0071090199520286437, 0.12469873104444877, 1.7596619922663768, 1.6644664923226564, 0.7372404813460488, 0.41574239113900902]
properties:
  dtheta_plus: 0.85132259950267719
  step_length: 0.60000000000000009
  step_height: 0.050000000000000003
  step_duration: 1.3964713133572104
  speed: 0.4296543683074735
  max_abs_torque: 90.010492600201545
  min_normal_force_mg: 1.0656254202813109
  max_friction_ratio: 0.50000002061441884
  swing_clearance_mid: 0.1603188225585071
  cost_of_transport: 0.39502000760972256
  torque_cost: 3918.1598391079056
  zero_dynamics_eigenvalue: 0.49217134658216444
  impact_friction_ratio: 0.23834955813775618
  liftoff_velocity: 0.27097833454036435
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.6 m, height 0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:16Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3918.16
  max_constraint_violation: 1.68657e-06
  feasible: true
  evaluations: 4801
  seconds: 0.824542
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -1.1356e-06
  constraint.eigenvalue: -0.407829
  constraint.phase_velocity: -1.2119
  constraint.torque_q31: -0.639914
  constraint.torque_q32: -0.689027
  constraint.torque_q41: -0.966283
  constraint.torque_q42: -0.962286
  constraint.normal_force: -0.865625
  constraint.friction+: 2.35722e-07
  constraint.friction-: -0.293559
  constraint.torso: -0.00243983
  constraint.contact_pull: 1.68657e-06
  constraint.reach: -0.4
  constraint.clearance: 1.36002e-13
  constraint.corner_current_back: -2.50023
  constraint.corner_target_near: -0.414069
  constraint.clearance_mid: -2.20638
  constraint.swing_descent: -7.1261
  constraint.touchdown_forward: 3.20464e-13
  constraint.impact_friction+: -0.71823
  constraint.impact_friction-: -0.254521
  constraint.liftoff: -0.182215
  constraint.speed_min: -0.432198
