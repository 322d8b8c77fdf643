format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.02795035134597753
  theta_minus: 0.43402571055260514
bezier:
  degree: 5
  coefficients:
    q31: [0.18950101219851628, 0.32592502733314743, 0.26486922670041263, 0.50414803539311648, 0.27813363784783013, 0.091456604963653654]
    q32: [0.091456604963653654, -0.089231772946074511, -0.36303809488851324, 0.030537374351935577, 0.1220028301620627, 0.18950101219851628]
    q41: [0.079959061733109141, -0.17103682524286401, 0.0024770697666745673, 0.31574657941662904, 0.82410012253880172, 1.2]
    q42: [1.2, 1.561426899026721, 1.8, 1.6747511006244422, 0.85559202000270274, 0.079959061733109141]
properties:
  dtheta_plus: 0.56831359116293323
  step_length: 0.29999999999999999
  step_height: -0.20000000000000001
  step_duration: 0.51778236540019895
  speed: 0.57939400807543362
  max_abs_torque: 20.266756160102645
  min_normal_force_mg: 0.19966174537292386
  max_friction_ratio: 0.46877650746914623
  swing_clearance_mid: 0.23973115947318932
  cost_of_transport: 0.48009534443133173
  torque_cost: 500.66929050502915
  zero_dynamics_eigenvalue: 0.28451485372487623
  impact_friction_ratio: 0.10980257022096132
  liftoff_velocity: 0.63209728180501945
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.3 m, height -0.2 m, degree 5, started from rabbit_0.30_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:13:55Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 500.669
  max_constraint_violation: 6.17219e-06
  feasible: true
  evaluations: 5834
  seconds: 0.995541
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: -2.79449e-06
  constraint.eigenvalue: -0.615485
  constraint.phase_velocity: -6.52596
  constraint.torque_q31: -0.983184
  constraint.torque_q32: -0.981752
  constraint.torque_q41: -0.982449
  constraint.torque_q42: -0.989363
  constraint.normal_force: 6.17219e-06
  constraint.friction+: -0.113269
  constraint.friction-: -0.00624397
  constraint.torso: -0.466108
  constraint.reach: -0.4
  constraint.clearance: -9.6633e-07
  constraint.corner_previous_front: -0.222843
  constraint.corner_current_front: -1.57249
  constraint.clearance_mid: -3.79462
  constraint.swing_descent: -10.9008
  constraint.impact_friction+: -0.606159
  constraint.impact_friction-: -0.387866
  constraint.liftoff: -0.37117
  constraint.speed_min: -0.931317
