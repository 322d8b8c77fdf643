format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.46241685822862177
  theta_minus: 0.06998841082710168
bezier:
  degree: 5
  coefficients:
    q31: [-1.1721519898989436, -1.7370940052658241, 0.022333837871103185, 0.042684252244815292, 0.37338407329523082, -0.17339419150059251]
    q32: [-0.17339419150059251, -0.81005977854890177, 1.4999999999971567, -0.71909796656858849, -1.4999999999985416, -1.1721519898989436]
    q41: [1.2000012, 1.3563390123868506, 0, 0, 0, 0.26729614131474427]
    q42: [0.26729614131474427, 0.55060505763546352, 1.8, 1.8, 1.8, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.34999999999999987
  step_height: 0.20000000000000001
  step_duration: 532405.26905572263
  speed: 6.5739394469322606e-07
  max_abs_torque: 67.469482454150977
  min_normal_force_mg: 0.36415850590269594
  max_friction_ratio: 0.48836641275232828
  swing_clearance_mid: 0.27922256465822404
  cost_of_transport: 1.2132253359855147
  torque_cost: 3927415797.3426447
  zero_dynamics_eigenvalue: 0.51880402217124033
  impact_friction_ratio: 0.26197889004637082
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.35 m, height 0.2 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:13:56Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3.16115e+09
  max_constraint_violation: 73.9455
  feasible: false
  evaluations: 651
  seconds: 0.1392
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.35
  settings.step_height: 0.2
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
  constraint.periodicity: -1.67594
  constraint.eigenvalue: -0.381196
  constraint.phase_velocity: 73.9455
  constraint.torque_q31: -0.836367
  constraint.torque_q32: -0.898653
  constraint.torque_q41: -0.492165
  constraint.torque_q42: -0.988229
  constraint.normal_force: -0.17588
  constraint.friction+: -0.191764
  constraint.friction-: -0.00775351
  constraint.torso: -0.531115
  constraint.reach: 0.00829294
  constraint.clearance: 0.265763
  constraint.corner_current_back: -4.78323
  constraint.corner_target_near: -1.68281
  constraint.clearance_mid: -4.58445
  constraint.swing_descent: -27.4233
  constraint.impact_friction+: -0.230251
  constraint.impact_friction-: -0.737104
  constraint.liftoff: -0.175202
  constraint.speed_min: 0.999998
