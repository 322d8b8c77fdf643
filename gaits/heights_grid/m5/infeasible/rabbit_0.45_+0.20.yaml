format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.58730714158832975
  theta_minus: 0.075067614978558572
bezier:
  degree: 5
  coefficients:
    q31: [-1.2326585835429609, -2.7173254665484037, -0.46402561520693325, 0.55000668568004307, 0.66923751000116249, -0.24233433224410436]
    q32: [-0.24233433224410436, -1.8787845628718161, -0.057718623712771276, -1.2447922664243003, -1.4999999999986253, -1.2326585835429609]
    q41: [0.98317622503296243, 1.2040524478125951, 2.5913618581681341e-12, 0.2392762541654492, 1.6834766731549855e-12, 0.32727723556902572]
    q42: [0.32727723556902572, 0.83646444114869434, 1.8, 1.8, 1.8, 0.98317622503296243]
properties:
  dtheta_plus: 0.44177146566304476
  step_length: 0.45000000000000012
  step_height: 0.20000000000000001
  step_duration: 117020.11700533725
  speed: 3.8454926513146096e-06
  max_abs_torque: 127569241.40412787
  min_normal_force_mg: -409595.69544544065
  max_friction_ratio: 181.1587306868833
  swing_clearance_mid: 0.22039593718348494
  cost_of_transport: 136616.08068461821
  torque_cost: 33859479869323.941
  zero_dynamics_eigenvalue: 124415.85602584889
  impact_friction_ratio: 0.073698393016179586
  liftoff_velocity: 0.19186029135627891
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.45 m, height 0.2 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:27Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5.89144e+19
  max_constraint_violation: 2.21514e+15
  feasible: false
  evaluations: 900
  seconds: 0.272997
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -62102
  constraint.eigenvalue: 124415
  constraint.phase_velocity: 4.04364e+08
  constraint.torque_q31: 2.21514e+15
  constraint.torque_q32: 7.55336e+14
  constraint.torque_q41: 4.43766e+14
  constraint.torque_q42: 3.47654e+13
  constraint.normal_force: 3.93447e+06
  constraint.friction+: 1.16239e+07
  constraint.friction-: 3.39426e+06
  constraint.torso: 0.200558
  constraint.clearance: 0.164933
  constraint.corner_current_back: -4.293
  constraint.corner_target_near: -4.56469
  constraint.clearance_mid: -3.40792
  constraint.swing_descent: -32.699
  constraint.impact_friction+: -0.425149
  constraint.impact_friction-: -0.572147
  constraint.liftoff: -0.276263
  constraint.speed_min: 0.999997
