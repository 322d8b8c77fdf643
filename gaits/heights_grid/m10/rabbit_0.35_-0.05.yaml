format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 10
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.14212691781941972
  theta_minus: 0.30995036700705475
bezier:
  degree: 5
  coefficients:
    q31: [-0.16436233994098337, 0.050552822211431009, 0.085466268483439481, 0.056100171949524734, 0.14100691883155461, 0.1185581828700738]
    q32: [0.1185581828700738, -0.0010444618269276201, -0.39810992200759809, -0.86193097108288086, -0.45258030500116031, -0.16436233994098337]
    q41: [0.14320358530918004, -0.068637635018417853, 2.016407547499443e-18, 1.1689610403334905e-17, 0.17826467864901818, 0.48151710934001457]
    q42: [0.48151710934001457, 0.90341960625985651, 1.8, 1.8, 0.90585723902350979, 0.14320358530918004]
properties:
  dtheta_plus: 0.87889313117230217
  step_length: 0.34999999999999992
  step_height: -0.050000000000000003
  step_duration: 0.58907390508046609
  speed: 0.59415295259461676
  max_abs_torque: 14.079394131416015
  min_normal_force_mg: 0.19999845382092329
  max_friction_ratio: 0.42751266207612726
  swing_clearance_mid: 0.20963898271016715
  cost_of_transport: 0.13981997000112462
  torque_cost: 62.261352452673513
  zero_dynamics_eigenvalue: 0.47526210297817412
  impact_friction_ratio: 0.23609975018637949
  liftoff_velocity: 0.69780950992961455
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m10 (step 0.35 m, height -0.05 m, degree 5, started from rabbit_0.35.yaml)
  rcbf_version: 0.1.0
  git: 5f7d850-dirty
  date: 2026-12-22T10:32:52Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 62.2611
  max_constraint_violation: 5.37353e-06
  feasible: true
  evaluations: 901
  seconds: 0.216985
  nlopt_status: 3
  settings.step_length: 0.35
  settings.step_height: -0.05
  settings.stone_width: 0.05
  settings.corner_clearance: 0.02
  settings.speed: free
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
  constraint.periodicity: -5.28394e-06
  constraint.eigenvalue: -0.424738
  constraint.phase_velocity: -7.00727
  constraint.torque_q31: -0.999399
  constraint.torque_q32: -0.99119
  constraint.torque_q41: -0.998976
  constraint.torque_q42: -0.996574
  constraint.normal_force: 5.37353e-06
  constraint.friction+: -0.0144966
  constraint.friction-: -0.185498
  constraint.torso: -0.909795
  constraint.clearance: -1.43755e-08
  constraint.corner_previous_front: -0.531609
  constraint.corner_current_front: -2.88166
  constraint.clearance_mid: -3.19278
  constraint.swing_descent: -5.15709
  constraint.impact_friction+: -0.716403
  constraint.impact_friction-: -0.256839
  constraint.liftoff: -0.466681
  constraint.speed_min: -0.980523
