format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.081087823279102453
  theta_minus: 0.44691649818121854
bezier:
  degree: 5
  coefficients:
    q31: [0.013996130112135935, 0.2095763630912682, 0.069009283970768651, 0.33095764380859843, 0.096137867879695443, 0.011982495404432913]
    q32: [0.011982495404432913, -0.14594678539273634, -0.65231470990606799, -0.24385774069691707, -0.20153683355635882, 0.013996130112135935]
    q41: [0.13996408766395149, -0.19366214569742482, 0, 0.36719009989073287, 0.88506485797261025, 1.1999999999999995]
    q42: [1.1999999999999995, 1.5562275063669471, 1.7999999999999998, 1.8, 1.0365878300783575, 0.13996408766395149]
properties:
  dtheta_plus: 0.53942018122202617
  step_length: 0.34999999999999998
  step_height: -0.20000000000000001
  step_duration: 0.70637057606505094
  speed: 0.49549062752547018
  max_abs_torque: 26.421886783466864
  min_normal_force_mg: 0.19887058055920348
  max_friction_ratio: 0.22150570236541667
  swing_clearance_mid: 0.24484252289637148
  cost_of_transport: 0.39114938214370881
  torque_cost: 327.94585028079496
  zero_dynamics_eigenvalue: 0.21066826238009601
  impact_friction_ratio: 0.14939439950836605
  liftoff_velocity: 0.59441156285502394
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.35 m, height -0.2 m, degree 5, started from rabbit_0.35_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:21Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 327.946
  max_constraint_violation: 4.78601e-06
  feasible: true
  evaluations: 969
  seconds: 0.2332
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.2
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
  constraint.periodicity: -1.83775e-06
  constraint.eigenvalue: -0.689332
  constraint.phase_velocity: -3.56657
  constraint.torque_q31: -0.993839
  constraint.torque_q32: -0.99335
  constraint.torque_q41: -0.987726
  constraint.torque_q42: -0.968973
  constraint.normal_force: 4.78601e-06
  constraint.friction+: -0.103219
  constraint.friction-: -0.0705885
  constraint.torso: -0.684133
  constraint.clearance: -1.04695e-06
  constraint.corner_previous_front: -0.184314
  constraint.corner_current_front: -3.13982
  constraint.clearance_mid: -3.89685
  constraint.swing_descent: -9.0676
  constraint.impact_friction+: -0.642267
  constraint.impact_friction-: -0.346757
  constraint.liftoff: -0.296281
  constraint.speed_min: -0.651637
