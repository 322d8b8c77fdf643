format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.26836375345324287
  theta_minus: 0.58018492710781178
bezier:
  degree: 5
  coefficients:
    q31: [-0.36909475115947882, -0.20499507901433109, 0.038164317787455146, 0.13923425119102498, 0.31341941522264893, 0.54563348774670239]
    q32: [0.54563348774670239, 0.46879540038773032, -0.0040481551134164016, -0.80692526418157073, -0.80235827892538159, -0.36909475115947882]
    q41: [0.1551276724096444, 0.022843767689026656, 0, 9.9439878650553785e-16, 0, 0.022768555719391261]
    q42: [0.022768555719391261, 0.27769033520663139, 1.8, 1.7999999999999998, 1.3302946401398008, 0.1551276724096444]
properties:
  dtheta_plus: 1.1407015884205565
  step_length: 0.64999999999999991
  step_height: -0.10000000000000001
  step_duration: 0.83133808509174933
  speed: 0.78187203456252541
  max_abs_torque: 24.311129296505285
  min_normal_force_mg: 0.41679929140477667
  max_friction_ratio: 0.50001895774467375
  swing_clearance_mid: 0.23902754460985468
  cost_of_transport: 0.16563186178047465
  torque_cost: 154.40347408431796
  zero_dynamics_eigenvalue: 0.37390130596322074
  impact_friction_ratio: 0.38465616360668636
  liftoff_velocity: 0.63503556585706378
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 10 kg) (step 0.65 m, height -0.1 m, degree 5, started from rabbit_0.65_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:09Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 154.404
  max_constraint_violation: 7.95019e-06
  feasible: true
  evaluations: 547
  seconds: 0.0879521
  nlopt_status: 3
  settings.step_length: 0.65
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
  constraint.periodicity: 8.28472e-07
  constraint.eigenvalue: -0.526099
  constraint.phase_velocity: -10.7866
  constraint.torque_q31: -0.986509
  constraint.torque_q32: -0.992231
  constraint.torque_q41: -0.998573
  constraint.torque_q42: -0.973732
  constraint.normal_force: -0.2168
  constraint.friction+: 7.95019e-06
  constraint.friction-: -0.353577
  constraint.torso: -0.870302
  constraint.reach: -0.4
  constraint.clearance: 1.17168e-06
  constraint.corner_previous_front: -0.489879
  constraint.corner_current_front: -3.40698
  constraint.clearance_mid: -3.78055
  constraint.swing_descent: -2.61582
  constraint.impact_friction+: -0.825679
  constraint.impact_friction-: -0.107654
  constraint.liftoff: -0.268001
  constraint.speed_min: -1.60624
