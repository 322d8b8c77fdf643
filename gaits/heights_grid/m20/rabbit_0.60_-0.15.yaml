format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.17546195419227945
  theta_minus: 0.62648336599685495
bezier:
  degree: 5
  coefficients:
    q31: [-0.16238314220225539, 0.068835920323343541, 0.076078395243259961, 0.21245024110725916, 0.38028637653755459, 0.50738806450391705]
    q32: [0.50738806450391705, 0.37878199016801628, -0.2828841856988612, -0.79320520602841771, -0.57356726638906874, -0.16238314220225539]
    q41: [0.11598133590818023, -0.058912877642613729, 0, 2.3348142906731608e-16, 0.18469133880836569, 0.38032956287410408]
    q42: [0.38032956287410408, 0.8234656666253013, 1.8, 1.8, 1.2858351863014281, 0.11598133590818023]
properties:
  dtheta_plus: 1.2021397032387335
  step_length: 0.59999999999999987
  step_height: -0.14999999999999999
  step_duration: 0.62567562406987343
  speed: 0.9589633620327741
  max_abs_torque: 37.086274992477676
  min_normal_force_mg: 0.1932855667703155
  max_friction_ratio: 0.41002440568931886
  swing_clearance_mid: 0.23677626086307124
  cost_of_transport: 0.20201541794375227
  torque_cost: 127.71438544536507
  zero_dynamics_eigenvalue: 0.32180469625666719
  impact_friction_ratio: 0.25736583740599012
  liftoff_velocity: 0.77923705549504141
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.6 m, height -0.15 m, degree 5, started from rabbit_0.60_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:14Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 127.714
  max_constraint_violation: 9.68755e-06
  feasible: true
  evaluations: 512
  seconds: 0.0816586
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.15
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
  constraint.periodicity: -7.19683e-06
  constraint.eigenvalue: -0.578195
  constraint.phase_velocity: -19.1969
  constraint.torque_q31: -0.99591
  constraint.torque_q32: -0.993384
  constraint.torque_q41: -0.997188
  constraint.torque_q42: -0.938871
  constraint.normal_force: 9.68755e-06
  constraint.friction+: -0.0277013
  constraint.friction-: -0.154004
  constraint.torso: -0.881551
  constraint.reach: -0.4
  constraint.clearance: -3.77184e-07
  constraint.corner_previous_front: -0.112833
  constraint.corner_current_front: -3.74495
  constraint.clearance_mid: -3.73553
  constraint.swing_descent: -3.94678
  constraint.impact_friction+: -0.733464
  constraint.impact_friction-: -0.234977
  constraint.liftoff: -0.292536
  constraint.speed_min: -2.19656
