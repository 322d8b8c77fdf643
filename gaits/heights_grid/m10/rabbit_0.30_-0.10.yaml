format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.09722570485659425
  theta_minus: 0.30984547282419778
bezier:
  degree: 5
  coefficients:
    q31: [-0.071307869728274159, 0.10042126458457826, -0.020668481030849385, 0.19541699406123536, 0.04749933606918369, -0.028849888443091054]
    q32: [-0.028849888443091054, -0.1841328971848481, -0.75052444354462533, -0.57361314661782914, -0.29099108362448162, -0.071307869728274159]
    q41: [0.11592059202284939, -0.079801835568481042, 1.2716489988976535e-17, 0.04162360190100832, 0.51481284562435237, 0.84514698481406714]
    q42: [0.84514698481406714, 1.2639588976477101, 1.7999999999999998, 1.7182098278296221, 0.80525013554295255, 0.11592059202284939]
properties:
  dtheta_plus: 0.63916769578195165
  step_length: 0.29999999999999993
  step_height: -0.10000000000000001
  step_duration: 0.59678710703810522
  speed: 0.50269182504447896
  max_abs_torque: 21.718402676035382
  min_normal_force_mg: 0.19954090176144165
  max_friction_ratio: 0.22044240684259622
  swing_clearance_mid: 0.20951864684822866
  cost_of_transport: 0.23119893019784063
  torque_cost: 130.26593959525081
  zero_dynamics_eigenvalue: 0.35346219260215528
  impact_friction_ratio: 0.15790483739306146
  liftoff_velocity: 0.70639271115238689
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.3 m, height -0.1 m, degree 5, started from rabbit_0.30_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:13:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 130.265
  max_constraint_violation: 3.88548e-06
  feasible: true
  evaluations: 2664
  seconds: 0.441324
  nlopt_status: 3
  settings.step_length: 0.3
  settings.step_height: -0.1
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
  constraint.periodicity: -3.88548e-06
  constraint.eigenvalue: -0.546538
  constraint.phase_velocity: -4.25787
  constraint.torque_q31: -0.999168
  constraint.torque_q32: -0.99492
  constraint.torque_q41: -0.979036
  constraint.torque_q42: -0.995892
  constraint.normal_force: 1.8123e-06
  constraint.friction+: -0.0676402
  constraint.friction-: -0.132125
  constraint.torso: -0.860203
  constraint.reach: -0.4
  constraint.clearance: -4.37737e-08
  constraint.corner_previous_front: -0.278952
  constraint.corner_current_front: -2.71604
  constraint.clearance_mid: -3.19037
  constraint.swing_descent: -8.25572
  constraint.impact_friction+: -0.649853
  constraint.impact_friction-: -0.337908
  constraint.liftoff: -0.489706
  constraint.speed_min: -0.675645
