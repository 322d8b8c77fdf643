format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.36991597688586153
  theta_minus: 0.20647664091860626
bezier:
  degree: 5
  coefficients:
    q31: [-1.1253089379533636, -2.0420916806158429, -0.79645423081192235, -0.014300148360111259, 0.66218097739584736, -0.15417971757326604]
    q32: [-0.15417971757326604, -1.1961396626079286, 1.23494604040707, -1.4999999999965081, -1.4999999999995191, -1.1253089379533636]
    q41: [1.1926396843639397, 1.4059021753338365, 1.3075611750966564e-09, 0.80828141186120372, 5.2847457165757467e-12, 0.40316647921268012]
    q42: [0.40316647921268012, 0.85941368323712064, 1.7999999999998311, 1.7986247845578038, 1.6691465247197239, 1.1926396843639397]
properties:
  dtheta_plus: 0.23567408573878509
  step_length: 0.40000000000000002
  step_height: 0.14999999999999999
  step_duration: 514911.14261158515
  speed: 7.7683306282950942e-07
  max_abs_torque: 94.683580358782095
  min_normal_force_mg: 0.72924478319924924
  max_friction_ratio: 0.58419531258545454
  swing_clearance_mid: 0.25047398087518524
  cost_of_transport: 1.2495022736268535
  torque_cost: 4922109792.2804813
  zero_dynamics_eigenvalue: 0.46905441337909742
  impact_friction_ratio: 0.48140051175835891
  liftoff_velocity: 0.074858132815034936
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m0 (step 0.4 m, height 0.15 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:31:49Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 16205.5
  max_constraint_violation: 0.391524
  feasible: false
  evaluations: 1676
  seconds: 0.463709
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -0.391524
  constraint.eigenvalue: -0.430946
  constraint.phase_velocity: -2.52029
  constraint.torque_q31: 0.137276
  constraint.torque_q32: -0.511884
  constraint.torque_q41: -0.503088
  constraint.torque_q42: -0.970163
  constraint.normal_force: -0.493447
  constraint.friction+: 0.135947
  constraint.friction-: -0.0639805
  constraint.torso: 0.0101909
  constraint.clearance: 0.0294241
  constraint.corner_current_back: -4.25865
  constraint.corner_target_near: -3.14103
  constraint.clearance_mid: -4.00948
  constraint.swing_descent: -29.9937
  constraint.impact_friction+: -0.0167587
  constraint.impact_friction-: -0.884271
  constraint.liftoff: -0.258171
  constraint.speed_min: -0.166088
