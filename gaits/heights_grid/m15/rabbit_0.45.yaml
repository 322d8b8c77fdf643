format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26897382731414132
  theta_minus: 0.30428139025302009
bezier:
  degree: 5
  coefficients:
    q31: [-0.53948887950285673, -0.38501856222258996, -0.26627680032510831, 0.26944946667097208, 0.0073476950074822731, 0.16028292417752943]
    q32: [0.16028292417752943, 0.13762095866832499, -0.26987295820068857, 0.075291288611375906, -1.0087107658454115, -0.53948887950285673]
    q41: [0.29045697540269311, 0.11104814666821883, 0, 9.3173624197973037e-21, 0, 0.037423803176243491]
    q42: [0.037423803176243491, 0.1694975031507279, 1.5033004962307821, 0.7333028277746203, 1.5194033740176027, 0.29045697540269311]
properties:
  dtheta_plus: 0.86680294749011766
  step_length: 0.44999999999999984
  step_duration: 1.0686260700598917
  speed: 0.42110146159430617
  max_abs_torque: 54.678822379455113
  min_normal_force_mg: 0.61369379747024411
  max_friction_ratio: 0.44552038815121203
  swing_clearance_mid: 0.13587109641029338
  cost_of_transport: 0.20746442621858041
  torque_cost: 435.19004867301555
  zero_dynamics_eigenvalue: 0.62396535873568215
  impact_friction_ratio: 0.40070494614565555
  liftoff_velocity: 0.43413014417478896
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 (step 0.45 m, degree 5, built-in initial guess)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:33:13Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 435.188
  max_constraint_violation: 3.37605e-06
  feasible: true
  evaluations: 4807
  seconds: 1.13778
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -3.37605e-06
  constraint.eigenvalue: -0.276035
  constraint.phase_velocity: -2.1364
  constraint.torque_q31: -0.979855
  constraint.torque_q32: -0.867119
  constraint.torque_q41: -0.993015
  constraint.torque_q42: -0.901957
  constraint.normal_force: -0.41369
  constraint.friction+: -0.0334327
  constraint.friction-: -0.368698
  constraint.torso: -0.747593
  constraint.clearance: -0.061321
  constraint.clearance_mid: -1.71742
  constraint.swing_descent: -3.69087
  constraint.impact_friction+: -0.83608
  constraint.impact_friction-: -0.0921707
  constraint.liftoff: -0.318197
  constraint.speed_min: -0.403699
