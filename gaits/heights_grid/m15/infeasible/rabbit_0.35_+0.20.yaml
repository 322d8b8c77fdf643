format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.45504603324359449
  theta_minus: 0.07527198837139043
bezier:
  degree: 5
  coefficients:
    q31: [-1.0417902039706644, -1.7612778160796818, -0.012472426263418577, 0.11575260057322698, 0.71259712138103648, -0.019552949731751298]
    q32: [-0.019552949731751298, -0.80427822734731569, 1.5, 0.073585572620516862, -1.5, -1.0417902039706644]
    q41: [1.2000012, 1.3135760734230115, 0, 1.6992917489799808e-13, 0, 0.21616273475214362]
    q42: [0.21616273475214362, 0.43135743747371136, 1.8, 1.8, 1.8, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.34999999999999987
  step_height: 0.20000000000000001
  step_duration: 530318.02161498694
  speed: 6.5998134276888919e-07
  max_abs_torque: 110.01997046632687
  min_normal_force_mg: 0.4353096294661748
  max_friction_ratio: 0.63814694022120322
  swing_clearance_mid: 0.33841959862268067
  cost_of_transport: 1.8214323589715853
  torque_cost: 8600730335.8517342
  zero_dynamics_eigenvalue: 0.58168679227585007
  impact_friction_ratio: 0.37827857173732915
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.35 m, height 0.2 m, degree 5, started from rabbit_0.35_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:19Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 7.90672e+09
  max_constraint_violation: 217.241
  feasible: false
  evaluations: 188
  seconds: 0.0707065
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.35
  settings.step_height: 0.2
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
  constraint.periodicity: -2.02219
  constraint.eigenvalue: -0.318313
  constraint.phase_velocity: 217.241
  constraint.torque_q31: -0.479881
  constraint.torque_q32: -0.739901
  constraint.torque_q41: -0.543506
  constraint.torque_q42: -0.986732
  constraint.normal_force: -0.242373
  constraint.friction+: -0.271208
  constraint.friction-: 0.102701
  constraint.torso: -0.377113
  constraint.clearance: 0.260987
  constraint.corner_current_back: -4.76485
  constraint.corner_target_near: -1.91376
  constraint.clearance_mid: -5.76839
  constraint.swing_descent: -36.2566
  constraint.impact_friction+: -0.113848
  constraint.impact_friction-: -0.821469
  constraint.liftoff: -0.20771
  constraint.speed_min: 0.999998
