format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.42266580808877052
  theta_minus: 0.42262599900246278
bezier:
  degree: 5
  coefficients:
    q31: [-0.88534407438719287, -0.81006489839838836, -0.32950017739341231, -0.1092355447950397, -0.60821676994096519, -0.040180757633269559]
    q32: [-0.040180757633269559, 0.42694683070797418, 0.10427176368920719, -0.54664444091808451, -1.4691898125334617, -0.88534407438719287]
    q41: [0.27677304784603396, 0.49398927960121641, 1.3552527156068805e-20, 0, 0.70106445230890768, 0.27703002852065389]
    q42: [0.27703002852065389, -0.36963801477206132, 1.5210706444772122, 0.46452251744544365, 1.2873541117700458, 0.27677304784603396]
properties:
  dtheta_plus: 1.4256789288550491
  step_length: 0.64999999999999991
  step_duration: 0.98613003676464617
  speed: 0.65914227917908108
  max_abs_torque: 95.926747648692356
  min_normal_force_mg: 0.83161072369512312
  max_friction_ratio: 0.43612938498037185
  swing_clearance_mid: 0.099980833353261966
  cost_of_transport: 0.33464963405929232
  torque_cost: 1775.0661172914176
  zero_dynamics_eigenvalue: 0.61231992139725777
  impact_friction_ratio: 0.49999820844130444
  liftoff_velocity: 0.44994473549330788
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.65 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:13Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1775.06
  max_constraint_violation: 4.15888e-06
  feasible: true
  evaluations: 6290
  seconds: 0.990041
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -4.15888e-06
  constraint.eigenvalue: -0.28768
  constraint.phase_velocity: -5.77415
  constraint.torque_q31: -0.591021
  constraint.torque_q32: -0.700582
  constraint.torque_q41: -0.932522
  constraint.torque_q42: -0.881643
  constraint.normal_force: -0.631607
  constraint.friction+: -0.0531156
  constraint.friction-: -0.267779
  constraint.torso: -0.370538
  constraint.reach: -0.4
  constraint.clearance: -1.1559e-06
  constraint.clearance_mid: -0.999617
  constraint.swing_descent: -1.91046
  constraint.impact_friction+: -0.894426
  constraint.impact_friction-: -1.60242e-06
  constraint.liftoff: -0.183609
  constraint.speed_min: -1.19718
