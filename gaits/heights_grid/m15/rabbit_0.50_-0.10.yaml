format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.16856740423289551
  theta_minus: 0.48949535718738213
bezier:
  degree: 5
  coefficients:
    q31: [-0.17101482738406942, 0.058250773239765269, 0.081870565662138059, 0.13749783088353759, 0.26071402968111723, 0.31765386647765748]
    q32: [0.31765386647765748, 0.19796533753122408, -0.32072226166840867, -0.83975224462780995, -0.52319629119303035, -0.17101482738406942]
    q41: [0.12563775840516128, -0.060906018759882746, 0, 0, 0.20642400785778167, 0.46442589352226271]
    q42: [0.46442589352226271, 0.90711295838514006, 1.8, 1.8, 1.0961767082969185, 0.12563775840516128]
properties:
  dtheta_plus: 1.0900070249888734
  step_length: 0.49999999999999994
  step_height: -0.10000000000000001
  step_duration: 0.61878832891267477
  speed: 0.8080307540360242
  max_abs_torque: 22.53489121586307
  min_normal_force_mg: 0.19435134070603924
  max_friction_ratio: 0.40713619194375555
  swing_clearance_mid: 0.22590739131599927
  cost_of_transport: 0.16730441313325145
  torque_cost: 91.165004095396768
  zero_dynamics_eigenvalue: 0.37403342038922366
  impact_friction_ratio: 0.25699807344080328
  liftoff_velocity: 0.77700936152679578
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.35 --step-spacing 0.05 --step-count 7 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid/m15 --fallback gaits/heights_grid/m10 (step 0.5 m, height -0.1 m, degree 5, started from rabbit_0.50_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 62c4aaf-dirty
  date: 2026-12-22T10:58:31Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 91.1648
  max_constraint_violation: 4.91362e-06
  feasible: true
  evaluations: 562
  seconds: 0.114962
  nlopt_status: 3
  settings.step_length: 0.5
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
  constraint.periodicity: -4.24074e-06
  constraint.eigenvalue: -0.525967
  constraint.phase_velocity: -13.5223
  constraint.torque_q31: -0.997924
  constraint.torque_q32: -0.991418
  constraint.torque_q41: -0.998698
  constraint.torque_q42: -0.97743
  constraint.normal_force: 4.91362e-06
  constraint.friction+: -0.0191979
  constraint.friction-: -0.167396
  constraint.torso: -0.899381
  constraint.reach: -0.4
  constraint.clearance: 9.0364e-08
  constraint.corner_previous_front: -0.232865
  constraint.corner_current_front: -3.42743
  constraint.clearance_mid: -3.51815
  constraint.swing_descent: -4.17113
  constraint.impact_friction+: -0.733173
  constraint.impact_friction-: -0.235354
  constraint.liftoff: -0.354705
  constraint.speed_min: -1.69345
