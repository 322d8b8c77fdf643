format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.37898706963728634
  theta_minus: 0.29962091186536938
bezier:
  degree: 5
  coefficients:
    q31: [-1.1745784634666163, -1.7566350488829299, -0.80815846165060212, 0.48978104533030364, 0.20103324432708206, -0.07902564184973343]
    q32: [-0.07902564184973343, -0.61206585319187523, 1.1285858701614528, -1.3404255141715049, -1.5, -1.1745784634666163]
    q41: [0.93566984192146019, 1.2060274449779338, 0, 0, 2.5510250091135373e-21, 0.10178016169300587]
    q42: [0.10178016169300587, 0.27255752647549969, 1.8, 1.2822916228722974, 1.8, 0.93566984192146019]
properties:
  dtheta_plus: 0.57623470511505182
  step_length: 0.5
  step_height: 0.10000000000000001
  step_duration: 1.4550930386097503
  speed: 0.34362063918450086
  max_abs_torque: 112.34764385072816
  min_normal_force_mg: 1.0992491135256581
  max_friction_ratio: 0.38305417101159756
  swing_clearance_mid: 0.22695885377271888
  cost_of_transport: 0.6062854849958027
  torque_cost: 7108.0876296856977
  zero_dynamics_eigenvalue: 0.49572869682172821
  impact_friction_ratio: 0.045485376579078911
  liftoff_velocity: 0.10907781721568932
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.5 m, height 0.1 m, degree 5, started from rabbit_0.50_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:30Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 7108.09
  max_constraint_violation: 1.72127e-06
  feasible: true
  evaluations: 4654
  seconds: 0.777863
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -1.72127e-06
  constraint.eigenvalue: -0.404271
  constraint.phase_velocity: -0.807569
  constraint.torque_q31: -0.789796
  constraint.torque_q32: -0.774586
  constraint.torque_q41: -0.439021
  constraint.torque_q42: -0.968296
  constraint.normal_force: -0.899249
  constraint.friction+: -0.293685
  constraint.friction-: -0.222195
  constraint.torso: 5.83444e-12
  constraint.reach: -0.341726
  constraint.clearance: -6.62526e-13
  constraint.corner_current_back: -3.46563
  constraint.corner_target_near: -2.14724
  constraint.clearance_mid: -3.53918
  constraint.swing_descent: -17.2011
  constraint.impact_friction+: -0.454045
  constraint.impact_friction-: -0.544922
  constraint.liftoff: -0.140592
  constraint.speed_min: -0.145442
