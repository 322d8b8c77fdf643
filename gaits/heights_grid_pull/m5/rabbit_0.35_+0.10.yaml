format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.28667678193491664
  theta_minus: 0.19485852724005673
bezier:
  degree: 5
  coefficients:
    q31: [-1.1126514455203331, -1.7711230235243902, -0.54684652476117401, -0.03660271851056153, 0.20328403148939533, -0.31259915443483433]
    q32: [-0.31259915443483433, -1.1302298719319548, 1.0224959168737249, -1.5, -1.4228150023402961, -1.1126514455203331]
    q41: [1.0127797037573201, 1.2028770805812858, 0, 0, 4.5121048053542554e-20, 0.3757457399362692]
    q42: [0.3757457399362692, 0.88283936319408007, 1.8, 1.8, 1.8, 1.0127797037573201]
properties:
  dtheta_plus: 0.34254807686426514
  step_length: 0.35000000000000003
  step_height: 0.10000000000000001
  step_duration: 1.1666653482509517
  speed: 0.30000033902156698
  max_abs_torque: 84.874223751829106
  min_normal_force_mg: 0.83616109467036859
  max_friction_ratio: 0.27730696622631901
  swing_clearance_mid: 0.30465860908632592
  cost_of_transport: 0.85804382762790332
  torque_cost: 7384.1205382903217
  zero_dynamics_eigenvalue: 0.5065108639202589
  impact_friction_ratio: 0.2590371228554233
  liftoff_velocity: 0.12590575001227994
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.35 m, height 0.1 m, degree 5, started from rabbit_0.35_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:48Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 7384.12
  max_constraint_violation: 1.80023e-07
  feasible: true
  evaluations: 4488
  seconds: 1.17996
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.1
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
  constraint.periodicity: 7.05242e-08
  constraint.eigenvalue: -0.393489
  constraint.phase_velocity: -1.75182
  constraint.torque_q31: -0.863967
  constraint.torque_q32: -0.912471
  constraint.torque_q41: -0.679839
  constraint.torque_q42: -0.985709
  constraint.normal_force: -0.636161
  constraint.friction+: -0.387301
  constraint.friction-: -0.31225
  constraint.torso: -5.78242e-08
  constraint.contact_pull: -0.301429
  constraint.reach: -5.02303e-06
  constraint.clearance: 1.80023e-07
  constraint.corner_current_back: -4.79589
  constraint.corner_target_near: -2.32855
  constraint.clearance_mid: -5.09317
  constraint.swing_descent: -25.5944
  constraint.touchdown_forward: -12.1209
  constraint.impact_friction+: -0.233264
  constraint.impact_friction-: -0.734785
  constraint.liftoff: -0.260481
  constraint.speed_min: -5.00804e-07
