format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.13621256347020821
  theta_minus: 0.54839786591699813
bezier:
  degree: 5
  coefficients:
    q31: [-0.098481010537627131, 0.11713435922883451, 0.044848597772519247, 0.33683015516408377, 0.26794027292133255, 0.29829460892818155]
    q32: [0.29829460892818155, 0.19502939997207508, -0.48856059828449017, -0.53466826234471876, -0.39899630964851457, -0.098481010537627131]
    q41: [0.12693038207864549, -0.063482041149397983, 0, 0.027876781904164549, 0.44679609927342223, 0.70260000192144079]
    q42: [0.70260000192144079, 1.0696192157562268, 1.8, 1.8, 1.1095658770232184, 0.12693038207864549]
properties:
  dtheta_plus: 1.0196987839148253
  step_length: 0.5
  step_height: -0.14999999999999999
  step_duration: 0.6094622230073905
  speed: 0.82039539306103448
  max_abs_torque: 26.941500273677015
  min_normal_force_mg: 0.1938784915007962
  max_friction_ratio: 0.38204712584976697
  swing_clearance_mid: 0.23502145072441277
  cost_of_transport: 0.20615704256804068
  torque_cost: 141.77607485287581
  zero_dynamics_eigenvalue: 0.308026582432532
  impact_friction_ratio: 0.22765805971087713
  liftoff_velocity: 0.74942188073588456
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.5 m, height -0.15 m, degree 5, started from rabbit_0.50_-0.10.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:54Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 141.776
  max_constraint_violation: 6.26999e-06
  feasible: true
  evaluations: 749
  seconds: 0.169435
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.15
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
  constraint.periodicity: -6.26999e-06
  constraint.eigenvalue: -0.591973
  constraint.phase_velocity: -13.8907
  constraint.torque_q31: -0.997416
  constraint.torque_q32: -0.991891
  constraint.torque_q41: -0.978755
  constraint.torque_q42: -0.96774
  constraint.normal_force: 3.91393e-06
  constraint.friction+: -0.0493317
  constraint.friction-: -0.129162
  constraint.torso: -0.831339
  constraint.clearance: -4.64717e-08
  constraint.corner_previous_front: -0.0922049
  constraint.corner_current_front: -3.57857
  constraint.clearance_mid: -3.70043
  constraint.swing_descent: -5.23443
  constraint.impact_friction+: -0.709504
  constraint.impact_friction-: -0.265547
  constraint.liftoff: -0.314215
