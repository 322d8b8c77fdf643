format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.34047382658260605
  theta_minus: 0.50009928056790098
bezier:
  degree: 5
  coefficients:
    q31: [-0.58224699551665005, -0.67565213085227338, 0.17654064516547835, -0.069535426840974676, 0.072263859079212595, 0.32276137583769993]
    q32: [0.32276137583769993, 0.058680222279886063, 0.9776473644633592, -1.0824385120661981, -1.0212303314215638, -0.58224699551665005]
    q41: [0.14872008251770949, 0.18786932886215812, 6.1804288392002058e-18, 5.3812109018184107e-17, 1.9373930492663435e-16, 0.019849554110023693]
    q42: [0.019849554110023693, 0.32566135623515263, 0.13827334293901214, 1.7999999999999996, 1.1584104620050455, 0.14872008251770949]
properties:
  dtheta_plus: 0.8606822464209064
  step_length: 0.64999999999999991
  step_height: -0.050000000000000003
  step_duration: 1.2417715438047696
  speed: 0.52344572014302204
  max_abs_torque: 42.495159502386329
  min_normal_force_mg: 0.5975877044402127
  max_friction_ratio: 0.49999999473719375
  swing_clearance_mid: 0.11454581605993314
  cost_of_transport: 0.15704429088742755
  torque_cost: 660.20774296907337
  zero_dynamics_eigenvalue: 0.41150482034892588
  impact_friction_ratio: 0.42362578020024394
  liftoff_velocity: 0.48594438412822494
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m20 --fallback gaits/heights_grid/m15 (step 0.65 m, height -0.05 m, degree 5, started from rabbit_0.65.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:59:15Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 660.205
  max_constraint_violation: 2.74697e-06
  feasible: true
  evaluations: 871
  seconds: 0.195009
  nlopt_status: 3
  settings.step_length: 0.65
  settings.step_height: -0.05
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
  constraint.periodicity: -2.74697e-06
  constraint.eigenvalue: -0.488495
  constraint.phase_velocity: -2.01105
  constraint.torque_q31: -0.919975
  constraint.torque_q32: -0.982484
  constraint.torque_q41: -0.99745
  constraint.torque_q42: -0.994052
  constraint.normal_force: -0.397587
  constraint.friction+: -4.46259e-08
  constraint.friction-: -0.447648
  constraint.torso: -0.631222
  constraint.reach: -0.4
  constraint.clearance: -2.91735e-11
  constraint.corner_previous_front: -0.697006
  constraint.corner_current_front: -1.52263
  constraint.clearance_mid: -1.29092
  constraint.swing_descent: -2.01585
  constraint.impact_friction+: -0.850462
  constraint.impact_friction-: -0.0703243
  constraint.liftoff: -0.230657
  constraint.speed_min: -0.744841
