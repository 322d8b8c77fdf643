format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33946292176679704
  theta_minus: 0.36588771832679656
bezier:
  degree: 5
  coefficients:
    q31: [-0.76560244907914066, -0.81560912157267895, -0.28164069923175877, 0.13733016155437899, -0.10406649402497987, 0.069134186418370325]
    q32: [0.069134186418370325, -0.017538072431147439, -0.030993362762838643, -0.18643361332145908, -1.1408794390215593, -0.76560244907914066]
    q41: [0.27924464822721035, 0.39763279249706873, 2.4947767274599315e-21, 0, 0, 0.020472657419375571]
    q42: [0.020472657419375571, 0.16909507485466727, 1.3090366224259062, 0.6048683672341737, 1.2186828556114648, 0.27924464822721035]
properties:
  dtheta_plus: 0.92615389341278587
  step_length: 0.54999999999999993
  step_duration: 1.0983143320664872
  speed: 0.50076738866292547
  max_abs_torque: 49.208577644824963
  min_normal_force_mg: 0.52583898041584809
  max_friction_ratio: 0.49999996829613202
  swing_clearance_mid: 0.10583399124867732
  cost_of_transport: 0.15779675805071855
  torque_cost: 673.47307927246868
  zero_dynamics_eigenvalue: 0.53617682796001931
  impact_friction_ratio: 0.43852337002655456
  liftoff_velocity: 0.43182738266381515
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_m10f (step 0.55 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 1920049-dirty
  date: 2026-12-22T08:05:16Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 673.472
  max_constraint_violation: 1.07464e-06
  feasible: true
  evaluations: 2142
  seconds: 0.60901
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: -1.07464e-06
  constraint.eigenvalue: -0.363823
  constraint.phase_velocity: -2.90558
  constraint.torque_q31: -0.939702
  constraint.torque_q32: -0.892378
  constraint.torque_q41: -0.994821
  constraint.torque_q42: -0.974141
  constraint.normal_force: -0.325838
  constraint.friction+: 1.14773e-07
  constraint.friction-: -0.356868
  constraint.clearance: -0.0474338
  constraint.clearance_mid: -1.11668
  constraint.swing_descent: -2.80495
  constraint.impact_friction+: -0.859512
  constraint.impact_friction-: -0.0563011
  constraint.liftoff: -0.268246
