format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.52093980093194425
  theta_minus: 0.09212713986878121
bezier:
  degree: 5
  coefficients:
    q31: [-1.720939795483281, -4.3191230738474484, -0.24094279506152735, -1.5, 0.88506410236006738, -0.75356294133808399]
    q32: [-0.75356294133808399, -3.5091041513151824, 1.4999999999360523, -1.4074015928662924, -1.5, -1.720939795483281]
    q41: [1.1999999998872368, 1.5685846027338757, 0, 0.16673890790571558, 2.2437205374897795e-09, 0.49138017319829369]
    q42: [0.49138017319829369, 1.2142296780498372, 1.8, 1.8, 1.7999999999896428, 1.1999999998872368]
properties:
  dtheta_plus: 0
  step_length: 0.40000000000000008
  step_height: 0.20000000000000001
  step_duration: 613066.94080072723
  speed: 6.5245729850896833e-07
  max_abs_torque: 1185.0985799218424
  min_normal_force_mg: -4.0597474758440626
  max_friction_ratio: 45.294152341759698
  swing_clearance_mid: 0.37671405161443361
  cost_of_transport: 6.7401324634701218
  torque_cost: 208917706013.66187
  zero_dynamics_eigenvalue: 0.36336169820638492
  impact_friction_ratio: 0.29882513116217457
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.4 m, height 0.2 m, degree 5, started from rabbit_0.40_+0.15.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:29Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2.06035e+11
  max_constraint_violation: 4068.5
  feasible: false
  evaluations: 603
  seconds: 0.216553
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: 0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -0.654617
  constraint.eigenvalue: -0.536638
  constraint.phase_velocity: 4068.5
  constraint.torque_q31: 57.9884
  constraint.torque_q32: 12.4963
  constraint.torque_q41: 10.0029
  constraint.torque_q42: -0.60211
  constraint.normal_force: 3.81871
  constraint.friction+: -0.368684
  constraint.friction-: 5.62629
  constraint.clearance: 0.110502
  constraint.corner_current_back: -4.86131
  constraint.corner_target_near: -2.43322
  constraint.clearance_mid: -6.53428
  constraint.swing_descent: -39.8387
  constraint.impact_friction+: -0.192753
  constraint.impact_friction-: -0.765383
  constraint.liftoff: -0.247032
