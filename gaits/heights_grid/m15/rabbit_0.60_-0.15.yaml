format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17568647662900927
  theta_minus: 0.62648793029657357
bezier:
  degree: 5
  coefficients:
    q31: [-0.1715045656666144, 0.062222318839278201, 0.10468061437244616, 0.22277672581559424, 0.37636118298592364, 0.50055848222230137]
    q32: [0.50055848222230137, 0.38389674511771338, -0.22290214487800336, -0.77757581817956289, -0.56625979917023417, -0.1715045656666144]
    q41: [0.12343743044764867, -0.050391433330755339, 0, 7.910536647358967e-17, 0.19135120159994565, 0.38366014852098279]
    q42: [0.38366014852098279, 0.80780575182652725, 1.8, 1.8, 1.2619632756800654, 0.12343743044764867]
properties:
  dtheta_plus: 1.2192806472057858
  step_length: 0.60000000000000009
  step_height: -0.14999999999999999
  step_duration: 0.62208887789605305
  speed: 0.96449240827008664
  max_abs_torque: 35.32967852881238
  min_normal_force_mg: 0.19374906911058903
  max_friction_ratio: 0.43802685119581442
  swing_clearance_mid: 0.23794116981978636
  cost_of_transport: 0.18971638681985534
  torque_cost: 117.12057664154044
  zero_dynamics_eigenvalue: 0.32128115819782477
  impact_friction_ratio: 0.26697686091959388
  liftoff_velocity: 0.78293525645138184
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.6 m, height -0.15 m, degree 5, started from rabbit_0.60_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:47Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 117.12
  max_constraint_violation: 8.14122e-06
  feasible: true
  evaluations: 529
  seconds: 0.0856173
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.15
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
  constraint.periodicity: -6.96134e-06
  constraint.eigenvalue: -0.578719
  constraint.phase_velocity: -19.9969
  constraint.torque_q31: -0.99613
  constraint.torque_q32: -0.993331
  constraint.torque_q41: -0.997913
  constraint.torque_q42: -0.944525
  constraint.normal_force: 8.14122e-06
  constraint.friction+: -0.0159873
  constraint.friction-: -0.155697
  constraint.torso: -0.890166
  constraint.reach: -0.4
  constraint.clearance: -3.49722e-07
  constraint.corner_previous_front: -0.125001
  constraint.corner_current_front: -3.69618
  constraint.clearance_mid: -3.75882
  constraint.swing_descent: -4.02957
  constraint.impact_friction+: -0.741023
  constraint.impact_friction-: -0.225138
  constraint.liftoff: -0.294381
  constraint.speed_min: -2.21499
