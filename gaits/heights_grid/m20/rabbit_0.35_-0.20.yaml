format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.07862645116369818
  theta_minus: 0.44876659140798114
bezier:
  degree: 5
  coefficients:
    q31: [-0.00014523756905901464, 0.16091431894407976, -0.071055594327761679, 0.3367260303345182, 0.079012537795752708, -0.018362299174010666]
    q32: [-0.018362299174010666, -0.22948865926928694, -0.88388005767255129, -0.25506931635732777, -0.22031756893381355, -0.00014523756905901464]
    q41: [0.10076709717761034, -0.18135805511371667, 1.1746593355518533e-17, 0.2830812816316165, 0.85143806165514857, 1.1919873055308723]
    q42: [1.1919873055308723, 1.6367597497997561, 1.8, 1.8, 1.0340019732635677, 0.10076709717761034]
properties:
  dtheta_plus: 0.49414784607907136
  step_length: 0.34999999999999992
  step_height: -0.20000000000000001
  step_duration: 0.72676941492320823
  speed: 0.48158328186799326
  max_abs_torque: 27.04636837665673
  min_normal_force_mg: 0.19916296428440974
  max_friction_ratio: 0.28839349782191914
  swing_clearance_mid: 0.24598334953394441
  cost_of_transport: 0.43655248745924213
  torque_cost: 396.58039371537689
  zero_dynamics_eigenvalue: 0.20851128615302159
  impact_friction_ratio: 0.12642103220922044
  liftoff_velocity: 0.60926551792981898
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.35 m, height -0.2 m, degree 5, started from rabbit_0.35_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:02Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 396.579
  max_constraint_violation: 8.9838e-06
  feasible: true
  evaluations: 2075
  seconds: 0.406744
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.2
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
  constraint.periodicity: -3.61674e-06
  constraint.eigenvalue: -0.691489
  constraint.phase_velocity: -2.67787
  constraint.torque_q31: -0.991467
  constraint.torque_q32: -0.987847
  constraint.torque_q41: -0.986692
  constraint.torque_q42: -0.967489
  constraint.normal_force: 8.9838e-06
  constraint.friction+: -0.111769
  constraint.friction-: -0.0423197
  constraint.torso: -0.751775
  constraint.reach: -0.4
  constraint.clearance: -1.12259e-06
  constraint.corner_previous_front: -0.179798
  constraint.corner_current_front: -3.35424
  constraint.clearance_mid: -3.91967
  constraint.swing_descent: -8.90831
  constraint.impact_friction+: -0.621474
  constraint.impact_friction-: -0.370629
  constraint.liftoff: -0.311011
  constraint.speed_min: -0.605281
