format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.23768661947855607
  theta_minus: 0.2698972352546225
bezier:
  degree: 5
  coefficients:
    q31: [-0.45142385970453841, -0.26387848161892291, -0.10186584006758606, 0.071929784113661577, 0.028606394281307634, 0.16457635326744019]
    q32: [0.16457635326744019, 0.20180110755418604, 0.2336128521457162, -0.75814212968472194, -0.83015465550277934, -0.45142385970453841]
    q41: [0.26210258837511041, 0.098905418393429229, 5.7835515517642034e-17, 3.8273713117277595e-17, 0, 0.045269871897510403]
    q42: [0.045269871897510403, 0.15101143401057401, 0.34428713866863941, 1.8, 1.1509966793247859, 0.26210258837511041]
properties:
  dtheta_plus: 0.92376252046257945
  step_length: 0.40000000000000002
  step_duration: 0.90265814135461986
  speed: 0.44313564756610924
  max_abs_torque: 20.028619500830619
  min_normal_force_mg: 0.8982707712862178
  max_friction_ratio: 0.36453264321930401
  swing_clearance_mid: 0.095475442232497765
  cost_of_transport: 0.14367272971642978
  torque_cost: 193.8411264984862
  zero_dynamics_eigenvalue: 0.6749154111719885
  impact_friction_ratio: 0.36260792527506902
  liftoff_velocity: 0.42258233280758772
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.4 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:43Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 193.84
  max_constraint_violation: 2.9658e-06
  feasible: true
  evaluations: 615
  seconds: 0.140307
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -2.9658e-06
  constraint.eigenvalue: -0.225085
  constraint.phase_velocity: -2.3577
  constraint.torque_q31: -0.982171
  constraint.torque_q32: -0.986158
  constraint.torque_q41: -0.994745
  constraint.torque_q42: -0.993265
  constraint.normal_force: -0.698269
  constraint.friction+: -0.121686
  constraint.friction-: -0.34022
  constraint.torso: -0.842327
  constraint.clearance: -4.21731e-07
  constraint.clearance_mid: -0.909509
  constraint.swing_descent: -3.36054
  constraint.impact_friction+: -0.810941
  constraint.impact_friction-: -0.129163
  constraint.liftoff: -0.32999
  constraint.speed_min: -0.47714
