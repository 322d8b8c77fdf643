format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.3324138059432788
  theta_minus: 0.20780776465988135
bezier:
  degree: 5
  coefficients:
    q31: [-1.1658041471656622, -2.0320268731150684, -0.85869775010688287, 0.022792429972629862, 0.3838785339126235, -0.23644395096241974]
    q32: [-0.23644395096241974, -1.2177835777082961, 0.87478413099080055, -1.3428352743150733, -1.4999885652931233, -1.1658041471656622]
    q41: [0.89704540657501453, 0.89592744538634916, 2.541098841762901e-21, 0.094890702250760628, 1.9164120431628545e-20, 0.11876815537485005]
    q42: [0.11876815537485005, 0.30233861743139101, 1.8, 1.2953029727925607, 1.8, 0.89704540657501453]
properties:
  dtheta_plus: 0.33071671157026455
  step_length: 0.40000000000000002
  step_height: 0.10000000000000001
  step_duration: 1.4754770662611232
  speed: 0.27109875791807792
  max_abs_torque: 65.481948966443625
  min_normal_force_mg: 1.0414947064437827
  max_friction_ratio: 0.26492413245432705
  swing_clearance_mid: 0.22660400890490745
  cost_of_transport: 0.74200707415764089
  torque_cost: 6811.731078847848
  zero_dynamics_eigenvalue: 0.56738731026677058
  impact_friction_ratio: 0.25830031821746813
  liftoff_velocity: 0.13441521597426692
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.4 m, height 0.1 m, degree 5, started from rabbit_0.40_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:28Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6811.73
  max_constraint_violation: 3.18169e-07
  feasible: true
  evaluations: 5254
  seconds: 1.42212
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: 0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -3.18169e-07
  constraint.eigenvalue: -0.332613
  constraint.phase_velocity: -1.11815
  constraint.torque_q31: -0.840392
  constraint.torque_q32: -0.942706
  constraint.torque_q41: -0.809427
  constraint.torque_q42: -0.991369
  constraint.normal_force: -0.841495
  constraint.friction+: -0.47008
  constraint.friction-: -0.326581
  constraint.clearance: 1.52575e-07
  constraint.corner_current_back: -3.51986
  constraint.corner_target_near: -2.72168
  constraint.clearance_mid: -3.53208
  constraint.swing_descent: -26.617
  constraint.impact_friction+: -0.234019
  constraint.impact_friction-: -0.734203
  constraint.liftoff: -0.313091
