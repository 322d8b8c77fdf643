format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.094164700528390544
  theta_minus: 0.4029998448672274
bezier:
  degree: 5
  coefficients:
    q31: [-0.054319176398556365, 0.15934896806511056, -0.047380202447744074, 0.18106831237360899, 0.055650608171329233, 0.0032864554620227332]
    q32: [0.0032864554620227332, -0.11448907497201394, -0.82669795268116164, -0.52433649983136243, -0.30717910322329789, -0.054319176398556365]
    q41: [0.12627524532921866, -0.12949368773780498, 3.2393980974352666e-18, 0.25783058587641539, 0.6970066225123196, 1.0053930723992963]
    q42: [1.0053930723992963, 1.3704910576056004, 1.8, 1.8, 0.95619255363542555, 0.12627524532921866]
properties:
  dtheta_plus: 0.67528456206220211
  step_length: 0.34999999999999992
  step_height: -0.14999999999999999
  step_duration: 0.63612665297152771
  speed: 0.55020489766471947
  max_abs_torque: 15.378887172893524
  min_normal_force_mg: 0.19940476370591456
  max_friction_ratio: 0.22653361287208396
  swing_clearance_mid: 0.22563825731472495
  cost_of_transport: 0.30142167537080677
  torque_cost: 208.65884754473154
  zero_dynamics_eigenvalue: 0.27151975854806354
  impact_friction_ratio: 0.15265452059719131
  liftoff_velocity: 0.68032682820684653
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.35 m, height -0.15 m, degree 5, started from rabbit_0.35_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:13:57Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 208.659
  max_constraint_violation: 2.1943e-06
  feasible: true
  evaluations: 833
  seconds: 0.136431
  nlopt_status: 3
  settings.step_length: 0.35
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
  constraint.periodicity: 3.28422e-07
  constraint.eigenvalue: -0.62848
  constraint.phase_velocity: -4.71207
  constraint.torque_q31: -0.997069
  constraint.torque_q32: -0.991084
  constraint.torque_q41: -0.993363
  constraint.torque_q42: -0.989513
  constraint.normal_force: 2.1943e-06
  constraint.friction+: -0.0875439
  constraint.friction-: -0.10151
  constraint.torso: -0.828361
  constraint.reach: -0.4
  constraint.clearance: -1.1019e-09
  constraint.corner_previous_front: -0.135928
  constraint.corner_current_front: -3.39507
  constraint.clearance_mid: -3.51277
  constraint.swing_descent: -8.10273
  constraint.impact_friction+: -0.64518
  constraint.impact_friction-: -0.343368
  constraint.liftoff: -0.362363
  constraint.speed_min: -0.834016
