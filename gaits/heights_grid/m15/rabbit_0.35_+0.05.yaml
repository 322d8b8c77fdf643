format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27841355050128663
  theta_minus: 0.17700139907764251
bezier:
  degree: 5
  coefficients:
    q31: [-0.85743588253944469, -0.85961156650132264, -0.37238245821255866, 0.22845177991456594, -0.18556776759724197, -0.19348480255079289]
    q32: [-0.19348480255079289, -0.42181598133289067, -0.35181835122882121, -1.3502054696779549, -1.5, -0.85743588253944469]
    q41: [0.60811421475919081, 0.51136714333666289, 2.2138965787439057e-16, 2.0721136395271401e-17, 8.726472235792705e-18, 0.19104195393974549]
    q42: [0.19104195393974549, 0.5104408314899902, 1.8, 1.8, 1.8, 0.60811421475919081]
properties:
  dtheta_plus: 0.58190409584961666
  step_length: 0.34999999999999998
  step_height: 0.050000000000000003
  step_duration: 1.1418802289534458
  speed: 0.30651200636058074
  max_abs_torque: 53.441851226675858
  min_normal_force_mg: 0.82709008178270671
  max_friction_ratio: 0.3646096129892003
  swing_clearance_mid: 0.21576100240998264
  cost_of_transport: 0.45721096865831695
  torque_cost: 2444.5405125355401
  zero_dynamics_eigenvalue: 0.58306224972157139
  impact_friction_ratio: 0.086042879003007652
  liftoff_velocity: 0.33526951226457691
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.35 m, height 0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:17Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2444.54
  max_constraint_violation: 2.70149e-06
  feasible: true
  evaluations: 1005
  seconds: 0.263997
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: 0.05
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
  constraint.periodicity: -2.70149e-06
  constraint.eigenvalue: -0.316938
  constraint.phase_velocity: -0.630332
  constraint.torque_q31: -0.875128
  constraint.torque_q32: -0.950482
  constraint.torque_q41: -0.884764
  constraint.torque_q42: -0.961638
  constraint.normal_force: -0.627088
  constraint.friction+: -0.111979
  constraint.friction-: -0.486985
  constraint.torso: -0.467945
  constraint.clearance: -3.35706e-09
  constraint.corner_current_back: -4.0865
  constraint.corner_target_near: -1.02026
  constraint.clearance_mid: -3.31522
  constraint.swing_descent: -17.4114
  constraint.impact_friction+: -0.583886
  constraint.impact_friction-: -0.412433
  constraint.liftoff: -0.369395
  constraint.speed_min: -0.0217253
