format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.22081823852370389
  theta_minus: 0.4200498183494904
bezier:
  degree: 5
  coefficients:
    q31: [-0.25442950604656955, 0.0060391037875542897, 0.057182741946316798, 0.054114385081850125, 0.24492919680278508, 0.38598046284936305]
    q32: [0.38598046284936305, 0.36659615076241597, -0.1742191271743643, -0.91277770791880375, -0.69051174879470312, -0.25442950604656955]
    q41: [0.15243287165251826, -0.047505101735787952, 0, 0, 4.7322777851032099e-17, 0.15334904760704168]
    q42: [0.15334904760704168, 0.45946147189008713, 1.8, 1.8, 1.195767387054844, 0.15243287165251826]
properties:
  dtheta_plus: 1.1822772702398965
  step_length: 0.49999999999999989
  step_height: -0.050000000000000003
  step_duration: 0.70274117447968076
  speed: 0.7114995081513571
  max_abs_torque: 23.024001214207164
  min_normal_force_mg: 0.62810851577464255
  max_friction_ratio: 0.5000131783497529
  swing_clearance_mid: 0.2156861675672338
  cost_of_transport: 0.15771376900851802
  torque_cost: 89.115568619567568
  zero_dynamics_eigenvalue: 0.50639409335486463
  impact_friction_ratio: 0.32151235064945244
  liftoff_velocity: 0.64444281589438535
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.5 m, height -0.05 m, degree 5, started from rabbit_0.50.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:25Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 89.1156
  max_constraint_violation: 8.28828e-06
  feasible: true
  evaluations: 792
  seconds: 0.127355
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
  settings.reach_R1: 0.5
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
  constraint.periodicity: -8.92681e-08
  constraint.eigenvalue: -0.393606
  constraint.phase_velocity: -9.22349
  constraint.torque_q31: -0.998119
  constraint.torque_q32: -0.995949
  constraint.torque_q41: -0.999104
  constraint.torque_q42: -0.97644
  constraint.normal_force: -0.428108
  constraint.friction+: 8.28828e-06
  constraint.friction-: -0.377537
  constraint.torso: -0.91642
  constraint.reach: -0.4
  constraint.clearance: 9.06498e-07
  constraint.corner_previous_front: -0.574805
  constraint.corner_current_front: -3.22282
  constraint.clearance_mid: -3.31372
  constraint.swing_descent: -2.61928
  constraint.impact_friction+: -0.782084
  constraint.impact_friction-: -0.169921
  constraint.liftoff: -0.331351
  constraint.speed_min: -1.37167
