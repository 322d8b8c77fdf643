format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.38110959459009153
  theta_minus: 0.26179370193439128
bezier:
  degree: 5
  coefficients:
    q31: [-1.2731947625383686, -2.0003996504340118, -0.75278237953491867, -0.20533537437868954, 0.40733902788253096, -0.19009601589006192]
    q32: [-0.19009601589006192, -0.97601769214616096, 1.5, -0.83468125296646445, -1.4817077541802561, -1.2731947625383686]
    q41: [1.2, 1.4600798275301434, 2.1517914916009798e-12, 1.7999999999919098, 0, 0.31960909975235202]
    q42: [0.31960909975235202, 0.69868851780462449, 1.8, 1.7999999999966809, 1.7999999999962586, 1.2]
properties:
  dtheta_plus: 0.44163085512414862
  step_length: 0.44999999999999984
  step_height: 0.14999999999999999
  step_duration: 455390.46320373775
  speed: 9.8816298618593105e-07
  max_abs_torque: 99.4664478726326
  min_normal_force_mg: 0.54667990362559671
  max_friction_ratio: 0.53702497303480878
  swing_clearance_mid: 0.2860869979111223
  cost_of_transport: 1.0393722319341077
  torque_cost: 5081798412.1841249
  zero_dynamics_eigenvalue: 0.41865729326332324
  impact_friction_ratio: 0.29374649420571569
  liftoff_velocity: 0.092053482924142227
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.45 m, height 0.15 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:00Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 16079
  max_constraint_violation: 0.39355
  feasible: false
  evaluations: 1603
  seconds: 0.292422
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.45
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
  constraint.periodicity: -0.246769
  constraint.eigenvalue: -0.481343
  constraint.phase_velocity: 0.39355
  constraint.torque_q31: -0.439306
  constraint.torque_q32: -0.609338
  constraint.torque_q41: -0.211718
  constraint.torque_q42: -0.945784
  constraint.normal_force: -0.253253
  constraint.friction+: 0.0357271
  constraint.friction-: 0.0146916
  constraint.torso: 0.00734766
  constraint.reach: 7.20061e-09
  constraint.clearance: 0.0261709
  constraint.corner_current_back: -3.82445
  constraint.corner_target_near: -1.96797
  constraint.clearance_mid: -4.72174
  constraint.swing_descent: -21.4226
  constraint.impact_friction+: -0.197892
  constraint.impact_friction-: -0.761569
  constraint.liftoff: -0.170029
  constraint.speed_min: -0.0377293
