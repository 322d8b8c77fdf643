format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.16858212140868711
  theta_minus: 0.48935730856805226
bezier:
  degree: 5
  coefficients:
    q31: [-0.16659465688423442, 0.062432149517731655, 0.062574847039242612, 0.11951304173581699, 0.25668897089422255, 0.31932002764994832]
    q32: [0.31932002764994832, 0.19345223690034369, -0.36092540709337978, -0.86822253408052785, -0.53576130726469717, -0.16659465688423442]
    q41: [0.11907267088190683, -0.067760446761803469, 0, 5.6095498085744887e-17, 0.20489347480913581, 0.46312216176702015]
    q42: [0.46312216176702015, 0.91825041575364752, 1.8, 1.8, 1.114297294866732, 0.11907267088190683]
properties:
  dtheta_plus: 1.0770163984595134
  step_length: 0.49999999999999989
  step_height: -0.10000000000000001
  step_duration: 0.62425272070539362
  speed: 0.80095766252329581
  max_abs_torque: 24.13946160708651
  min_normal_force_mg: 0.19925214208757894
  max_friction_ratio: 0.36799583273099501
  swing_clearance_mid: 0.22514891781195709
  cost_of_transport: 0.17975561938077914
  torque_cost: 100.6952443634683
  zero_dynamics_eigenvalue: 0.37383934714106509
  impact_friction_ratio: 0.24702334591087885
  liftoff_velocity: 0.77461894890076455
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.5 m, height -0.1 m, degree 5, started from rabbit_0.50_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:25Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 100.695
  max_constraint_violation: 5.61392e-06
  feasible: true
  evaluations: 630
  seconds: 0.101225
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -4.37884e-06
  constraint.eigenvalue: -0.526161
  constraint.phase_velocity: -12.9212
  constraint.torque_q31: -0.997733
  constraint.torque_q32: -0.989994
  constraint.torque_q41: -0.998474
  constraint.torque_q42: -0.974102
  constraint.normal_force: 5.61392e-06
  constraint.friction+: -0.0317193
  constraint.friction-: -0.162598
  constraint.torso: -0.89746
  constraint.reach: -0.4
  constraint.clearance: 9.03271e-08
  constraint.corner_previous_front: -0.218864
  constraint.corner_current_front: -3.47571
  constraint.clearance_mid: -3.50298
  constraint.swing_descent: -4.10423
  constraint.impact_friction+: -0.725224
  constraint.impact_friction-: -0.245594
  constraint.liftoff: -0.351648
  constraint.speed_min: -1.66987
