format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.33656564104145092
  theta_minus: 0.36965042436891271
bezier:
  degree: 5
  coefficients:
    q31: [-0.76390812160369226, -0.80967533663013003, -0.33839091006431232, 0.22571052160084701, -0.075448450916871246, 0.088529662286157329]
    q32: [0.088529662286157329, -0.024557193164163146, 0.16147733815234924, -0.27351388836210788, -1.1862456422498442, -0.76390812160369226]
    q41: [0.31233826177169333, 0.37817858211869049, 2.091112588534054e-21, 3.9175273810511391e-21, 6.7762635780344027e-21, 0.019894824812721399]
    q42: [0.019894824812721399, 0.1732045098699169, 0.4406560195532328, 1.2194886664157869, 1.4196419177769959, 0.31233826177169333]
properties:
  dtheta_plus: 0.89814557206235579
  step_length: 0.54999999999999993
  step_duration: 1.1205340070252712
  speed: 0.49083740123167535
  max_abs_torque: 51.494440098082897
  min_normal_force_mg: 0.53870445847551607
  max_friction_ratio: 0.49999997343397329
  swing_clearance_mid: 0.096797988628983034
  cost_of_transport: 0.17637032716683976
  torque_cost: 660.68334019384508
  zero_dynamics_eigenvalue: 0.52518756353555041
  impact_friction_ratio: 0.43513410748011733
  liftoff_velocity: 0.42966635788022223
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.55 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:32Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 660.682
  max_constraint_violation: 1.11518e-06
  feasible: true
  evaluations: 2023
  seconds: 0.678008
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
  constraint.periodicity: -1.11518e-06
  constraint.eigenvalue: -0.374812
  constraint.phase_velocity: -2.83879
  constraint.torque_q31: -0.943744
  constraint.torque_q32: -0.882147
  constraint.torque_q41: -0.994834
  constraint.torque_q42: -0.977747
  constraint.normal_force: -0.338704
  constraint.friction+: 1.18125e-07
  constraint.friction-: -0.361026
  constraint.torso: -0.462018
  constraint.clearance: -0.0971345
  constraint.clearance_mid: -0.93596
  constraint.swing_descent: -3.46889
  constraint.impact_friction+: -0.857473
  constraint.impact_friction-: -0.0594789
  constraint.liftoff: -0.271528
