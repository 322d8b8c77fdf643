format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.27712588366898838
  theta_minus: 0.14609959375463821
bezier:
  degree: 5
  coefficients:
    q31: [-1.1954867245420924, -1.9512731798890686, -0.4301332011185533, -0.53488573654082061, -0.061457371727937443, -0.51322889465533095]
    q32: [-0.51322889465533095, -1.4882028687668125, 0.07154223618459131, -1.5, -1.5, -1.1954867245420924]
    q41: [1.0748417991132739, 1.5951570028037079, 3.2187251995663413e-20, 0.45521267472450044, 2.0000000000001333e-06, 0.55677709418700438]
    q42: [0.55677709418700438, 1.5887550950942342, 1.8, 1.1811914172597515, 1.8, 1.0748417991132739]
properties:
  dtheta_plus: 0.25092407105055192
  step_length: 0.29999999999999999
  step_height: 0.10000000000000001
  step_duration: 0.9999898584069038
  speed: 0.30000304250878473
  max_abs_torque: 78.261929912198795
  min_normal_force_mg: 0.44820033216871519
  max_friction_ratio: 0.18084645984872216
  swing_clearance_mid: 0.20537936699227879
  cost_of_transport: 1.0210311449518765
  torque_cost: 9744.2077748046468
  zero_dynamics_eigenvalue: 0.39181265289387907
  impact_friction_ratio: 0.20067754530181839
  liftoff_velocity: 0.11634455676546229
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.3 m, height 0.1 m, degree 5, started from rabbit_0.30_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:15Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 9744.16
  max_constraint_violation: 3.73591e-06
  feasible: true
  evaluations: 1940
  seconds: 0.484408
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: 0.1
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
  constraint.periodicity: 3.73591e-06
  constraint.eigenvalue: -0.508187
  constraint.phase_velocity: -0.574063
  constraint.torque_q31: -0.811911
  constraint.torque_q32: -0.966418
  constraint.torque_q41: -0.72991
  constraint.torque_q42: -0.996717
  constraint.normal_force: -0.248202
  constraint.friction+: -0.256887
  constraint.friction-: -0.191314
  constraint.torso: 2.69544e-08
  constraint.clearance: 1.14392e-06
  constraint.corner_current_back: -3.66876
  constraint.corner_target_near: -1.95186
  constraint.clearance_mid: -3.10759
  constraint.swing_descent: -28.5883
  constraint.impact_friction+: -0.293472
  constraint.impact_friction-: -0.686981
  constraint.liftoff: -0.235838
  constraint.speed_min: 2.36643e-06
