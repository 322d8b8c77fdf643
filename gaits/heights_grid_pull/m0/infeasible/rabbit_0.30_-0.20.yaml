format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: 0.012586613905154254
  theta_minus: 0.48848511134919731
bezier:
  degree: 5
  coefficients:
    q31: [0.20672552648555326, -0.093388302848807059, 0.44395127079790964, 0.42720038557634238, 0.46070617074281889, 0.28848342305419605]
    q32: [0.28848342305419605, 0.047297099075743088, 0.32300076303011777, -0.40127718835429421, 0.032634023346324752, 0.20672552648555326]
    q41: [0.41171999824919919, 0.65586858273990623, 0.77508685619014872, 0.90895731843899907, 0.98339718670484766, 1.2000012]
    q42: [1.2000012, 1.3553491403742752, 1.8, 1.7999999889096863, 0.99691618013435246, 0.41171999824919919]
properties:
  dtheta_plus: 0.90116974899441138
  step_length: 0.30000000000000004
  step_height: -0.20000000000000001
  step_duration: 0.2520228375011217
  speed: 1.1903683133424954
  max_abs_torque: 303.96479299769135
  min_normal_force_mg: -0.1476492488623207
  max_friction_ratio: 268.67287821832093
  swing_clearance_mid: 0.1551570411283848
  cost_of_transport: 2.758627766875239
  torque_cost: 55585.858550815079
  zero_dynamics_eigenvalue: 0.53571532881566042
  impact_friction_ratio: 0.16431502185514255
  liftoff_velocity: 0.41732739919263939
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 0 kg) (step 0.3 m, height -0.2 m, degree 5, started from rabbit_0.30_-0.15.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:43:20Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 13078.5
  max_constraint_violation: 1.6616
  feasible: false
  evaluations: 1051
  seconds: 0.277517
  nlopt_status: 3
  settings.step_length: 0.3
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
  constraint.periodicity: 1.6616
  constraint.eigenvalue: -0.364285
  constraint.phase_velocity: -3.43403
  constraint.torque_q31: -0.419479
  constraint.torque_q32: -0.768753
  constraint.torque_q41: -0.707309
  constraint.torque_q42: -0.978692
  constraint.normal_force: -0.127162
  constraint.friction+: 0.000207155
  constraint.friction-: 0.0522572
  constraint.torso: -0.101004
  constraint.contact_pull: 0.945554
  constraint.reach: -0.4
  constraint.clearance: 0.00212615
  constraint.corner_previous_front: -0.00193432
  constraint.corner_current_front: -2.77243
  constraint.clearance_mid: -2.10314
  constraint.swing_descent: -11.622
  constraint.touchdown_forward: 0.0154176
  constraint.impact_friction+: -0.331243
  constraint.impact_friction-: -0.655525
  constraint.liftoff: -0.208222
  constraint.speed_min: -1.19298
