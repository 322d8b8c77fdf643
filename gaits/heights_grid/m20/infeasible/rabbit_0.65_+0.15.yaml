format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.57531016997672679
  theta_minus: 0.32643871103169592
bezier:
  degree: 5
  coefficients:
    q31: [-1.4989373289041317, -2.058625008561477, -0.6085883578286464, 0.44850255308159737, -0.47918771841966556, -0.19838935380411277]
    q32: [-0.19838935380411277, 0.071629702129660244, 1.2829778676327501, -1.4999999999946105, -1.5, -1.4989373289041317]
    q41: [0.88139147153396569, 1.5891625296585885, 0, 0, 0.70857642426074852, 0.083793283350773337]
    q42: [0.083793283350773337, -0.78475476974817027, 1.8, 1.8, 1.2621791828539484, 0.88139147153396569]
properties:
  dtheta_plus: 0.56075874017777927
  step_length: 0.65000000000000002
  step_height: 0.14999999999999999
  step_duration: 752960.87935171812
  speed: 8.6325866034319734e-07
  max_abs_torque: 79.450028374262672
  min_normal_force_mg: 1.0933134530960134
  max_friction_ratio: 0.43357414033232572
  swing_clearance_mid: 0.19081474076667049
  cost_of_transport: 0.61539580918123549
  torque_cost: 2993611705.7899685
  zero_dynamics_eigenvalue: 0.42573777542649599
  impact_friction_ratio: 0.4934223576021653
  liftoff_velocity: 0.03970105692552231
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.65 m, height 0.15 m, degree 5, started from rabbit_0.65_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:30Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3.62635e+08
  max_constraint_violation: 4.78694
  feasible: false
  evaluations: 1391
  seconds: 0.246076
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -0.409903
  constraint.eigenvalue: -0.474262
  constraint.phase_velocity: 4.78694
  constraint.torque_q31: 0.0119049
  constraint.torque_q32: -0.588884
  constraint.torque_q41: -0.063239
  constraint.torque_q42: -0.909156
  constraint.normal_force: -0.644738
  constraint.friction+: -0.0708196
  constraint.friction-: 0.13015
  constraint.torso: 5.06473e-05
  constraint.reach: -0.4
  constraint.clearance: 0.102533
  constraint.corner_current_back: -3.0787
  constraint.corner_target_near: 0.0509809
  constraint.clearance_mid: -2.81629
  constraint.swing_descent: -4.52964
  constraint.impact_friction+: -0.890876
  constraint.impact_friction-: -0.00589866
  constraint.liftoff: -0.0491666
  constraint.speed_min: 0.999989
