format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.1506669910097031
  theta_minus: 0.73325250279631671
bezier:
  degree: 5
  coefficients:
    q31: [-0.097817227975767307, 0.12555467000002887, 0.31360635612504023, 0.46095934295467661, 0.59017689849058241, 0.72286785217909466]
    q32: [0.72286785217909466, 0.64891420529301769, 0.12479732389289784, -0.47153928907466514, -0.40808287344827576, -0.097817227975767307]
    q41: [0.15156017467020214, 0.027396240027080743, 0, 2.0736520631175906e-16, 0.15196443291769798, 0.2780290019725179]
    q42: [0.2780290019725179, 0.62241690763551871, 1.8, 1.8, 1.2795456797316167, 0.15156017467020214]
properties:
  dtheta_plus: 1.3949748243802729
  step_length: 0.65000000000000013
  step_height: -0.20000000000000001
  step_duration: 0.5785606610137658
  speed: 1.1234776987102042
  max_abs_torque: 35.293363700978865
  min_normal_force_mg: 0.19802598713147604
  max_friction_ratio: 0.50002607793384646
  swing_clearance_mid: 0.25678346173706967
  cost_of_transport: 0.16805339026017885
  torque_cost: 111.62547899347358
  zero_dynamics_eigenvalue: 0.30046704699639531
  impact_friction_ratio: 0.30434696979576548
  liftoff_velocity: 0.78416530471780976
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.65 m, height -0.2 m, degree 5, started from rabbit_0.65_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:09Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 111.625
  max_constraint_violation: 5.51357e-06
  feasible: true
  evaluations: 508
  seconds: 0.0826484
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: -1.81357e-06
  constraint.eigenvalue: -0.599533
  constraint.phase_velocity: -31.2745
  constraint.torque_q31: -0.996954
  constraint.torque_q32: -0.996481
  constraint.torque_q41: -0.998165
  constraint.torque_q42: -0.944639
  constraint.normal_force: 1.78272e-06
  constraint.friction+: 5.51357e-06
  constraint.friction-: -0.152464
  constraint.torso: -0.785617
  constraint.reach: -0.4
  constraint.clearance: 1.71749e-07
  constraint.corner_previous_front: -0.0955379
  constraint.corner_current_front: -3.68769
  constraint.clearance_mid: -4.13567
  constraint.swing_descent: -4.65995
  constraint.impact_friction+: -0.769498
  constraint.impact_friction-: -0.187176
  constraint.liftoff: -0.268837
  constraint.speed_min: -2.74493
