format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12292299565202235
  theta_minus: 0.50141307464728846
bezier:
  degree: 5
  coefficients:
    q31: [-0.085674756389718068, 0.13306245737899791, -0.0068699879667379112, 0.27137854102415904, 0.18694540002679094, 0.1884735671514724]
    q32: [0.1884735671514724, 0.082871044598557625, -0.65730288602690801, -0.53825651967463295, -0.37077341233704547, -0.085674756389718068]
    q41: [0.12685076662698183, -0.092572697024982248, 3.658192362381474e-17, 0.12840006599336423, 0.55036700744016631, 0.82722626014322242]
    q42: [0.82722626014322242, 1.189826873597412, 1.8, 1.8, 1.0540561424890897, 0.12685076662698183]
properties:
  dtheta_plus: 0.89098152821738663
  step_length: 0.44999999999999984
  step_height: -0.14999999999999999
  step_duration: 0.62710487572453788
  speed: 0.71758332205611308
  max_abs_torque: 23.133260403847153
  min_normal_force_mg: 0.19585282378291202
  max_friction_ratio: 0.28172469890118085
  swing_clearance_mid: 0.22951493538977277
  cost_of_transport: 0.23414949335326002
  torque_cost: 165.87607799474054
  zero_dynamics_eigenvalue: 0.29124696782632242
  impact_friction_ratio: 0.20187097603557483
  liftoff_velocity: 0.7213583828956035
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.45 m, height -0.15 m, degree 5, started from rabbit_0.45_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:58Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 165.875
  max_constraint_violation: 8.28757e-06
  feasible: true
  evaluations: 664
  seconds: 0.175198
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.15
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
  constraint.periodicity: -8.28757e-06
  constraint.eigenvalue: -0.608753
  constraint.phase_velocity: -9.5664
  constraint.torque_q31: -0.997185
  constraint.torque_q32: -0.989015
  constraint.torque_q41: -0.983161
  constraint.torque_q42: -0.976216
  constraint.normal_force: 4.21544e-06
  constraint.friction+: -0.0745531
  constraint.friction-: -0.119328
  constraint.torso: -0.832211
  constraint.clearance: -1.30184e-07
  constraint.corner_previous_front: -0.0881552
  constraint.corner_current_front: -3.57171
  constraint.clearance_mid: -3.5903
  constraint.swing_descent: -5.99753
  constraint.impact_friction+: -0.687992
  constraint.impact_friction-: -0.292234
  constraint.liftoff: -0.322484
  constraint.speed_min: -1.39196
