format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.16144240841188212
  theta_minus: 0.35347451890833592
bezier:
  degree: 5
  coefficients:
    q31: [-0.1593022881372487, 0.058267097094783893, 0.14006927059965546, 0.15802244068468155, 0.26072665794913691, 0.24810645850421945]
    q32: [0.24810645850421945, 0.14215032743725292, -0.25493935644406351, -0.7491343510855214, -0.42795398750751723, -0.1593022881372487]
    q41: [0.16816295978615894, -0.036292271160851541, 6.9030901989903522e-18, 0, 0.09915238763362591, 0.38317932114365877]
    q42: [0.38317932114365877, 0.78370679121245568, 1.8, 1.8, 0.9492940380252356, 0.16816295978615894]
properties:
  dtheta_plus: 1.0031955710686655
  step_length: 0.40000000000000013
  step_height: -0.050000000000000003
  step_duration: 0.59834200854408714
  speed: 0.6685139841230574
  max_abs_torque: 8.7097932997359226
  min_normal_force_mg: 0.20000047482201552
  max_friction_ratio: 0.60004103098002082
  swing_clearance_mid: 0.21272200228607038
  cost_of_transport: 0.11040532978643931
  torque_cost: 49.960694458716688
  zero_dynamics_eigenvalue: 0.47822540657126539
  impact_friction_ratio: 0.314998390602444
  liftoff_velocity: 0.690418749549225
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights (step 0.4 m, height -0.05 m, degree 5, started from rabbit_0.40.yaml)
  rcbf_version: 0.1.0
  git: 90ac1b8-dirty
  date: 2026-12-22T07:15:51Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 49.9607
  max_constraint_violation: 8.13557e-06
  feasible: true
  evaluations: 766
  seconds: 0.119581
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: -0.05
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
  constraint.periodicity: 4.87412e-07
  constraint.eigenvalue: -0.421775
  constraint.phase_velocity: -9.42111
  constraint.torque_q31: -0.99881
  constraint.torque_q32: -0.996628
  constraint.torque_q41: -0.998186
  constraint.torque_q42: -0.997598
  constraint.normal_force: -7.26346e-07
  constraint.friction+: 8.13557e-06
  constraint.friction-: -0.240009
  constraint.clearance: 6.99706e-07
  constraint.corner_previous_front: -0.539476
  constraint.corner_current_front: -2.90794
  constraint.clearance_mid: -3.25444
  constraint.swing_descent: -4.35878
  constraint.impact_friction+: -0.872725
  constraint.impact_friction-: -0.271834
  constraint.liftoff: -0.43034
