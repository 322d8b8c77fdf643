format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.4467544132528018
  theta_minus: 0.37379177735955649
bezier:
  degree: 5
  coefficients:
    q31: [-1.5156361898405457, -2.6187285737265098, -1.1543798995525771, 0.77802933982070877, 0.25412421333447421, -0.28161820157089928]
    q32: [-0.28161820157089928, -1.2776469272941944, -0.026470962316327749, -1.2063632758009502, -1.5, -1.5156361898405457]
    q41: [0.93776355317548787, 1.3524313476455398, 0, 0.25319880483900442, 0, 0.11081995786091155]
    q42: [0.11081995786091155, 0.3269761782312684, 1.7977773956572576, 1.7992188020586688, 1.8, 0.93776355317548787]
properties:
  dtheta_plus: 0.63573796926212178
  step_length: 0.60000000000000009
  step_height: 0.10000000000000001
  step_duration: 1.3412763268402423
  speed: 0.44733511506422441
  max_abs_torque: 66.795323877944583
  min_normal_force_mg: 0.59852545201314356
  max_friction_ratio: 0.36991193838424563
  swing_clearance_mid: 0.21421352319314177
  cost_of_transport: 0.5344555864094469
  torque_cost: 3603.8105313105639
  zero_dynamics_eigenvalue: 0.36198487946894797
  impact_friction_ratio: 0.08082774674183571
  liftoff_velocity: 0.1456711260096574
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.6 m, height 0.1 m, degree 5, started from rabbit_0.60_+0.05.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:57Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3603.81
  max_constraint_violation: 3.99828e-06
  feasible: true
  evaluations: 2822
  seconds: 0.443003
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: 0.1
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.degree: 5
  settings.torque_limit: 150
  settings.min_normal_fraction: 0.2
  settings.friction: 0.6
  settings.clearance_mid: 0.05
  settings.clearance_floor: 0.06
  settings.max_eigenvalue: 0.9
  settings.samples: 26
  settings.steps: 100
  settings.final_steps: 400
  settings.final_samples: 201
  constraint.periodicity: -3.99828e-06
  constraint.eigenvalue: -0.538015
  constraint.phase_velocity: -4.1234
  constraint.torque_q31: -0.80219
  constraint.torque_q32: -0.928189
  constraint.torque_q41: -0.83883
  constraint.torque_q42: -0.98908
  constraint.normal_force: -0.398525
  constraint.friction+: -0.179099
  constraint.friction-: -0.278919
  constraint.clearance: -2.80585e-10
  constraint.corner_current_back: -4.09821
  constraint.corner_target_near: -1.37349
  constraint.clearance_mid: -3.28427
  constraint.swing_descent: -14.335
  constraint.impact_friction+: -0.678615
  constraint.impact_friction-: -0.517485
  constraint.liftoff: -0.153381
