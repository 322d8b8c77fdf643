format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.35251656951736549
  theta_minus: 0.25605137065989653
bezier:
  degree: 5
  coefficients:
    q31: [-1.1276431421165909, -1.6884454154991677, -0.79710826045166472, 0.32728347132812619, 0.19941713445062548, -0.10678675712496896]
    q32: [-0.10678675712496896, -0.66112170497324452, 1.4850983233402473, -1.4950719747068879, -1.5, -1.1276431421165909]
    q41: [0.91813635166849739, 1.0991049474501928, 6.3117189460246224e-20, 0, 0, 0.093559462039777469]
    q42: [0.093559462039777469, 0.24743276861087224, 1.8, 1.1505621923163469, 1.8, 0.91813635166849739]
properties:
  dtheta_plus: 0.4865803968826663
  step_length: 0.45000000000000012
  step_height: 0.10000000000000001
  step_duration: 1.4820393104956935
  speed: 0.30363567066887714
  max_abs_torque: 115.28631811071844
  min_normal_force_mg: 1.3055236409071966
  max_friction_ratio: 0.35522418238112707
  swing_clearance_mid: 0.23854377850086281
  cost_of_transport: 0.68647384185745186
  torque_cost: 8973.8734386124779
  zero_dynamics_eigenvalue: 0.54840560922579895
  impact_friction_ratio: 0.11255452945413502
  liftoff_velocity: 0.10401802048259848
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.45 m, height 0.1 m, degree 5, started from rabbit_0.45_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:22Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 8973.87
  max_constraint_violation: 3.68786e-06
  feasible: true
  evaluations: 3663
  seconds: 0.592629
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
  constraint.periodicity: -3.68786e-06
  constraint.eigenvalue: -0.351594
  constraint.phase_velocity: -0.519956
  constraint.torque_q31: -0.77032
  constraint.torque_q32: -0.764442
  constraint.torque_q41: -0.409287
  constraint.torque_q42: -0.967356
  constraint.normal_force: -1.10552
  constraint.friction+: -0.399633
  constraint.friction-: -0.289676
  constraint.torso: 5.02753e-09
  constraint.reach: -1.25963e-09
  constraint.clearance: -8.40361e-10
  constraint.corner_current_back: -3.27947
  constraint.corner_target_near: -2.41091
  constraint.clearance_mid: -3.77088
  constraint.swing_descent: -19.5741
  constraint.impact_friction+: -0.385014
  constraint.impact_friction-: -0.608711
  constraint.liftoff: -0.163493
  constraint.speed_min: -0.0122165
