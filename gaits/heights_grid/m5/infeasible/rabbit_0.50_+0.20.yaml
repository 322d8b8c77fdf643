format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.64273588226042588
  theta_minus: 0.071153296248336967
bezier:
  degree: 5
  coefficients:
    q31: [-1.1867854786593521, -2.2816100835112252, 0.156290941358462, 0.063209643932746432, 0.3191544532962019, -0.20221424786596487]
    q32: [-0.20221424786596487, -0.97423328878986615, 1.2107294074906942, 0.51356389271937575, -1.5, -1.1867854786593521]
    q41: [0.77971954734027238, 0.4300195890270132, 1.5369216316285517e-13, 0, 1.3980931992408316, 0.23835544277102372]
    q42: [0.23835544277102372, -0.92629403336153349, 1.7999999999999643, 1.8, 1.7874622997235621, 0.77971954734027238]
properties:
  dtheta_plus: 0
  step_length: 0.49999999999999978
  step_height: 0.20000000000000001
  step_duration: 713889.17850876111
  speed: 7.0038882091537908e-07
  max_abs_torque: 264.03148572447225
  min_normal_force_mg: 0.15916213061974038
  max_friction_ratio: 4.9715897960365494
  swing_clearance_mid: 0.2274885150567037
  cost_of_transport: 2.0732246471338818
  torque_cost: 27268873390.823425
  zero_dynamics_eigenvalue: 0.62671166671686174
  impact_friction_ratio: 0.017949069162962263
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m5 (step 0.5 m, height 0.2 m, degree 5, started from rabbit_0.50_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:30Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 1.85372e+10
  max_constraint_violation: 37.0654
  feasible: false
  evaluations: 1954
  seconds: 0.967098
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: 0.2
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
  constraint.periodicity: -1.02766
  constraint.eigenvalue: -0.273288
  constraint.phase_velocity: 37.0654
  constraint.torque_q31: 2.01034
  constraint.torque_q32: -0.16181
  constraint.torque_q41: 1.17933e-05
  constraint.torque_q42: -0.959715
  constraint.normal_force: 0.035009
  constraint.friction+: 0.0523689
  constraint.friction-: 0.987344
  constraint.torso: -0.000740018
  constraint.clearance: 0.147829
  constraint.corner_current_back: -3.51489
  constraint.corner_target_near: -1.95742
  constraint.clearance_mid: -3.54977
  constraint.swing_descent: -37.0222
  constraint.impact_friction+: -0.481973
  constraint.impact_friction-: -0.517866
  constraint.liftoff: -0.367339
  constraint.speed_min: 0.999996
