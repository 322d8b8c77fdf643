format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.59812837236632643
  theta_minus: 0.35207951364503243
bezier:
  degree: 5
  coefficients:
    q31: [-1.5111504052950682, -2.8974115966315677, 0.58921284278318531, -0.58388818596738434, 0.64920712582611029, -0.028892903505249257]
    q32: [-0.028892903505249257, -1.1911421207977186, 1.412345399165714, -1.5, -1.4999999935849802, -1.5111504052950682]
    q41: [1.1780269407115944, 1.7624848570435818, 2.5684655580497484e-09, 0, 0, 0.11392770915467441]
    q42: [0.11392770915467441, 0.32403219857142845, 1.8, 1.8, 1.8, 1.1780269407115944]
properties:
  dtheta_plus: 0.30047624411393314
  step_length: 0.65000000000000002
  step_height: 0.20000000000000001
  step_duration: 883693.5977483046
  speed: 7.3554906548630934e-07
  max_abs_torque: 50.460697039901923
  min_normal_force_mg: 0.418269978606642
  max_friction_ratio: 0.52589711299900022
  swing_clearance_mid: 0.23752738247010649
  cost_of_transport: 0.63024990465536457
  torque_cost: 2109131634.3536448
  zero_dynamics_eigenvalue: 0.31034137417616825
  impact_friction_ratio: 0.019846368992214633
  liftoff_velocity: 0.048754176209302461
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.65 m, height 0.2 m, degree 5, started from rabbit_0.65_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:09Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 5.46461e+08
  max_constraint_violation: 12.9727
  feasible: false
  evaluations: 1414
  seconds: 0.249259
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -0.579187
  constraint.eigenvalue: -0.589659
  constraint.phase_velocity: 12.9727
  constraint.torque_q31: -0.294148
  constraint.torque_q32: -0.925942
  constraint.torque_q41: -0.577163
  constraint.torque_q42: -0.988154
  constraint.normal_force: 0.000105241
  constraint.friction+: -0.0729673
  constraint.friction-: 0.00215449
  constraint.torso: 0.128983
  constraint.reach: -0.4
  constraint.clearance: 0.190221
  constraint.corner_current_back: -4.57855
  constraint.corner_target_near: -1.31637
  constraint.clearance_mid: -3.75055
  constraint.swing_descent: -17.5315
  constraint.impact_friction+: -0.480059
  constraint.impact_friction-: -0.519744
  constraint.liftoff: -0.108209
  constraint.speed_min: 0.999994
