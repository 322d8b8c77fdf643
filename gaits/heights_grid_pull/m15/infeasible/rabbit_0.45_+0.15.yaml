format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.38150872940157599
  theta_minus: 0.26152683725400483
bezier:
  degree: 5
  coefficients:
    q31: [-1.2405099056240307, -1.9777062309728815, -0.96173563575627519, 0.26469600995468273, 0.39223417011426648, -0.15851647276173222]
    q32: [-0.15851647276173222, -0.92955944900480336, 1.5, -0.82403612655088609, -1.5, -1.2405099056240307]
    q41: [1.2000012, 1.5176118888469812, 0, 0.82528048938605347, 0, 0.32208546758656442]
    q42: [0.32208546758656442, 0.73012785937670965, 1.8, 1.8, 1.7999999966749618, 1.2000012]
properties:
  dtheta_plus: 0.4102646912255688
  step_length: 0.44999999999999984
  step_height: 0.14999999999999999
  step_duration: 424404.2690643401
  speed: 1.0603097866854383e-06
  max_abs_torque: 129.45168082838563
  min_normal_force_mg: 0.95247482197776279
  max_friction_ratio: 0.35270877307254994
  swing_clearance_mid: 0.35478478387925
  cost_of_transport: 1.0785123374787324
  torque_cost: 3665974622.5541415
  zero_dynamics_eigenvalue: 0.44964407217269731
  impact_friction_ratio: 0.29287994531603584
  liftoff_velocity: 0.060288100794260141
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 15 kg) (step 0.45 m, height 0.15 m, degree 5, started from rabbit_0.45_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:42:48Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 20835.2
  max_constraint_violation: 0.16783
  feasible: false
  evaluations: 1296
  seconds: 0.227433
  nlopt_status: 3
  settings.step_length: 0.45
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
  constraint.periodicity: -0.16783
  constraint.eigenvalue: -0.450356
  constraint.phase_velocity: -0.0405735
  constraint.torque_q31: -0.0301588
  constraint.torque_q32: -0.710263
  constraint.torque_q41: 3.39876e-06
  constraint.torque_q42: -0.966643
  constraint.normal_force: -0.686842
  constraint.friction+: -0.198376
  constraint.friction-: 0.011842
  constraint.torso: 0.0266913
  constraint.contact_pull: 0.00574022
  constraint.reach: 0.00431424
  constraint.clearance: 0.0339456
  constraint.corner_current_back: -4.61355
  constraint.corner_target_near: -2.07187
  constraint.clearance_mid: -6.0957
  constraint.swing_descent: -21.5061
  constraint.touchdown_forward: -11.631
  constraint.impact_friction+: -0.19877
  constraint.impact_friction-: -0.760916
  constraint.liftoff: -0.11469
  constraint.speed_min: 0.0189219
