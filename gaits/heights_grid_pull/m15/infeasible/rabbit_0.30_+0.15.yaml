format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.35591103891035669
  theta_minus: 0.087197043342208153
bezier:
  degree: 5
  coefficients:
    q31: [-1.0258139893124885, -1.6007526851258356, 0.056105129856000656, 0.14778015002316316, 0.25134824436408132, -0.23316163924850997]
    q32: [-0.23316163924850997, -0.95920314067233869, 1.332269505956158, -0.050550029257429248, -1.4999999999859537, -1.0258139893124885]
    q41: [1.1717479127768706, 1.4778884770221181, 0, 0, 0, 0.47265937715404321]
    q42: [0.47265937715404321, 1.1107551174398032, 1.8, 1.8, 1.8, 1.1717479127768706]
properties:
  dtheta_plus: 0
  step_length: 0.30000000000000004
  step_height: 0.14999999999999999
  step_duration: 443108.082252566
  speed: 6.7703572111556263e-07
  max_abs_torque: 85.288809831140469
  min_normal_force_mg: 0.37460804630374783
  max_friction_ratio: 0.2804528225780501
  swing_clearance_mid: 0.36674612918157823
  cost_of_transport: 1.2183710946296378
  torque_cost: 3366427736.0298629
  zero_dynamics_eigenvalue: 0.4860577995959604
  impact_friction_ratio: 0.3412676107127855
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.3 m, height 0.15 m, degree 5, started from rabbit_0.30_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:37Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2.08177e+09
  max_constraint_violation: 37.6757
  feasible: false
  evaluations: 1361
  seconds: 0.377636
  nlopt_status: "stopped: nlopt roundoff-limited"
  settings.step_length: 0.3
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
  constraint.periodicity: -1.1995
  constraint.eigenvalue: -0.413942
  constraint.phase_velocity: 37.6757
  constraint.torque_q31: -0.922332
  constraint.torque_q32: -0.948867
  constraint.torque_q41: -0.353163
  constraint.torque_q42: -0.988383
  constraint.normal_force: -0.178707
  constraint.friction+: -0.155368
  constraint.friction-: -0.15769
  constraint.torso: -0.613645
  constraint.contact_pull: -0.378707
  constraint.reach: 2.44942e-05
  constraint.clearance: 0.145192
  constraint.corner_current_back: -4.74838
  constraint.corner_target_near: -1.46184
  constraint.clearance_mid: -6.33492
  constraint.swing_descent: -32.3721
  constraint.touchdown_forward: -22.2538
  constraint.impact_friction+: -0.150225
  constraint.impact_friction-: -0.796181
  constraint.liftoff: -0.188655
  constraint.speed_min: 0.999997
