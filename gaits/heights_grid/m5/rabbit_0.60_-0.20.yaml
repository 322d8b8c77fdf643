format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12889732659470193
  theta_minus: 0.69917769537848162
bezier:
  degree: 5
  coefficients:
    q31: [-0.043717704874042779, 0.18120650722239676, 0.22445865285249794, 0.5151322080348314, 0.50675401490786331, 0.59119827021340743]
    q32: [0.59119827021340743, 0.52647876781439162, -0.11076229579140166, -0.34957299034998074, -0.34388583325710559, -0.043717704874042779]
    q41: [0.13610230715857222, -0.013564551952944814, 4.1854544901795149e-17, 0.015755307888211317, 0.34009768403495766, 0.52242040093003894]
    q42: [0.52242040093003894, 0.8336379040732057, 1.8, 1.8, 1.2601813341623365, 0.13610230715857222]
properties:
  dtheta_plus: 1.3015506145458702
  step_length: 0.60000000000000031
  step_height: -0.20000000000000001
  step_duration: 0.56079204044927222
  speed: 1.0699153281835403
  max_abs_torque: 36.902657891851476
  min_normal_force_mg: 0.19691481601276484
  max_friction_ratio: 0.41088166114779595
  swing_clearance_mid: 0.2555171115428303
  cost_of_transport: 0.20134932298149494
  torque_cost: 150.29322616859722
  zero_dynamics_eigenvalue: 0.3023329559929
  impact_friction_ratio: 0.25601879154593338
  liftoff_velocity: 0.77460919632748604
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 5 kg) (step 0.6 m, height -0.2 m, degree 5, started from rabbit_0.60_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:27Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 150.293
  max_constraint_violation: 8.03433e-06
  feasible: true
  evaluations: 579
  seconds: 0.0940297
  nlopt_status: 3
  settings.step_length: 0.6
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
  constraint.periodicity: -8.03433e-06
  constraint.eigenvalue: -0.597667
  constraint.phase_velocity: -27.8173
  constraint.torque_q31: -0.996106
  constraint.torque_q32: -0.99454
  constraint.torque_q41: -0.990496
  constraint.torque_q42: -0.939475
  constraint.normal_force: 5.08463e-06
  constraint.friction+: -0.0263506
  constraint.friction-: -0.131939
  constraint.torso: -0.744615
  constraint.reach: -0.4
  constraint.clearance: -3.27171e-07
  constraint.corner_previous_front: -0.044525
  constraint.corner_current_front: -3.7458
  constraint.clearance_mid: -4.11034
  constraint.swing_descent: -4.99112
  constraint.impact_friction+: -0.732397
  constraint.impact_friction-: -0.236358
  constraint.liftoff: -0.271808
  constraint.speed_min: -2.5664
