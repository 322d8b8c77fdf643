format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.35542747035113209
  theta_minus: 0.21785521717822412
bezier:
  degree: 5
  coefficients:
    q31: [-1.2387387316939169, -1.8762217034215569, -0.92665952871844837, 0.068330978712326768, 0.30652469137779081, -0.24163145002700556]
    q32: [-0.24163145002700556, -0.96192541077690974, 1.4999999997683968, -0.85596827976411005, -1.5, -1.2387387316939169]
    q41: [1.199999999763506, 1.4453103547390358, 2.8396701613406239e-10, 0.97894325445927854, 0, 0.35235081148839581]
    q42: [0.35235081148839581, 0.76900341062272171, 1.8, 1.8, 1.7999999998512397, 1.199999999763506]
properties:
  dtheta_plus: 0.35836348092592069
  step_length: 0.40000000000000002
  step_height: 0.14999999999999999
  step_duration: 435695.45645770727
  speed: 9.1807246109950614e-07
  max_abs_torque: 105.99998574216502
  min_normal_force_mg: 0.76501887161396476
  max_friction_ratio: 0.39627939593286748
  swing_clearance_mid: 0.35503262132482649
  cost_of_transport: 1.0632210288947948
  torque_cost: 3710828682.9233518
  zero_dynamics_eigenvalue: 0.45001393574058296
  impact_friction_ratio: 0.31875063312038432
  liftoff_velocity: 0.07165885530359821
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.4 m, height 0.15 m, degree 5, started from rabbit_0.40_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:53Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 17784.6
  max_constraint_violation: 0.334986
  feasible: false
  evaluations: 1834
  seconds: 0.511957
  nlopt_status: 3
  settings.step_length: 0.4
  settings.step_height: 0.15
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
  constraint.periodicity: -0.279791
  constraint.eigenvalue: -0.449986
  constraint.phase_velocity: 0.334986
  constraint.torque_q31: -0.22555
  constraint.torque_q32: -0.583776
  constraint.torque_q41: 6.76635e-05
  constraint.torque_q42: -0.942691
  constraint.normal_force: -0.453514
  constraint.friction+: 0.00208878
  constraint.friction-: 0.00364805
  constraint.torso: 0.000518983
  constraint.contact_pull: -0.0279633
  constraint.reach: 1.79806e-09
  constraint.clearance: 0.048373
  constraint.corner_current_back: -4.55521
  constraint.corner_target_near: -1.90098
  constraint.clearance_mid: -6.10065
  constraint.swing_descent: -22.862
  constraint.touchdown_forward: -12.8435
  constraint.impact_friction+: -0.172689
  constraint.impact_friction-: -0.78008
  constraint.liftoff: -0.163117
  constraint.speed_min: 0.0821568
