format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22010893194124476
  theta_minus: 0.42100888045500529
bezier:
  degree: 5
  coefficients:
    q31: [-0.25942789456027898, -0.0094988104190207867, 0.064677476299568715, 0.10510790992737626, 0.2699139351031335, 0.38806914261773223]
    q32: [0.38806914261773223, 0.36488294479422267, -0.15367916684034572, -0.82801129457318567, -0.6484566078106937, -0.25942789456027898]
    q41: [0.16867856372014278, -0.028926254229280218, 3.7530547585180353e-17, 0, 0, 0.15592011415662041]
    q42: [0.15592011415662041, 0.44876183071474185, 1.8, 1.8, 1.1696165274026142, 0.16867856372014278]
properties:
  dtheta_plus: 1.194132414921786
  step_length: 0.5
  step_height: -0.050000000000000003
  step_duration: 0.68605551970307432
  speed: 0.72880398982344841
  max_abs_torque: 19.303215464134254
  min_normal_force_mg: 0.57297557969915525
  max_friction_ratio: 0.50001373622111689
  swing_clearance_mid: 0.21762646893850615
  cost_of_transport: 0.13685390032906405
  torque_cost: 76.376638893644412
  zero_dynamics_eigenvalue: 0.51095763924885329
  impact_friction_ratio: 0.35311636721041217
  liftoff_velocity: 0.65045186710055436
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out /tmp/heights_t6 (step 0.5 m, height -0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: e2a947f-dirty
  date: 2026-12-22T08:27:54Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 76.3767
  max_constraint_violation: 7.84803e-06
  feasible: true
  evaluations: 740
  seconds: 0.246828
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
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
  constraint.periodicity: 2.88271e-07
  constraint.eigenvalue: -0.389042
  constraint.phase_velocity: -10.2407
  constraint.torque_q31: -0.997919
  constraint.torque_q32: -0.997297
  constraint.torque_q41: -0.999147
  constraint.torque_q42: -0.983439
  constraint.normal_force: -0.372976
  constraint.friction+: 7.84803e-06
  constraint.friction-: -0.318278
  constraint.torso: -0.916189
  constraint.clearance: 9.28751e-07
  constraint.corner_previous_front: -0.613304
  constraint.corner_current_front: -3.15302
  constraint.clearance_mid: -3.35253
  constraint.swing_descent: -2.73794
  constraint.impact_friction+: -0.804436
  constraint.impact_friction-: -0.138502
  constraint.liftoff: -0.344407
