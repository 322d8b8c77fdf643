format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.43867334091007704
  theta_minus: 0.3446005943474405
bezier:
  degree: 5
  coefficients:
    q31: [-1.1969486007876255, -1.6117951453315287, -0.6041381777073882, 0.44977480283746873, -0.28513716445101489, -0.18429671918357377]
    q32: [-0.18429671918357377, -0.37195581446212478, -0.11129315646318846, -0.58791788595528516, -1.4999999999999998, -1.1969486007876255]
    q41: [0.48692761956479313, 1.0671332930260067, 3.2430371627349078e-16, 1.3962474161880942e-15, 1.8852666416923139e-16, 0.028171726871724621]
    q42: [0.028171726871724621, 0.16750602657327104, 1.8, 1.7923216381970528, 1.05948244179937, 0.48692761956479313]
properties:
  dtheta_plus: 0.86615197259772181
  step_length: 0.59999999999999998
  step_height: 0.050000000000000003
  step_duration: 1.3411801565274997
  speed: 0.44736719155872595
  max_abs_torque: 80.481561231323298
  min_normal_force_mg: 0.89131404818257343
  max_friction_ratio: 0.49999997903388704
  swing_clearance_mid: 0.20678226111786491
  cost_of_transport: 0.36678783183301961
  torque_cost: 3101.5889781006254
  zero_dynamics_eigenvalue: 0.47241567390531281
  impact_friction_ratio: 0.31909696903626411
  liftoff_velocity: 0.25381925940086864
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.6 m, height 0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:33Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3101.58
  max_constraint_violation: 2.50645e-06
  feasible: true
  evaluations: 546
  seconds: 0.110684
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.05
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
  constraint.periodicity: -2.50645e-06
  constraint.eigenvalue: -0.427584
  constraint.phase_velocity: -1.4215
  constraint.torque_q31: -0.712118
  constraint.torque_q32: -0.836196
  constraint.torque_q41: -0.943603
  constraint.torque_q42: -0.989815
  constraint.normal_force: -0.691313
  constraint.friction+: 3.08122e-07
  constraint.friction-: -0.289097
  constraint.torso: 2.96623e-09
  constraint.reach: -0.4
  constraint.clearance: -1.48466e-09
  constraint.corner_current_back: -3.14985
  constraint.corner_target_near: -2.11446e-09
  constraint.clearance_mid: -3.13565
  constraint.swing_descent: -6.13393
  constraint.impact_friction+: -0.780332
  constraint.impact_friction-: -0.172342
  constraint.liftoff: -0.172567
  constraint.speed_min: -0.491256
