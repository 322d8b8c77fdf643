format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.51097362790255973
  theta_minus: -0.029489957034092129
bezier:
  degree: 5
  coefficients:
    q31: [-1.2471512248225916, -2.0807385684842332, -0.28712129276155907, -0.28796709265931525, 0.2838754515147669, -0.40984609340255795]
    q32: [-0.40984609340255795, -1.4044080562476, -0.66241889069119164, -1.4136265768117433, -1.499999999999982, -1.2471512248225916]
    q41: [1.2000012, 1.4830331395522685, 0, 0, 0, 0.48835827889686756]
    q42: [0.48835827889686756, 1.1144166304925593, 1.8, 1.8, 1.8, 1.2000012]
properties:
  dtheta_plus: 0
  step_length: 0.29999999999999988
  step_height: 0.20000000000000001
  step_duration: 481483.6708684683
  speed: 6.2307408984167582e-07
  max_abs_torque: 69.97499953385892
  min_normal_force_mg: 0.11206958896138282
  max_friction_ratio: 1.8368482291509094
  swing_clearance_mid: 0.23084271624448383
  cost_of_transport: 1.187315931791411
  torque_cost: 3529077885.1937509
  zero_dynamics_eigenvalue: 0.44376658064283725
  impact_friction_ratio: 0.1855902973567177
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.3 m, height 0.2 m, degree 5, started from rabbit_0.30_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:18Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 3.23657e+09
  max_constraint_violation: 138.104
  feasible: false
  evaluations: 256
  seconds: 0.0879355
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.3
  settings.step_height: 0.2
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
  constraint.periodicity: -1.9977
  constraint.eigenvalue: -0.456233
  constraint.phase_velocity: 138.104
  constraint.torque_q31: -0.782519
  constraint.torque_q32: -0.921165
  constraint.torque_q41: -0.864575
  constraint.torque_q42: -0.99535
  constraint.normal_force: 0.0824175
  constraint.friction+: -0.234699
  constraint.friction-: 0.167702
  constraint.torso: -0.29793
  constraint.contact_pull: -0.117583
  constraint.reach: 0.0186383
  constraint.clearance: 0.236967
  constraint.corner_current_back: -4.82016
  constraint.corner_target_near: -2.49485
  constraint.clearance_mid: -3.61685
  constraint.swing_descent: -32.6696
  constraint.touchdown_forward: -15.0398
  constraint.impact_friction+: -0.309131
  constraint.impact_friction-: -0.67408
  constraint.liftoff: -0.250815
  constraint.speed_min: 0.999998
