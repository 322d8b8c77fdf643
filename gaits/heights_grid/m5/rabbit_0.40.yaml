format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.2362335315531143
  theta_minus: 0.27157786385973259
bezier:
  degree: 5
  coefficients:
    q31: [-0.46476483051839995, -0.29004668173251935, -0.14098250502775783, 0.090674189233743777, 0.035427546192171804, 0.15550826599509288]
    q32: [0.15550826599509288, 0.18521890319144396, 0.14335941825548679, -0.72389105817504784, -0.80996646385945537, -0.46476483051839995]
    q41: [0.27506227752405527, 0.12444948243471318, 3.2295672212911969e-20, 3.9010017682502075e-18, 3.6062751295937686e-17, 0.050138875322763399]
    q42: [0.050138875322763399, 0.15744534813698799, 0.43247041280806842, 1.8, 1.1277078164134116, 0.27506227752405527]
properties:
  dtheta_plus: 0.93361030383064836
  step_length: 0.40000000000000013
  step_duration: 0.86863689810659916
  speed: 0.46049160572374409
  max_abs_torque: 18.99146093891353
  min_normal_force_mg: 0.80771460380154581
  max_friction_ratio: 0.37131116135228148
  swing_clearance_mid: 0.10046778798682865
  cost_of_transport: 0.13010643824641094
  torque_cost: 168.34844792708094
  zero_dynamics_eigenvalue: 0.66826436428584168
  impact_friction_ratio: 0.38632063701250219
  liftoff_velocity: 0.4251405870095295
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.4 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:10Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 168.348
  max_constraint_violation: 2.83534e-06
  feasible: true
  evaluations: 649
  seconds: 0.100656
  nlopt_status: 3
  settings.step_length: 0.4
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
  constraint.periodicity: -2.83534e-06
  constraint.eigenvalue: -0.231736
  constraint.phase_velocity: -2.88109
  constraint.torque_q31: -0.98397
  constraint.torque_q32: -0.988195
  constraint.torque_q41: -0.994731
  constraint.torque_q42: -0.995632
  constraint.normal_force: -0.607713
  constraint.friction+: -0.103943
  constraint.friction-: -0.30057
  constraint.torso: -0.836797
  constraint.reach: -0.4
  constraint.clearance: -4.25224e-07
  constraint.clearance_mid: -1.00936
  constraint.swing_descent: -3.39172
  constraint.impact_friction+: -0.82677
  constraint.impact_friction-: -0.106041
  constraint.liftoff: -0.335822
  constraint.speed_min: -0.534992
