format: rcbf-gait-1
model:
  file: models/rabbit.yaml
  load_mass: 0
  rotor_inertia: false
  femur_length: 0.40000000000000002
  tibia_length: 0.40000000000000002
phase:
  theta_plus: -0.18995714975075917
  theta_minus: 0.5291942564807226
bezier:
  degree: 5
  coefficients:
    q31: [-0.20111591504876281, 0.014053766412766622, 0.17949180496685599, 0.23192196836483817, 0.3895379725071822, 0.45130981573742673]
    q32: [0.45130981573742673, 0.33675012954749534, -0.077025842174303763, -0.70626997644304845, -0.50676690798346935, -0.20111591504876281]
    q41: [0.16282960772104804, 0.0030121258535332485, 2.5013888784044353e-17, 9.6736721230157455e-17, 0.07210372850116134, 0.29628095861163251]
    q42: [0.29628095861163251, 0.71724719370708745, 1.7999999999999985, 1.8, 1.1201443900888877, 0.16282960772104804]
properties:
  dtheta_plus: 1.2235006297589759
  step_length: 0.55000000000000004
  step_height: -0.10000000000000001
  step_duration: 0.61994065289408851
  speed: 0.88718169623562781
  max_abs_torque: 17.490477737258413
  min_normal_force_mg: 0.20000012131657605
  max_friction_ratio: 0.5000456980808643
  swing_clearance_mid: 0.23282419865649315
  cost_of_transport: 0.12727007686061437
  torque_cost: 75.176621008352043
  zero_dynamics_eigenvalue: 0.38592372653065254
  impact_friction_ratio: 0.34656334639946529
  liftoff_velocity: 0.76518896175383944
provenance:
  command: rcbf gait library --clearance-floor 0.06 --descent-rate 0.1 --speed-min 0.3 --friction 0.5 --torso-max 0.6 --reach-r1 0.5 --step-first 0.3 --step-spacing 0.05 --step-count 8 --max-seconds 60 --height-min -0.2 --height-max 0.2 --height-spacing 0.05 --out gaits/heights_grid --loads 0,5,10,15,20 (load 0 kg) (step 0.55 m, height -0.1 m, degree 5, started from rabbit_0.55_-0.05.yaml)
  rcbf_version: 0.1.0
  git: 1323ce1-dirty
  date: 2026-12-22T11:15:05Z
  method: "HZD: SLSQP (NLopt) with forward-difference gradients, RK4 zero dynamics in theta"
  objective_torque_cost: 75.1766
  max_constraint_violation: 9.17153e-06
  feasible: true
  evaluations: 562
  seconds: 0.0907022
  nlopt_status: 3
  settings.step_length: 0.55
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
  constraint.periodicity: 7.7405e-07
  constraint.eigenvalue: -0.514076
  constraint.phase_velocity: -17.5419
  constraint.torque_q31: -0.996383
  constraint.torque_q32: -0.997203
  constraint.torque_q41: -0.999272
  constraint.torque_q42: -0.986404
  constraint.normal_force: -3.49741e-07
  constraint.friction+: 9.17153e-06
  constraint.friction-: -0.20001
  constraint.torso: -0.882907
  constraint.reach: -0.4
  constraint.clearance: 7.96455e-07
  constraint.corner_previous_front: -0.307995
  constraint.corner_current_front: -3.32146
  constraint.clearance_mid: -3.65648
  constraint.swing_descent: -3.78974
  constraint.impact_friction+: -0.799889
  constraint.impact_friction-: -0.144977
  constraint.liftoff: -0.343076
  constraint.speed_min: -1.95727
