format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.3126373248588013
  theta_minus: 0.23009884889535015
bezier:
  degree: 5
  coefficients:
    q31: [-1.0884023217008958, -1.7179381760840782, -0.61798821673112125, 0.090640923602774426, 0.31201598271592768, -0.16032175192968134]
    q32: [-0.16032175192968134, -0.86990296195610628, 1.4274870223998815, -1.4999999999999998, -1.3898613649599709, -1.0884023217008958]
    q41: [0.95834865555127036, 1.0701019433103409, 6.2022664073716057e-19, 0, 6.9700223647188239e-19, 0.18765986351714428]
    q42: [0.18765986351714428, 0.43593645120850644, 1.8, 1.7583150722936975, 1.8, 0.95834865555127036]
properties:
  dtheta_plus: 0.40594410095039929
  step_length: 0.39999999999999991
  step_height: 0.10000000000000001
  step_duration: 1.3333332304117247
  speed: 0.30000002315736368
  max_abs_torque: 94.637257848303278
  min_normal_force_mg: 1.0607479715980543
  max_friction_ratio: 0.32401284544262132
  swing_clearance_mid: 0.31630931663476514
  cost_of_transport: 0.72615355498067602
  torque_cost: 7287.4027275850622
  zero_dynamics_eigenvalue: 0.56259779663834741
  impact_friction_ratio: 0.21631880432264117
  liftoff_velocity: 0.11491390519501213
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.4 m, height 0.1 m, degree 5, started from rabbit_0.40_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:13:58Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 7287.4
  max_constraint_violation: 2.80897e-06
  feasible: true
  evaluations: 4186
  seconds: 0.685913
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: 1.52635e-07
  constraint.eigenvalue: -0.337402
  constraint.phase_velocity: -0.974347
  constraint.torque_q31: -0.852224
  constraint.torque_q32: -0.842834
  constraint.torque_q41: -0.601946
  constraint.torque_q42: -0.977141
  constraint.normal_force: -0.860748
  constraint.friction+: -0.437868
  constraint.friction-: -0.275545
  constraint.torso: -1.92556e-07
  constraint.reach: -9.82568e-06
  constraint.clearance: 3.2118e-07
  constraint.corner_current_back: -4.55158
  constraint.corner_target_near: -2.30728
  constraint.clearance_mid: -5.32619
  constraint.swing_descent: -22.4497
  constraint.impact_friction+: -0.277268
  constraint.impact_friction-: -0.700125
  constraint.liftoff: -0.224989
  constraint.speed_min: 2.80897e-06
