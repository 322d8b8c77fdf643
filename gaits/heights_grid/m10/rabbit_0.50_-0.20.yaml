format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.11652265814018811
  theta_minus: 0.60188394712924587
bezier:
  degree: 5
  coefficients:
    q31: [-0.069737854807334076, 0.16503516004844415, 0.0094184771356080384, 0.31497544574758507, 0.23791970545749647, 0.26210847207314708]
    q32: [0.26210847207314708, 0.1697055635575917, -0.65965937685000975, -0.428307522440243, -0.37938765497786792, -0.069737854807334076]
    q41: [0.13359454370226595, -0.12569889665278342, 2.614944232895715e-17, 0.25953763217157771, 0.65555437726257548, 0.90671510048017157]
    q42: [0.90671510048017157, 1.2198908291623793, 1.8, 1.8, 1.199859482596364, 0.13359454370226595]
properties:
  dtheta_plus: 0.91087411685558317
  step_length: 0.49999999999999994
  step_height: -0.20000000000000001
  step_duration: 0.64205689960848711
  speed: 0.77874718004726606
  max_abs_torque: 36.606865375830459
  min_normal_force_mg: 0.19895691530783857
  max_friction_ratio: 0.30765379387884639
  swing_clearance_mid: 0.23729919223550233
  cost_of_transport: 0.2825256351887957
  torque_cost: 233.71070279117941
  zero_dynamics_eigenvalue: 0.2449028958029095
  impact_friction_ratio: 0.1949158331625406
  liftoff_velocity: 0.68004461767420354
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.5 m, height -0.2 m, degree 5, started from rabbit_0.50_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:03Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 233.71
  max_constraint_violation: 9.31619e-06
  feasible: true
  evaluations: 613
  seconds: 0.0992421
  nlopt_status: 3
  settings.step_length: 0.5
  settings.step_height: -0.2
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
  constraint.periodicity: -9.31619e-06
  constraint.eigenvalue: -0.655097
  constraint.phase_velocity: -11.2678
  constraint.torque_q31: -0.994359
  constraint.torque_q32: -0.988692
  constraint.torque_q41: -0.990831
  constraint.torque_q42: -0.940441
  constraint.normal_force: 9.10844e-06
  constraint.friction+: -0.0806634
  constraint.friction-: -0.0940144
  constraint.torso: -0.810697
  constraint.reach: -0.4
  constraint.clearance: -3.13777e-07
  constraint.corner_previous_front: -0.0224083
  constraint.corner_current_front: -3.86882
  constraint.clearance_mid: -3.74598
  constraint.swing_descent: -6.08148
  constraint.impact_friction+: -0.68208
  constraint.impact_friction-: -0.299449
  constraint.liftoff: -0.257756
  constraint.speed_min: -1.59584
