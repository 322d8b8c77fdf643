format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.35514184734850773
  theta_minus: 0.15530492345707941
bezier:
  degree: 5
  coefficients:
    q31: [-1.2694513186306575, -1.9414739785853787, -0.8138236616476846, -0.63697734201628653, 0.16370079077362934, -0.39172188459557161]
    q32: [-0.39172188459557161, -1.2007556950176619, 1.5, -1.4935992801180935, -1.5, -1.2694513186306575]
    q41: [1.2000012, 1.5066228366650121, 0, 1.7999999964737901, 1.1069090088966504e-11, 0.46543587354100224]
    q42: [0.46543587354100224, 1.0740877706118952, 1.7999999999934611, 1.7999999999930569, 1.8, 1.2000012]
properties:
  dtheta_plus: 0.20028390688237449
  step_length: 0.34999999999999987
  step_height: 0.14999999999999999
  step_duration: 466208.3560684463
  speed: 7.5073729469708317e-07
  max_abs_torque: 78.760071622571473
  min_normal_force_mg: 0.70783955464276793
  max_friction_ratio: 0.46197909071458826
  swing_clearance_mid: 0.27120521794591457
  cost_of_transport: 1.0382042245138083
  torque_cost: 4748677806.6965933
  zero_dynamics_eigenvalue: 0.40990079518568334
  impact_friction_ratio: 0.27155325539862551
  liftoff_velocity: 0.054849843568230666
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.35 m, height 0.15 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:57Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 18354.7
  max_constraint_violation: 0.484387
  feasible: false
  evaluations: 1114
  seconds: 0.198145
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.15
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
  constraint.periodicity: -0.484387
  constraint.eigenvalue: -0.490099
  constraint.phase_velocity: -0.00676861
  constraint.torque_q31: -0.407364
  constraint.torque_q32: -0.562761
  constraint.torque_q41: -0.111152
  constraint.torque_q42: -0.938971
  constraint.normal_force: -0.226366
  constraint.friction+: 0.00736219
  constraint.friction-: 0.0284249
  constraint.torso: 0.00865338
  constraint.reach: 1.1875e-06
  constraint.clearance: 0.0629136
  constraint.corner_current_back: -3.89131
  constraint.corner_target_near: -1.93459
  constraint.clearance_mid: -4.4241
  constraint.swing_descent: -24.7963
  constraint.impact_friction+: -0.220463
  constraint.impact_friction-: -0.744588
  constraint.liftoff: -0.197539
  constraint.speed_min: 0.0752584
