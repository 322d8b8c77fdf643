format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.4001120645708931
  theta_minus: 0.30774372952760359
bezier:
  degree: 5
  coefficients:
    q31: [-1.1496892653980346, -2.0420510704694799, -0.84338255284853525, 0.13724471503723265, 0.79340950443936942, 0.083409912713752227]
    q32: [0.083409912713752227, -0.78235544046311634, 1.4933628567474662, -1.4999999998071591, -1.499999999965911, -1.1496892653980346]
    q41: [1.1879437793813021, 1.4225893885897658, 1.3356665564001797e-12, 0.93525862581325836, 0.00095090016088766058, 0.13745701135472177]
    q42: [0.13745701135472177, 0.30106503675470059, 1.799999999999361, 0.47493997031192914, 1.5760932721582883, 1.1879437793813021]
properties:
  dtheta_plus: 0.44787595293116778
  step_length: 0.50000000000000011
  step_height: 0.14999999999999999
  step_duration: 467185.71246010793
  speed: 1.0702382086282105e-06
  max_abs_torque: 109.47423534200377
  min_normal_force_mg: 1.015934898959016
  max_friction_ratio: 0.42113547702096621
  swing_clearance_mid: 0.097849559461244129
  cost_of_transport: 1.3127255574858709
  torque_cost: 5604587806.6366005
  zero_dynamics_eigenvalue: 0.49725551179973387
  impact_friction_ratio: 0.4697943753581692
  liftoff_velocity: 0.077609987783651455
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.5 m, height 0.15 m, degree 5, started from rabbit_0.50_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:00Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 14995.9
  max_constraint_violation: 0.135187
  feasible: false
  evaluations: 2621
  seconds: 0.723634
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.15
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
  constraint.periodicity: -0.135187
  constraint.eigenvalue: -0.402744
  constraint.phase_velocity: -4.26331
  constraint.torque_q31: -0.297797
  constraint.torque_q32: -0.73591
  constraint.torque_q41: -0.321062
  constraint.torque_q42: -0.972882
  constraint.normal_force: -0.788302
  constraint.friction+: -0.190735
  constraint.friction-: -0.120327
  constraint.torso: 0.00876671
  constraint.clearance: 0.0245385
  constraint.corner_current_back: -1.40506
  constraint.corner_target_near: -1.62851
  constraint.clearance_mid: -0.956991
  constraint.swing_descent: -24.4616
  constraint.impact_friction+: -0.027339
  constraint.impact_friction-: -0.877756
  constraint.liftoff: -0.154074
  constraint.speed_min: -0.267428
