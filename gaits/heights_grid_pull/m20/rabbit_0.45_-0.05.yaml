format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.2283492180234889
  theta_minus: 0.35329148435864
bezier:
  degree: 5
  coefficients:
    q31: [-0.16033952904812024, -0.0077507918606877224, -0.05628774136236471, 0.094599030377537835, 0.073081657608813425, 0.18866450884350394]
    q32: [0.18866450884350394, 0.24316630619192398, -0.58118527029884637, -0.86910768644514658, -0.34311315436063583, -0.16033952904812024]
    q41: [0.013171601623722065, 0.0086102596498083706, 2.3293406049493259e-20, 0, 0.34414245163214024, 0.47844493060473148]
    q42: [0.47844493060473148, 0.62800492731828128, 1.4835641542694986, 0.78070465623395291, 0, 0.013171601623722065]
properties:
  dtheta_plus: 0.92895847540545795
  step_length: 0.44999999999999996
  step_height: -0.050000000000000003
  step_duration: 1.2897303597587424
  speed: 0.34891013970096602
  max_abs_torque: 39.449760637241241
  min_normal_force_mg: 1.1248254101900332
  max_friction_ratio: 0.38947960085836592
  swing_clearance_mid: 0.065457802745893023
  cost_of_transport: 0.1943426778727752
  torque_cost: 974.14802089485181
  zero_dynamics_eigenvalue: 0.54130367419035663
  impact_friction_ratio: 0.20209556602800768
  liftoff_velocity: 0.47917949664665715
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 20 kg) (step 0.45 m, height -0.05 m, degree 5, started from rabbit_0.45.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:44:07Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 974.148
  max_constraint_violation: 2.14626e-06
  feasible: true
  evaluations: 4086
  seconds: 0.662532
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.05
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
  constraint.periodicity: 1.91526e-07
  constraint.eigenvalue: -0.358696
  constraint.phase_velocity: -1.03096e-05
  constraint.torque_q31: -0.964928
  constraint.torque_q32: -0.945302
  constraint.torque_q41: -0.930832
  constraint.torque_q42: -0.993687
  constraint.normal_force: -0.928063
  constraint.friction+: -0.147712
  constraint.friction-: -0.491582
  constraint.torso: -0.869344
  constraint.contact_pull: 1.83917e-07
  constraint.reach: -0.351615
  constraint.clearance: 2.14626e-06
  constraint.corner_previous_front: 1.01299e-09
  constraint.corner_current_front: -1.05094
  constraint.clearance_mid: -0.309156
  constraint.swing_descent: -4.62689
  constraint.touchdown_forward: -1.32306
  constraint.impact_friction+: -0.688183
  constraint.impact_friction-: -0.292001
  constraint.liftoff: -0.327959
  constraint.speed_min: -0.163032
