format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.40101411057066433
  theta_minus: 0.31649849255353529
bezier:
  degree: 5
  coefficients:
    q31: [-1.0919268420757442, -1.3786426727704062, -0.54227964399044915, 0.45554954020038196, -0.20847703128596995, -0.12752733606715888]
    q32: [-0.12752733606715888, -0.31886099492047043, -0.11167526630154041, -0.71290157247378105, -1.5, -1.0919268420757442]
    q41: [0.53761669217393215, 0.88710328971039776, 7.3861273000574999e-22, 1.5767916418624011e-17, 2.6758109616942254e-19, 0.04384288640516075]
    q42: [0.04384288640516075, 0.19615785655985157, 1.8, 1.7999999999999976, 1.4241976674064947, 0.53761669217393215]
properties:
  dtheta_plus: 0.81385301345637107
  step_length: 0.54999999999999982
  step_height: 0.050000000000000003
  step_duration: 1.3305960956425191
  speed: 0.41334857497414756
  max_abs_torque: 70.388220713250661
  min_normal_force_mg: 0.90495871518601689
  max_friction_ratio: 0.4999999734799917
  swing_clearance_mid: 0.21336753043354681
  cost_of_transport: 0.32705350334190364
  torque_cost: 2651.2406755862717
  zero_dynamics_eigenvalue: 0.50392116643938345
  impact_friction_ratio: 0.30479458160697065
  liftoff_velocity: 0.2564382896442145
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.55 m, height 0.05 m, degree 5, started from rabbit_0.55.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:44Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2651.23
  max_constraint_violation: 2.48494e-06
  feasible: true
  evaluations: 631
  seconds: 0.100408
  nlopt_status: 3
  settings.step_length: 0.55
  settings.step_height: 0.05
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
  constraint.periodicity: -2.48494e-06
  constraint.eigenvalue: -0.396079
  constraint.phase_velocity: -1.14954
  constraint.torque_q31: -0.780065
  constraint.torque_q32: -0.937606
  constraint.torque_q41: -0.923723
  constraint.torque_q42: -0.988278
  constraint.normal_force: -0.704958
  constraint.friction+: 4.82085e-07
  constraint.friction-: -0.34107
  constraint.torso: -0.161255
  constraint.reach: -0.4
  constraint.clearance: 4.81339e-10
  constraint.corner_current_back: -3.71767
  constraint.corner_target_near: -9.18035e-09
  constraint.clearance_mid: -3.26735
  constraint.swing_descent: -7.67093
  constraint.impact_friction+: -0.76983
  constraint.impact_friction-: -0.186725
  constraint.liftoff: -0.192741
  constraint.speed_min: -0.377859
