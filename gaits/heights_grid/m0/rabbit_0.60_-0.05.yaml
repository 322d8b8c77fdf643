format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.29683929646013579
  theta_minus: 0.47711099743909963
bezier:
  degree: 5
  coefficients:
    q31: [-0.59025467681268928, -0.54045739385568192, -0.1645044520601518, 0.099385209529800206, 0.11662654970410118, 0.27933473540210951]
    q32: [0.27933473540210951, 0.19959455498412071, 0.18247483178131202, -0.73794805064679969, -0.89999589858073348, -0.59025467681268928]
    q41: [0.21462734793231455, 0.20586573967179961, 0, 6.2079468220741299e-17, 0, 0.023349111301187758]
    q42: [0.023349111301187758, 0.20258290681206265, 0.87290253024824449, 1.8, 1.195141109252406, 0.21462734793231455]
properties:
  dtheta_plus: 1.0946506106859919
  step_length: 0.60000000000000009
  step_height: -0.050000000000000003
  step_duration: 0.87070499933743317
  speed: 0.68909676693779498
  max_abs_torque: 19.153358321117487
  min_normal_force_mg: 0.47515036632854579
  max_friction_ratio: 0.50001333442903539
  swing_clearance_mid: 0.16224489051561827
  cost_of_transport: 0.12270737622000497
  torque_cost: 185.75062606880616
  zero_dynamics_eigenvalue: 0.45835731164933113
  impact_friction_ratio: 0.47269419416246133
  liftoff_velocity: 0.57226097382220809
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.6 m, height -0.05 m, degree 5, started from rabbit_0.60.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:07Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 185.751
  max_constraint_violation: 6.36051e-06
  feasible: true
  evaluations: 682
  seconds: 0.113508
  nlopt_status: 3
  settings.step_length: 0.6
  settings.step_height: -0.05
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
  constraint.periodicity: 9.64228e-07
  constraint.eigenvalue: -0.441643
  constraint.phase_velocity: -8.14314
  constraint.torque_q31: -0.984024
  constraint.torque_q32: -0.989458
  constraint.torque_q41: -0.998958
  constraint.torque_q42: -0.99415
  constraint.normal_force: -0.275151
  constraint.friction+: 6.36051e-06
  constraint.friction-: -0.273618
  constraint.torso: -0.625057
  constraint.reach: -0.4
  constraint.clearance: 1.34194e-06
  constraint.corner_previous_front: -0.619757
  constraint.corner_current_front: -2.22637
  constraint.clearance_mid: -2.2449
  constraint.swing_descent: -2.26724
  constraint.impact_friction+: -0.879397
  constraint.impact_friction-: -0.0246867
  constraint.liftoff: -0.295254
  constraint.speed_min: -1.29698
