format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 15
  load_position: 0.23999999999999999
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.16856742191821017
  theta_minus: 0.48949534210790646
bezier:
  degree: 5
  coefficients:
    q31: [-0.17101488287694017, 0.058250558239853978, 0.081870907106577462, 0.13749750595824625, 0.26071405147829235, 0.3176537521805089]
    q32: [0.3176537521805089, 0.19796484409793902, -0.32072175284768267, -0.83975287169538726, -0.52319624350595695, -0.17101488287694017]
    q41: [0.12563772141519133, -0.060906035128975855, 0, 1.1348036560566803e-16, 0.20642391887273395, 0.46442597935252644]
    q42: [0.46442597935252644, 0.9071135003064843, 1.8, 1.8, 1.0961764851899767, 0.12563772141519133]
properties:
  dtheta_plus: 1.0900064908956542
  step_length: 0.50000000000000011
  step_height: -0.10000000000000001
  step_duration: 0.61878846167129331
  speed: 0.80803058067622013
  max_abs_torque: 22.53487449328972
  min_normal_force_mg: 0.19435151223426511
  max_friction_ratio: 0.4071350387626515
  swing_clearance_mid: 0.22590739366392132
  cost_of_transport: 0.16730438367396969
  torque_cost: 91.165004154752253
  zero_dynamics_eigenvalue: 0.37403333873506084
  impact_friction_ratio: 0.25699805719296709
  liftoff_velocity: 0.77700932588173943
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 15 kg) (step 0.5 m, height -0.1 m, degree 5, started from rabbit_0.50_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:14:44Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 91.1648
  max_constraint_violation: 4.91367e-06
  feasible: true
  evaluations: 562
  seconds: 0.0914067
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
  constraint.periodicity: -4.24073e-06
  constraint.eigenvalue: -0.525967
  constraint.phase_velocity: -13.5223
  constraint.torque_q31: -0.997924
  constraint.torque_q32: -0.991418
  constraint.torque_q41: -0.998698
  constraint.torque_q42: -0.97743
  constraint.normal_force: 4.91367e-06
  constraint.friction+: -0.0191982
  constraint.friction-: -0.167396
  constraint.torso: -0.899381
  constraint.reach: -0.4
  constraint.clearance: 9.03674e-08
  constraint.corner_previous_front: -0.232866
  constraint.corner_current_front: -3.42743
  constraint.clearance_mid: -3.51815
  constraint.swing_descent: -4.17113
  constraint.impact_friction+: -0.733173
  constraint.impact_friction-: -0.235354
  constraint.liftoff: -0.354705
  constraint.speed_min: -1.69345
