format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 5
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.42055167814753402
  theta_minus: 0.025727813856407017
bezier:
  degree: 5
  coefficients:
    q31: [-1.2036947812855379, -2.1596834800975699, -0.17078386756300173, -0.34846166446148935, 0.21010587651588691, -0.46032267215946199]
    q32: [-0.46032267215946199, -1.6199896315417739, 0.50572480111080431, -1.3845613809385733, -1.4999999999999576, -1.2036947812855379]
    q41: [1.0813083710498312, 1.3788347937622265, 0, 0, 0, 0.48712313680556163]
    q42: [0.48712313680556163, 1.2156076725335372, 1.7999999999996295, 1.8, 1.7999999999998439, 1.0813083710498312]
properties:
  dtheta_plus: 0
  step_length: 0.30000000000000004
  step_height: 0.14999999999999999
  step_duration: 446279.49200393952
  speed: 6.7222448123910615e-07
  max_abs_torque: 68.369217291703933
  min_normal_force_mg: 0.23015724531004511
  max_friction_ratio: 0.88312805116628668
  swing_clearance_mid: 0.24396320203176683
  cost_of_transport: 1.1494569868374573
  torque_cost: 3170315366.1556535
  zero_dynamics_eigenvalue: 0.47992669125484222
  impact_friction_ratio: 0.20817782367948356
  liftoff_velocity: 0
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --touchdown-forward 0 --contact-pull-mass 200 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid_pull --loads 0,5,10,15,20 (load 5 kg) (step 0.3 m, height 0.15 m, degree 5, started from rabbit_0.30_+0.10.yaml)
  rcbf_version: 0.1.0
  git: 36f80cc-dirty
  date: 2026-12-22T13:41:44Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 2.54026e+09
  max_constraint_violation: 93.2749
  feasible: false
  evaluations: 1102
  seconds: 0.307518
  nlopt_status: 3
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
  constraint.periodicity: -1.1627
  constraint.eigenvalue: -0.420073
  constraint.phase_velocity: 93.2749
  constraint.torque_q31: -0.796927
  constraint.torque_q32: -0.923604
  constraint.torque_q41: -0.819232
  constraint.torque_q42: -0.993614
  constraint.normal_force: -0.0428449
  constraint.friction+: -0.249866
  constraint.friction-: 0.107378
  constraint.torso: -0.0847065
  constraint.contact_pull: -0.242845
  constraint.reach: 1.3004e-06
  constraint.clearance: 0.120237
  constraint.corner_current_back: -4.88655
  constraint.corner_target_near: -2.24759
  constraint.clearance_mid: -3.87926
  constraint.swing_descent: -33.8104
  constraint.touchdown_forward: -17.3899
  constraint.impact_friction+: -0.285697
  constraint.impact_friction-: -0.693314
  constraint.liftoff: -0.288776
  constraint.speed_min: 0.999997
