format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 20
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.12260925771523992
  theta_minus: 0.50137464875609572
bezier:
  degree: 5
  coefficients:
    q31: [-0.083428070875876503, 0.13549940050061743, -0.091541791409623763, 0.24372028236442966, 0.17790029751549769, 0.18346400433597862]
    q32: [0.18346400433597862, 0.061513813884139207, -0.83849282342890297, -0.58198122924168971, -0.3959099562343526, -0.083428070875876503]
    q41: [0.11012790769301556, -0.10778511919259798, 1.2571856232539418e-16, 0.11961958697115697, 0.53984011113100605, 0.82431157021197665]
    q42: [0.82431157021197665, 1.2220933208895901, 1.8, 1.8, 1.0811766029770116, 0.11012790769301556]
properties:
  dtheta_plus: 0.86297091865205577
  step_length: 0.45000000000000001
  step_height: -0.14999999999999999
  step_duration: 0.64222531585234643
  speed: 0.70068866625534765
  max_abs_torque: 25.54599027851647
  min_normal_force_mg: 0.19598768561695323
  max_friction_ratio: 0.28028646067381008
  swing_clearance_mid: 0.22617237150709277
  cost_of_transport: 0.265731274933794
  torque_cost: 199.84802629063154
  zero_dynamics_eigenvalue: 0.28817521945592378
  impact_friction_ratio: 0.18285659200846405
  liftoff_velocity: 0.72729653949780204
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 20 kg) (step 0.45 m, height -0.15 m, degree 5, started from rabbit_0.45_-0.10.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:23Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 199.847
  max_constraint_violation: 8.9946e-06
  feasible: true
  evaluations: 647
  seconds: 0.105347
  nlopt_status: 3
  settings.step_length: 0.45
  settings.step_height: -0.15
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
  constraint.periodicity: -8.9946e-06
  constraint.eigenvalue: -0.611825
  constraint.phase_velocity: -8.13467
  constraint.torque_q31: -0.996575
  constraint.torque_q32: -0.984495
  constraint.torque_q41: -0.980773
  constraint.torque_q42: -0.970996
  constraint.normal_force: 5.6037e-06
  constraint.friction+: -0.0794869
  constraint.friction-: -0.11354
  constraint.torso: -0.842925
  constraint.reach: -0.4
  constraint.clearance: -1.34255e-07
  constraint.corner_previous_front: -0.0633424
  constraint.corner_current_front: -3.73938
  constraint.clearance_mid: -3.52345
  constraint.swing_descent: -5.89144
  constraint.impact_friction+: -0.671719
  constraint.impact_friction-: -0.311971
  constraint.liftoff: -0.324298
  constraint.speed_min: -1.33564
