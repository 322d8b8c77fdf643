format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.30080467983092318
  theta_minus: 0.21974305845009037
bezier:
  degree: 5
  coefficients:
    q31: [-0.9287059058330166, -0.92106602688200923, -0.49799202217394073, 0.33266986219369143, -0.1883469392289884, -0.17482578260926965]
    q32: [-0.17482578260926965, -0.35228030767844337, -0.57154272105176462, -0.99016112422424041, -1.5, -0.9287059058330166]
    q41: [0.61064068364752622, 0.52750976501664593, 7.3622074652961512e-16, 2.9417673421029842e-15, 1.1320508015403138e-19, 0.14397591376205943]
    q42: [0.14397591376205943, 0.38674973895578812, 1.8, 1.8, 1.8, 0.61064068364752622]
properties:
  dtheta_plus: 0.7177669852479226
  step_length: 0.39999999999999997
  step_height: 0.050000000000000003
  step_duration: 1.1247240852684022
  speed: 0.35564277962852076
  max_abs_torque: 41.947458527376682
  min_normal_force_mg: 0.60329459258736229
  max_friction_ratio: 0.48053711867247778
  swing_clearance_mid: 0.21310919783702531
  cost_of_transport: 0.32398192277086052
  torque_cost: 1306.6054587167218
  zero_dynamics_eigenvalue: 0.53070582358374663
  impact_friction_ratio: 0.1701831263334341
  liftoff_velocity: 0.37337107523471125
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.4 m, height 0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:17Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1306.6
  max_constraint_violation: 2.63457e-06
  feasible: true
  evaluations: 1908
  seconds: 0.304334
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: 0.05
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
  constraint.periodicity: -2.63457e-06
  constraint.eigenvalue: -0.369294
  constraint.phase_velocity: -1.32915
  constraint.torque_q31: -0.921799
  constraint.torque_q32: -0.93173
  constraint.torque_q41: -0.933613
  constraint.torque_q42: -0.965949
  constraint.normal_force: -0.403293
  constraint.friction+: -0.0117411
  constraint.friction-: -0.363009
  constraint.torso: -0.380425
  constraint.reach: -0.4
  constraint.clearance: -2.46994e-09
  constraint.corner_current_back: -4.16024
  constraint.corner_target_near: -0.26924
  constraint.clearance_mid: -3.26218
  constraint.swing_descent: -14.1432
  constraint.impact_friction+: -0.660684
  constraint.impact_friction-: -0.325142
  constraint.liftoff: -0.355902
  constraint.speed_min: -0.185495
