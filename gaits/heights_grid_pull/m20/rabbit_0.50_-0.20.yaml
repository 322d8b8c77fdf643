format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22541627319365343
  theta_minus: 0.50736050035077085
bezier:
  degree: 5
  coefficients:
    q31: [-0.14739503497866646, -0.4718112922554128, 0.34595126285248495, 0.29909764914576481, 0.10528454719134203, 0.048496153934749264]
    q32: [0.048496153934749264, -0.51375674119949899, -0.70037755036622595, -0.61832608671680522, -0.42098398594912312, -0.14739503497866646]
    q41: [0.11978924784994341, -0.16538930324767157, 0.0001070185559547295, 0.58569030998287286, 0.98169749593713551, 1.1935604171119605]
    q42: [1.1935604171119605, 1.379915057541538, 1.6822496579451764, 0.92910058642821758, 0.6955361348499256, 0.11978924784994341]
properties:
  dtheta_plus: 0.42615155974739494
  step_length: 0.5
  step_height: -0.20000000000000001
  step_duration: 1.5385983042073981
  speed: 0.32497111080437119
  max_abs_torque: 99.47138307463328
  min_normal_force_mg: 1.1241098912911809
  max_friction_ratio: 0.35926528634078003
  swing_clearance_mid: 0.1225357611527263
  cost_of_transport: 0.58785092080207135
  torque_cost: 6090.9931587719548
  zero_dynamics_eigenvalue: 0.38089335895216242
  impact_friction_ratio: 0.16757519434637894
  liftoff_velocity: 0.33695923535372163
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.5 m, height -0.2 m, degree 5, started from rabbit_0.50_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:11Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 6090.97
  max_constraint_violation: 6.9643e-06
  feasible: true
  evaluations: 2907
  seconds: 0.47299
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -5.689e-06
  constraint.eigenvalue: -0.519107
  constraint.phase_velocity: -0.000360846
  constraint.torque_q31: -0.839335
  constraint.torque_q32: -0.98296
  constraint.torque_q41: -0.561631
  constraint.torque_q42: -0.992551
  constraint.normal_force: -0.92411
  constraint.friction+: -0.158201
  constraint.friction-: -0.541812
  constraint.torso: -0.58693
  constraint.contact_pull: 6.9643e-06
  constraint.reach: -0.305556
  constraint.clearance: 8.98814e-09
  constraint.corner_previous_front: 5.96414e-07
  constraint.corner_current_front: -2.8373
  constraint.clearance_mid: -1.45072
  constraint.swing_descent: -6.98464
  constraint.touchdown_forward: -6.54254e-08
  constraint.impact_friction+: -0.658395
  constraint.impact_friction-: -0.327853
  constraint.liftoff: -0.190636
  constraint.speed_min: -0.0833047
