format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29518314837706466
  theta_minus: 0.57615483154063607
bezier:
  degree: 5
  coefficients:
    q31: [-0.086357438175482859, -1.5118866340992363, 1.0016371147514862, 0.72093779684212933, 0.54070468662254123, 0.22974642875060797]
    q32: [0.22974642875060797, -1.2340118734756964, 0.0023793349061654034, 0.078763104350625932, 0.20525126855468415, -0.086357438175482859]
    q41: [0.026535820624999554, 0.11291441517565488, 1.1441130700251914e-19, 0.62883611339276935, 0.9430108176594485, 1.1370040466082194]
    q42: [1.1370040466082194, 1.2567953850886897, 1.8, 0.35410344903170698, 1.3644323832195985e-14, 0.026535820624999554]
properties:
  dtheta_plus: 0.4212025248521703
  step_length: 0.59999999999999998
  step_height: -0.20000000000000001
  step_duration: 1.5073540054900485
  speed: 0.39804849943324155
  max_abs_torque: 70.262300630241327
  min_normal_force_mg: 0.77999015176973607
  max_friction_ratio: 0.34156251325726661
  swing_clearance_mid: 0.063000989746395175
  cost_of_transport: 0.4561478525149591
  torque_cost: 3782.2236306428827
  zero_dynamics_eigenvalue: 0.50171559035817215
  impact_friction_ratio: 0.26083907434543346
  liftoff_velocity: 0.28484002698459743
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.6 m, height -0.2 m, degree 5, started from rabbit_0.60_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:44Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3782.2
  max_constraint_violation: 7.39542e-06
  feasible: true
  evaluations: 1091
  seconds: 0.254429
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.2
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
  settings.speed_min: 0.3
  settings.contact_pull_mass: 200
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
  constraint.periodicity: -4.54058e-06
  constraint.eigenvalue: -0.398284
  constraint.phase_velocity: -1.28834
  constraint.torque_q31: -0.893485
  constraint.torque_q32: -0.987692
  constraint.torque_q41: -0.780784
  constraint.torque_q42: -0.998176
  constraint.normal_force: -0.57999
  constraint.friction+: -0.12358
  constraint.friction-: -0.320989
  constraint.torso: -0.00331947
  constraint.contact_pull: 7.39542e-06
  constraint.reach: -0.355357
  constraint.clearance: 1.19538e-11
  constraint.corner_previous_front: 7.96052e-10
  constraint.corner_current_front: -1.78671
  constraint.clearance_mid: -0.26002
  constraint.swing_descent: -6.14281
  constraint.touchdown_forward: -0.481032
  constraint.impact_friction+: -0.736207
  constraint.impact_friction-: -0.231418
  constraint.liftoff: -0.178217
  constraint.speed_min: -0.327104
