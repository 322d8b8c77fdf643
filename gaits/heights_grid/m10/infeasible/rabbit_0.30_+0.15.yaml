format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.35765985371441544
  theta_minus: 0.089354824313905734
bezier:
  degree: 5
  coefficients:
    q31: [-1.0225467080080433, -1.6053862071856888, -0.077079565342395601, 0.34477298663497458, 0.21839372674856233, -0.24295613793570633]
    q32: [-0.24295613793570633, -0.99159736021099631, 0.66356572196475649, 0.31054084707174928, -1.499999999999696, -1.0225467080080433]
    q41: [1.2000012, 1.6031621555605078, 0, 0, 0, 0.53484941591196844]
    q42: [0.53484941591196844, 1.3239851279777324, 1.7999999999999923, 1.8, 1.8, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.29999999999999988
  step_height: 0.14999999999999999
  step_duration: 447014.67802831973
  speed: 6.7111890223209622e-07
  max_abs_torque: 81.486356613775627
  min_normal_force_mg: 0.26210038587731377
  max_friction_ratio: 0.31708821226679806
  swing_clearance_mid: 0.33840399068558241
  cost_of_transport: 1.0902964592233231
  torque_cost: 2831455912.1160383
  zero_dynamics_eigenvalue: 0.42073747972653663
  impact_friction_ratio: 0.33071199794793066
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.3 m, height 0.15 m, degree 5, started from rabbit_0.30_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:13:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.82926e+09
  max_constraint_violation: 58.1938
  feasible: false
  evaluations: 1321
  seconds: 0.254404
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.3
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
  constraint.periodicity: -1.1701
  constraint.eigenvalue: -0.479263
  constraint.phase_velocity: 58.1938
  constraint.torque_q31: -0.921492
  constraint.torque_q32: -0.96741
  constraint.torque_q41: -0.441545
  constraint.torque_q42: -0.992936
  constraint.normal_force: -0.0644721
  constraint.friction+: -0.1273
  constraint.friction-: -0.09085
  constraint.torso: -0.646905
  constraint.reach: -0.0956661
  constraint.clearance: 0.132805
  constraint.corner_current_back: -4.79773
  constraint.corner_target_near: -1.33603
  constraint.clearance_mid: -5.76808
  constraint.swing_descent: -32.0986
  constraint.impact_friction+: -0.160727
  constraint.impact_friction-: -0.788701
  constraint.liftoff: -0.189919
  constraint.speed_min: 0.999997
