format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.3673721378763517
  theta_minus: 0.13235516607212602
bezier:
  degree: 5
  coefficients:
    q31: [-0.69933664028767606, -1.2992842601100092, 0.51919469229784065, 0.043270341398639341, 0.88935259727571236, 0.22719799267133839]
    q32: [0.22719799267133839, -0.48917100269717734, 1.4999999999997371, -1.4999999999996667, -1.4999999999999203, -0.69933664028767606]
    q41: [1.0967108219864181, 1.142948413608871, 0, 0, 0, 0.24309616396534472]
    q42: [0.24309616396534472, 0.48180715394758894, 1.8, 1.8, 1.8, 1.0967108219864181]
properties:
  dtheta_plus: 0
  step_length: 0.34999999999999987
  step_height: 0.14999999999999999
  step_duration: 499727.30394847685
  speed: 7.0038198280253615e-07
  max_abs_torque: 65.198228252675875
  min_normal_force_mg: 0.74477528024470485
  max_friction_ratio: 0.38015936743989709
  swing_clearance_mid: 0.21432177126516155
  cost_of_transport: 1.1919853919207462
  torque_cost: 3633926279.3309121
  zero_dynamics_eigenvalue: 0.6478363891905542
  impact_friction_ratio: 0.47031044522848581
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.35 m, height 0.15 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2.98448e+09
  max_constraint_violation: 34.5757
  feasible: false
  evaluations: 767
  seconds: 0.223813
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.35
  settings.step_height: 0.15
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
  constraint.periodicity: -1.20985
  constraint.eigenvalue: -0.252164
  constraint.phase_velocity: 34.5757
  constraint.torque_q31: -0.847691
  constraint.torque_q32: -0.92233
  constraint.torque_q41: -0.630075
  constraint.torque_q42: -0.991666
  constraint.normal_force: -0.545312
  constraint.friction+: -0.524618
  constraint.friction-: -0.109348
  constraint.torso: -0.205193
  constraint.clearance: 0.143571
  constraint.corner_current_back: -4.34921
  constraint.corner_target_near: -3.7896
  constraint.clearance_mid: -3.28644
  constraint.swing_descent: -41.6421
  constraint.impact_friction+: -0.0268665
  constraint.impact_friction-: -0.878049
  constraint.liftoff: -0.339405
  constraint.speed_min: 0.999997
