format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.56876731470773667
  theta_minus: 0.022867990242551095
bezier:
  degree: 5
  coefficients:
    q31: [-1.3002978813344435, -2.3729186976654346, -0.49255834394002773, 0.1325034807234079, 0.46422245123699901, -0.30665811131912557]
    q32: [-0.30665811131912557, -1.4698741815900356, 1.1438743072081274, -1.5, -1.5, -1.3002978813344435]
    q41: [0.96419479139598219, 1.0493313415036871, 0, 0, 0, 0.16018586126592221]
    q42: [0.16018586126592221, 0.3889391211738279, 1.8, 1.8, 1.8, 0.96419479139598219]
properties:
  dtheta_plus: 0
  step_length: 0.39999999999999991
  step_height: 0.20000000000000001
  step_duration: 591635.30495028629
  speed: 6.760921747792096e-07
  max_abs_torque: 438.30848148712539
  min_normal_force_mg: -0.74010637409715485
  max_friction_ratio: 111.41194730337111
  swing_clearance_mid: 0.19514676192068686
  cost_of_transport: 3.7279814075051956
  torque_cost: 56292171377.718636
  zero_dynamics_eigenvalue: 0.51165247700388439
  impact_friction_ratio: 0.05245749611098053
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.4 m, height 0.2 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:54Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5.54114e+10
  max_constraint_violation: 1325.3
  feasible: false
  evaluations: 468
  seconds: 0.137251
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.4
  settings.step_height: 0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -1.42426
  constraint.eigenvalue: -0.388348
  constraint.phase_velocity: 1325.3
  constraint.torque_q31: 7.02734
  constraint.torque_q32: 1.83914
  constraint.torque_q41: 0.780638
  constraint.torque_q42: -0.925441
  constraint.normal_force: 0.940106
  constraint.friction+: -0.388328
  constraint.friction-: 1.74805
  constraint.torso: 0.123138
  constraint.clearance: 0.244596
  constraint.corner_current_back: -4.58433
  constraint.corner_target_near: -2.92541
  constraint.clearance_mid: -2.90294
  constraint.swing_descent: -29.7178
  constraint.impact_friction+: -0.446928
  constraint.impact_friction-: -0.551699
  constraint.liftoff: -0.268534
  constraint.speed_min: 0.999997
