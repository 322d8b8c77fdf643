format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.19319894066328913
  theta_minus: 0.5259530442807665
bezier:
  degree: 5
  coefficients:
    q31: [-0.2055820125677697, 0.032509237646478173, 0.10540147494638642, 0.11848588290629723, 0.32532633179095299, 0.4226516536291437]
    q32: [0.4226516536291437, 0.30038169044569951, -0.2021853767981053, -0.88390685995881446, -0.59716345232094992, -0.2055820125677697]
    q41: [0.13091107167014868, -0.052497450641242532, 2.1184558708626068e-18, 0, 0.08481758979618241, 0.31274770916443317]
    q42: [0.31274770916443317, 0.77309123404977376, 1.8, 1.8, 1.1793248181498983, 0.13091107167014868]
properties:
  dtheta_plus: 1.1816098401485098
  step_length: 0.55000000000000004
  step_height: -0.10000000000000001
  step_duration: 0.63977235003085897
  speed: 0.85968079110244633
  max_abs_torque: 25.155308282729102
  min_normal_force_mg: 0.19999997375755402
  max_friction_ratio: 0.50004701903888527
  swing_clearance_mid: 0.22854296206448638
  cost_of_transport: 0.16220901278460129
  torque_cost: 92.186606395815303
  zero_dynamics_eigenvalue: 0.3822355633293063
  impact_friction_ratio: 0.28851619974446346
  liftoff_velocity: 0.76689076011677937
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.55 m, height -0.1 m, degree 5, started from rabbit_0.55_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:33Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 92.1866
  max_constraint_violation: 9.41585e-06
  feasible: true
  evaluations: 477
  seconds: 0.0748709
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: -0.1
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
  constraint.periodicity: 5.85391e-07
  constraint.eigenvalue: -0.517764
  constraint.phase_velocity: -15.3645
  constraint.torque_q31: -0.996952
  constraint.torque_q32: -0.995779
  constraint.torque_q41: -0.999353
  constraint.torque_q42: -0.971876
  constraint.normal_force: -2.59479e-07
  constraint.friction+: 9.41585e-06
  constraint.friction-: -0.20001
  constraint.torso: -0.911546
  constraint.reach: -0.4
  constraint.clearance: 8.22251e-07
  constraint.corner_previous_front: -0.259545
  constraint.corner_current_front: -3.47814
  constraint.clearance_mid: -3.57086
  constraint.swing_descent: -3.56053
  constraint.impact_friction+: -0.757614
  constraint.impact_friction-: -0.203196
  constraint.liftoff: -0.332546
  constraint.speed_min: -1.8656
