format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33605098292985935
  theta_minus: 0.23146753227463365
bezier:
  degree: 5
  coefficients:
    q31: [-1.0644278265185425, -1.7542398052899073, -1.223584092128537, 0.6236441973454564, 0.65944909592698087, -0.013969260803433747]
    q32: [-0.013969260803433747, -0.76618885627210387, 1.5, -1.4999999999903177, -1.4999999999973395, -1.0644278265185425]
    q41: [1.2000012, 1.3420426855036629, 0, 0, 4.014621602715975e-11, 0.23412109897876826]
    q42: [0.23412109897876826, 0.47496222159584051, 1.7999999999923095, 1.7999999999998515, 1.8, 1.2000012]
properties:
  dtheta_plus: 0.30366326612540218
  step_length: 0.3999999999999998
  step_height: 0.14999999999999999
  step_duration: 471040.93159581878
  speed: 8.4918310314319703e-07
  max_abs_torque: 240.31812346957244
  min_normal_force_mg: 0.91029719922288443
  max_friction_ratio: 1.0553796720181312
  swing_clearance_mid: 0.31103115778560386
  cost_of_transport: 2.185988977939481
  torque_cost: 12614399810.491543
  zero_dynamics_eigenvalue: 0.5446988990354692
  impact_friction_ratio: 0.4915213566600159
  liftoff_velocity: 0.063393578239544141
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.4 m, height 0.15 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:46Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 20415.4
  max_constraint_violation: 0.331105
  feasible: false
  evaluations: 4259
  seconds: 1.57022
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: 0.15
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
  constraint.periodicity: -0.259062
  constraint.eigenvalue: -0.355301
  constraint.phase_velocity: 0.270058
  constraint.torque_q31: 0.331105
  constraint.torque_q32: -0.346182
  constraint.torque_q41: 0.00443744
  constraint.torque_q42: -0.950997
  constraint.normal_force: -0.846425
  constraint.friction+: -0.344187
  constraint.friction-: 0.17627
  constraint.torso: 0.00460575
  constraint.clearance: 0.0326223
  constraint.corner_current_back: -4.69515
  constraint.corner_target_near: -3.2736
  constraint.clearance_mid: -5.22062
  constraint.swing_descent: -28.4824
  constraint.impact_friction+: -0.00760916
  constraint.impact_friction-: -0.889841
  constraint.liftoff: -0.197649
