format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.40441896887421941
  theta_minus: 0.34620453124277389
bezier:
  degree: 5
  coefficients:
    q31: [-1.2259856145810319, -1.8807948835590182, -0.68297894114618285, 0.51494281761479699, 0.24059532553686316, -0.043560036403467506]
    q32: [-0.043560036403467506, -0.59936537983995142, 0.97359736521670759, -1.3865150346366193, -1.5, -1.2259856145810319]
    q41: [0.96457483030544344, 1.3268619636097303, 3.5684571625537614e-21, 2.9613065929398391e-22, 9.9261673506363321e-22, 0.1009706741843011]
    q42: [0.1009706741843011, 0.27949668952839907, 1.8, 0.92813240539158948, 1.8, 0.96457483030544344]
properties:
  dtheta_plus: 0.64609465499778518
  step_length: 0.55000000000000027
  step_height: 0.10000000000000001
  step_duration: 1.3958893151945211
  speed: 0.39401404825808573
  max_abs_torque: 103.80017830100122
  min_normal_force_mg: 0.92116548999278824
  max_friction_ratio: 0.39612649310835601
  swing_clearance_mid: 0.16694727439064633
  cost_of_transport: 0.55870680599289757
  torque_cost: 5856.2554988074617
  zero_dynamics_eigenvalue: 0.44228403565525043
  impact_friction_ratio: 0.0077438738680119931
  liftoff_velocity: 0.1123233798935388
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.55 m, height 0.1 m, degree 5, started from rabbit_0.55_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:04Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5856.25
  max_constraint_violation: 1.71894e-06
  feasible: true
  evaluations: 5710
  seconds: 0.933034
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -1.71894e-06
  constraint.eigenvalue: -0.457716
  constraint.phase_velocity: -1.25266
  constraint.torque_q31: -0.794037
  constraint.torque_q32: -0.815004
  constraint.torque_q41: -0.521133
  constraint.torque_q42: -0.973516
  constraint.normal_force: -0.721165
  constraint.friction+: -0.184958
  constraint.friction-: -0.181059
  constraint.torso: 2.58971e-12
  constraint.reach: -0.373422
  constraint.clearance: -1.322e-12
  constraint.corner_current_back: -2.72057
  constraint.corner_target_near: -2.35249
  constraint.clearance_mid: -2.33895
  constraint.swing_descent: -15.7904
  constraint.impact_friction+: -0.492241
  constraint.impact_friction-: -0.507729
  constraint.liftoff: -0.124626
  constraint.speed_min: -0.313414
